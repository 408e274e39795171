<?xml version="1.0"?>
<robot name="block"><link name="block"><inertial><mass value="0.25"/><inertia ixx="0.000108333" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000208333"/></inertial>
<collision><origin xyz="0.027 0 0" rpy="0 -0 0"/><geometry><box size="0.026 0.06 0.04"/></geometry></collision>
<collision><origin xyz="-0.027 0 0" rpy="0 -0 0"/><geometry><box size="0.026 0.06 0.04"/></geometry></collision>
<collision><origin xyz="0 0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry></collision>
<collision><origin xyz="0 -0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry></collision>
<collision><origin xyz="0 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry></collision>
<collision><origin xyz="0.012 0 0.005" rpy="0 -0 0"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0110866 0.0045922 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.00848528 0.00848528 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0045922 0.0110866 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="7.34788e-19 0.012 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.0045922 0.0110866 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.00848528 0.00848528 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.0110866 0.0045922 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.012 1.46958e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.0110866 -0.0045922 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.00848528 -0.00848528 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-0.0045922 -0.0110866 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="-2.20436e-18 -0.012 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0045922 -0.0110866 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.00848528 -0.00848528 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0110866 -0.0045922 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<visual><origin xyz="0.027 0 0" rpy="0 -0 0"/><geometry><box size="0.026 0.06 0.04"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.027 0 0" rpy="0 -0 0"/><geometry><box size="0.026 0.06 0.04"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0 0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0 -0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.0153434 0 0.005" rpy="0 -0 0"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.0141755 0.00587168 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.0108494 0.0108494 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.00587168 0.0141755 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="9.39515e-19 0.0153434 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.00587168 0.0141755 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.0108494 0.0108494 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.0141755 0.00587168 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.0153434 1.87903e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.0141755 -0.00587168 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.0108494 -0.0108494 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-0.00587168 -0.0141755 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="-2.81854e-18 -0.0153434 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.00587168 -0.0141755 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.0108494 -0.0108494 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
<visual><origin xyz="0.0141755 -0.00587168 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.9 0.55 0.2 1"/></material></visual>
</link></robot>

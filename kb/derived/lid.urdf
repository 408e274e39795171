<?xml version="1.0"?>
<robot name="lid"><link name="lid"><inertial><mass value="0.05"/><inertia ixx="1.18167e-05" ixy="0" ixz="0" iyy="1.50167e-05" iyz="0" izz="1.93333e-05"/></inertial>
<collision><origin xyz="0.02 0 0" rpy="0 -0 0"/><geometry><box size="0.012 0.044 0.03"/></geometry></collision>
<collision><origin xyz="-0.02 0 0" rpy="0 -0 0"/><geometry><box size="0.012 0.044 0.03"/></geometry></collision>
<collision><origin xyz="0 0.018 0" rpy="0 -0 0"/><geometry><box size="0.028 0.008 0.03"/></geometry></collision>
<collision><origin xyz="0 -0.018 0" rpy="0 -0 0"/><geometry><box size="0.028 0.008 0.03"/></geometry></collision>
<collision><origin xyz="0 0 -0.01" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry></collision>
<collision><origin xyz="0.012 0 0.005" rpy="0 -0 0"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.0110866 0.0045922 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.00848528 0.00848528 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.0045922 0.0110866 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="7.34788e-19 0.012 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.0045922 0.0110866 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.00848528 0.00848528 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.0110866 0.0045922 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.012 1.46958e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.0110866 -0.0045922 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.00848528 -0.00848528 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-0.0045922 -0.0110866 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="-2.20436e-18 -0.012 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.0045922 -0.0110866 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.00848528 -0.00848528 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<collision><origin xyz="0.0110866 -0.0045922 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.004 0.00556955 0.02"/></geometry></collision>
<visual><origin xyz="0.02 0 0" rpy="0 -0 0"/><geometry><box size="0.012 0.044 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.02 0 0" rpy="0 -0 0"/><geometry><box size="0.012 0.044 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 0.018 0" rpy="0 -0 0"/><geometry><box size="0.028 0.008 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 -0.018 0" rpy="0 -0 0"/><geometry><box size="0.028 0.008 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 0 -0.01" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0153434 0 0.005" rpy="0 -0 0"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0141755 0.00587168 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0108494 0.0108494 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.00587168 0.0141755 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="9.39515e-19 0.0153434 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.00587168 0.0141755 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0108494 0.0108494 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0141755 0.00587168 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0153434 1.87903e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0141755 -0.00587168 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0108494 -0.0108494 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.00587168 -0.0141755 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-2.81854e-18 -0.0153434 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.00587168 -0.0141755 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0108494 -0.0108494 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0141755 -0.00587168 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.0106869 0.00872518 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
</link></robot>

<?xml version="1.0"?>
<robot name="lid"><link name="lid"><inertial><mass value="0.05"/><inertia ixx="1.18167e-05" ixy="0" ixz="0" iyy="1.50167e-05" iyz="0" izz="1.93333e-05"/></inertial>
<collision><origin xyz="0.02025 0 0" rpy="0 -0 0"/><geometry><box size="0.0115 0.044 0.03"/></geometry></collision>
<collision><origin xyz="-0.02025 0 0" rpy="0 -0 0"/><geometry><box size="0.0115 0.044 0.03"/></geometry></collision>
<collision><origin xyz="0 0.01825 0" rpy="0 -0 0"/><geometry><box size="0.029 0.0075 0.03"/></geometry></collision>
<collision><origin xyz="0 -0.01825 0" rpy="0 -0 0"/><geometry><box size="0.029 0.0075 0.03"/></geometry></collision>
<collision><origin xyz="0 0 -0.01" rpy="0 -0 0"/><geometry><box size="0.029 0.029 0.01"/></geometry></collision>
<collision><origin xyz="0.0125 0 0.005" rpy="0 -0 0"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.0115485 0.00478354 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.00883883 0.00883883 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.00478354 0.0115485 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="7.65404e-19 0.0125 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.00478354 0.0115485 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.00883883 0.00883883 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.0115485 0.00478354 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.0125 1.53081e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.0115485 -0.00478354 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.00883883 -0.00883883 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-0.00478354 -0.0115485 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="-2.29621e-18 -0.0125 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.00478354 -0.0115485 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.00883883 -0.00883883 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<collision><origin xyz="0.0115485 -0.00478354 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.004 0.00576846 0.02"/></geometry></collision>
<visual><origin xyz="0.02025 0 0" rpy="0 -0 0"/><geometry><box size="0.0115 0.044 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.02025 0 0" rpy="0 -0 0"/><geometry><box size="0.0115 0.044 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 0.01825 0" rpy="0 -0 0"/><geometry><box size="0.029 0.0075 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 -0.01825 0" rpy="0 -0 0"/><geometry><box size="0.029 0.0075 0.03"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0 0 -0.01" rpy="0 -0 0"/><geometry><box size="0.029 0.029 0.01"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0159539 0 0.005" rpy="0 -0 0"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0147395 0.0061053 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0112811 0.0112811 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0061053 0.0147395 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="9.76896e-19 0.0159539 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0061053 0.0147395 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0112811 0.0112811 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0147395 0.0061053 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0159539 1.95379e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0147395 -0.0061053 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0112811 -0.0112811 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-0.0061053 -0.0147395 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="-2.93069e-18 -0.0159539 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0061053 -0.0147395 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0112811 -0.0112811 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
<visual><origin xyz="0.0147395 -0.0061053 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.0109078 0.00900108 0.02"/></geometry><material name="c"><color rgba="0.62 0.3 0.72 1"/></material></visual>
</link></robot>

<?xml version="1.0"?>
<robot name="large_peg"><link name="large_peg"><inertial><mass value="0.04"/><inertia ixx="1.32675e-05" ixy="0" ixz="0" iyy="1.32675e-05" iyz="0" izz="2.535e-06"/></inertial>
<collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.00975" length="0.06"/></geometry></collision>
<visual><geometry><cylinder radius="0.00975" length="0.06"/></geometry><material name="c"><color rgba="0.35 0.8 0.3 1"/></material></visual>
</link></robot>

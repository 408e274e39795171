<?xml version="1.0"?>
<robot name="small_peg"><link name="small_peg"><inertial><mass value="0.04"/><inertia ixx="1.28533e-05" ixy="0" ixz="0" iyy="1.28533e-05" iyz="0" izz="1.70667e-06"/></inertial>
<collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.008" length="0.06"/></geometry></collision>
<visual><geometry><cylinder radius="0.008" length="0.06"/></geometry><material name="c"><color rgba="0.35 0.8 0.3 1"/></material></visual>
</link></robot>

<?xml version="1.0"?>
<robot name="small_peg"><link name="small_peg"><inertial><mass value="0.02"/><inertia ixx="6.42667e-06" ixy="0" ixz="0" iyy="6.42667e-06" iyz="0" izz="8.53333e-07"/></inertial>
<collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.008" length="0.06"/></geometry></collision>
<visual><geometry><cylinder radius="0.008" length="0.06"/></geometry><material name="c"><color rgba="0.35 0.8 0.3 1"/></material></visual>
</link></robot>

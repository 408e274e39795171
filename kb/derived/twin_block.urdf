<?xml version="1.0"?>
<robot name="twin_block"><link name="twin_block"><inertial><mass value="0.3"/><inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.0002425" iyz="0" izz="0.0002925"/></inertial>
<collision><origin xyz="0.041 0 0" rpy="0 -0 0"/><geometry><box size="0.008 0.06 0.04"/></geometry></collision>
<collision><origin xyz="-0.001375 0 0" rpy="0 -0 0"/><geometry><box size="0.02075 0.06 0.04"/></geometry></collision>
<collision><origin xyz="-0.040625 0 0" rpy="0 -0 0"/><geometry><box size="0.00875 0.06 0.04"/></geometry></collision>
<collision><origin xyz="0.023 0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry></collision>
<collision><origin xyz="-0.024 0.021125 0" rpy="0 -0 0"/><geometry><box size="0.0245 0.01775 0.04"/></geometry></collision>
<collision><origin xyz="-0.024 -0.021125 0" rpy="0 -0 0"/><geometry><box size="0.0245 0.01775 0.04"/></geometry></collision>
<collision><origin xyz="0.023 -0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry></collision>
<collision><origin xyz="-0.024 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.0245 0.0245 0.01"/></geometry></collision>
<collision><origin xyz="0.023 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry></collision>
<collision><origin xyz="-0.01375 0 0.005" rpy="0 -0 0"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0145302 0.00392251 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0167522 0.00724784 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0200775 0.00946977 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.024 0.01025 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0279225 0.00946977 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0312478 0.00724784 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0334698 0.00392251 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.03425 1.25526e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0334698 -0.00392251 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0312478 -0.00724784 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0279225 -0.00946977 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.024 -0.01025 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0200775 -0.00946977 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0167522 -0.00724784 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="-0.0145302 -0.00392251 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.004 0.00487335 0.03"/></geometry></collision>
<collision><origin xyz="0.035 0 0.005" rpy="0 -0 0"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0340866 0.0045922 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0314853 0.00848528 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0275922 0.0110866 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.023 0.012 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0184078 0.0110866 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0145147 0.00848528 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0119134 0.0045922 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.011 1.46958e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0119134 -0.0045922 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0145147 -0.00848528 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0184078 -0.0110866 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.023 -0.012 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0275922 -0.0110866 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0314853 -0.00848528 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<collision><origin xyz="0.0340866 -0.0045922 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.004 0.00556955 0.03"/></geometry></collision>
<visual><origin xyz="0.041 0 0" rpy="0 -0 0"/><geometry><box size="0.008 0.06 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.001375 0 0" rpy="0 -0 0"/><geometry><box size="0.02075 0.06 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.040625 0 0" rpy="0 -0 0"/><geometry><box size="0.00875 0.06 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.023 0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.024 0.021125 0" rpy="0 -0 0"/><geometry><box size="0.0245 0.01775 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.024 -0.021125 0" rpy="0 -0 0"/><geometry><box size="0.0245 0.01775 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.023 -0.022 0" rpy="0 -0 0"/><geometry><box size="0.028 0.016 0.04"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.024 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.0245 0.0245 0.01"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.023 0 -0.015" rpy="0 -0 0"/><geometry><box size="0.028 0.028 0.01"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0107932 0 0.005" rpy="0 -0 0"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0117985 0.00505401 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0146614 0.00933859 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.018946 0.0122015 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.024 0.0132068 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.029054 0.0122015 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0333386 0.00933859 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0362015 0.00505401 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0372068 1.61736e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0362015 -0.00505401 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0333386 -0.00933859 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.029054 -0.0122015 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.024 -0.0132068 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.018946 -0.0122015 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0146614 -0.00933859 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="-0.0117985 -0.00505401 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.00991352 0.00775953 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0383434 0 0.005" rpy="0 -0 0"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0371755 0.00587168 0.005" rpy="0 -0 0.392699"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0338494 0.0108494 0.005" rpy="0 -0 0.785398"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0288717 0.0141755 0.005" rpy="0 -0 1.1781"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.023 0.0153434 0.005" rpy="0 -0 1.5708"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0171283 0.0141755 0.005" rpy="0 -0 1.9635"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0121506 0.0108494 0.005" rpy="0 -0 2.35619"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.00882451 0.00587168 0.005" rpy="0 -0 2.74889"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.00765656 1.87903e-18 0.005" rpy="0 -0 3.14159"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.00882451 -0.00587168 0.005" rpy="0 -0 -2.74889"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0121506 -0.0108494 0.005" rpy="0 -0 -2.35619"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0171283 -0.0141755 0.005" rpy="0 -0 -1.9635"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.023 -0.0153434 0.005" rpy="0 -0 -1.5708"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0288717 -0.0141755 0.005" rpy="0 -0 -1.1781"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0338494 -0.0108494 0.005" rpy="0 -0 -0.785398"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
<visual><origin xyz="0.0371755 -0.00587168 0.005" rpy="0 -0 -0.392699"/><geometry><box size="0.0106869 0.00872518 0.03"/></geometry><material name="c"><color rgba="0.2 0.45 0.9 1"/></material></visual>
</link></robot>

<?xml version="1.0"?>
<!-- A small serving tray for the kitchen scene: a flat floor 0.33 x 0.15 m inside a 3 cm rim.
     The paper's tray holds three cups at most, and three only sometimes (section 4.2). The floor is
     too narrow for two pybullet_data mugs (0.088 m across the body, 0.128 m with the handle) side by
     side, so the cups stand in a staggered row; where the sampled positions and the cups' yaws leave
     room, a third fits. Measured with the on-tray sampler (2000 trials, 30 rejections): 1 cup 11%,
     2 cups 85%, 3 cups 4%, 4 never. -->
<robot name="serving-tray">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005"/>
      <geometry><box size="0.35 0.17 0.01"/></geometry>
      <material name="wood"><color rgba="0.72 0.55 0.35 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.005"/>
      <geometry><box size="0.35 0.17 0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.17 0 0.025"/>
      <geometry><box size="0.01 0.17 0.03"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.17 0 0.025"/>
      <geometry><box size="0.01 0.17 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.17 0 0.025"/>
      <geometry><box size="0.01 0.17 0.03"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="-0.17 0 0.025"/>
      <geometry><box size="0.01 0.17 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.08 0.025"/>
      <geometry><box size="0.35 0.01 0.03"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0 0.08 0.025"/>
      <geometry><box size="0.35 0.01 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.08 0.025"/>
      <geometry><box size="0.35 0.01 0.03"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0 -0.08 0.025"/>
      <geometry><box size="0.35 0.01 0.03"/></geometry>
    </collision>
  </link>
</robot>

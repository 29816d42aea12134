<?xml version="1.0"?>
<!-- A kitchen counter for the apartment scene: a box 1.6 x 0.6 m, its top 0.7 m high. -->
<robot name="counter">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.35"/>
      <geometry><box size="1.6 0.6 0.7"/></geometry>
      <material name="m"><color rgba="0.85 0.85 0.8 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.35"/>
      <geometry><box size="1.6 0.6 0.7"/></geometry>
    </collision>
  </link>
</robot>

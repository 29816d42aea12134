<?xml version="1.0"?>
<!-- A low shelf for the apartment scene: a box 1.0 x 0.4 m, its top 0.6 m high. -->
<robot name="shelf">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3"/>
      <geometry><box size="1.0 0.4 0.6"/></geometry>
      <material name="m"><color rgba="0.55 0.4 0.25 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.3"/>
      <geometry><box size="1.0 0.4 0.6"/></geometry>
    </collision>
  </link>
</robot>

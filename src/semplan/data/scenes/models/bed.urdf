<?xml version="1.0"?>
<!-- A bed for the apartment scene: a box 2.0 x 1.4 m, 0.5 m high. -->
<robot name="bed">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="2.0 1.4 0.5"/></geometry>
      <material name="m"><color rgba="0.9 0.9 0.95 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="2.0 1.4 0.5"/></geometry>
    </collision>
  </link>
</robot>

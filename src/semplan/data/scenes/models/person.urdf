<?xml version="1.0"?>
<!-- A person as a simple body for the apartment scene: a torso and head 0.45 x 0.3 x 1.7 m (fixed). -->
<robot name="person">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.65"/>
      <geometry><box size="0.45 0.3 1.3"/></geometry>
      <material name="m"><color rgba="0.9 0.7 0.55 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.65"/>
      <geometry><box size="0.45 0.3 1.3"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 1.5"/>
      <geometry><box size="0.22 0.22 0.3"/></geometry>
      <material name="m"><color rgba="0.9 0.7 0.55 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 1.5"/>
      <geometry><box size="0.22 0.22 0.3"/></geometry>
    </collision>
  </link>
</robot>

<?xml version="1.0"?>
<!-- A cardboard box of food for the apartment scene: 0.12 x 0.08 x 0.16 m. -->
<robot name="food-box">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.08"/>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08"/>
      <geometry><box size="0.12 0.08 0.16"/></geometry>
      <material name="m"><color rgba="0.8 0.6 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.08"/>
      <geometry><box size="0.12 0.08 0.16"/></geometry>
    </collision>
  </link>
</robot>

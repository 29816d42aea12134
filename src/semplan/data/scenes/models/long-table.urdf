<?xml version="1.0"?>
<!-- pybullet_data's table/table.urdf four times as long: a top 6.0 x 1.0 m, 5 cm thick, its surface
     0.625 m high, and (as there) only the top collides. The long kitchen puts 16 cups and their goal
     places on two of these at the density and spacing the kitchen's 1.5 x 1.0 m tables have for 4. -->
<robot name="long-table">
  <link name="baseLink">
    <contact>
      <lateral_friction value="1.0"/>
    </contact>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.6"/>
      <geometry><box size="6.0 1.0 0.05"/></geometry>
      <material name="white"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.6"/>
      <geometry><box size="6.0 1.0 0.05"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="-2.9 -0.4 0.29"/>
      <geometry><box size="0.1 0.1 0.58"/></geometry>
      <material name="leg"><color rgba="0.4 0.4 0.4 1"/></material>
    </visual>
    <visual>
      <origin rpy="0 0 0" xyz="-2.9 0.4 0.29"/>
      <geometry><box size="0.1 0.1 0.58"/></geometry>
      <material name="leg"/>
    </visual>
    <visual>
      <origin rpy="0 0 0" xyz="2.9 -0.4 0.29"/>
      <geometry><box size="0.1 0.1 0.58"/></geometry>
      <material name="leg"/>
    </visual>
    <visual>
      <origin rpy="0 0 0" xyz="2.9 0.4 0.29"/>
      <geometry><box size="0.1 0.1 0.58"/></geometry>
      <material name="leg"/>
    </visual>
  </link>
</robot>

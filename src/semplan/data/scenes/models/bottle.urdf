<?xml version="1.0"?>
<!-- A bottle for the apartment scene, as a cylinder 0.07 m across, 0.22 m high. -->
<robot name="bottle">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.11"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.11"/>
      <geometry><cylinder radius="0.035" length="0.22"/></geometry>
      <material name="m"><color rgba="0.2 0.6 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.11"/>
      <geometry><cylinder radius="0.035" length="0.22"/></geometry>
    </collision>
  </link>
</robot>

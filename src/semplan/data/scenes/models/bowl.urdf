<?xml version="1.0"?>
<!-- A bowl for the apartment scene, as a short cylinder 0.14 m across, 0.06 m high. -->
<robot name="bowl">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.03"/>
      <mass value="0.3"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.07" length="0.06"/></geometry>
      <material name="m"><color rgba="0.9 0.9 0.9 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.07" length="0.06"/></geometry>
    </collision>
  </link>
</robot>

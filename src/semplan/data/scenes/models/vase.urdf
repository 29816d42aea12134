<?xml version="1.0"?>
<!-- A vase, as a cylinder 0.1 m across, 0.14 m high (the scene gives its fragility). -->
<robot name="vase">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.07"/>
      <mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
      <material name="m"><color rgba="0.6 0.75 0.9 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.07"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
  </link>
</robot>

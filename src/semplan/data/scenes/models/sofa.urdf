<?xml version="1.0"?>
<!-- A sofa for the apartment scene: a seat 2.0 x 0.9 m, 0.45 m high, with a back along one long side. -->
<robot name="sofa">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0.1 0.225"/>
      <geometry><box size="2.0 0.7 0.45"/></geometry>
      <material name="m"><color rgba="0.3 0.35 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.1 0.225"/>
      <geometry><box size="2.0 0.7 0.45"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.35 0.4"/>
      <geometry><box size="2.0 0.2 0.8"/></geometry>
      <material name="m"><color rgba="0.3 0.35 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.35 0.4"/>
      <geometry><box size="2.0 0.2 0.8"/></geometry>
    </collision>
  </link>
</robot>

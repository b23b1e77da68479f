<?xml version="1.0"?>
<!-- A test arm for the URDF loader: a revolute, a continuous (with an axis of norm != 1), a prismatic and a
     revolute joint, a fixed joint in the middle of the chain, a rotated inertial origin, a fixed branch off
     the chain carrying mass, and visuals of every kind. -->
<robot name="test_arm">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="50"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.01 0.02 0.15" rpy="0.1 0.2 -0.3"/>
      <mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.0015" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15"/>
      <geometry><box size="0.06 0.06 0.3"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.3"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0 0.02 0.3" rpy="0.4 -0.2 0.1"/>
    <axis xyz="0 0.7071 0.7071"/>
    <limit velocity="3" effort="30"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <joint name="mid_mount" type="fixed">
    <parent link="fore"/>
    <child link="mount"/>
    <origin xyz="0.2 0 0" rpy="0 0 0.5"/>
  </joint>
  <link name="mount">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="mount"/>
    <child link="carriage"/>
    <origin xyz="0.05 0 0" rpy="0 0.3 0"/>
    <axis xyz="2 0 0"/>
    <limit lower="-0.1" upper="0.25" velocity="0.5" effort="100"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0.01" rpy="-0.3 0.2 0.7"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="-0.0002" izz="0.004"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://gafro/meshes/carriage.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="carriage"/>
    <child link="camera"/>
    <origin xyz="0 0.05 0.02" rpy="0.2 0 0"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0 0.01 0" rpy="0.5 0.5 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="carriage"/>
    <child link="hand"/>
    <origin xyz="0.1 0 0" rpy="0 0 -0.4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" velocity="4" effort="10"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.03 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>

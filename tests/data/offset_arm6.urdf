<?xml version="1.0"?>
<!--
  offset_arm6: a made-up 6-joint arm for the kinematics and dynamics oracle test
  (tests/sim/urdf_chain_kdl_test.cc compares UrdfChain with Orocos KDL on it). It is not a real
  robot; it exercises what the Panda does not:
  - joint origins with offsets on every axis and rotations about all three axes (rpy);
  - joint axes that are not coordinate axes (j3, j4, j6);
  - a prismatic joint (j3) and a continuous joint (j4);
  - <inertial> frames rotated against their link frames and full (non-diagonal) inertia tensors;
  - fixed joints in the middle (j3_mount) and at the end (flange, tcp_joint) of the chain, whose
    links merge into the moving body before them;
  - a side branch (cable_guide_joint, a revolute joint off the chain) that is locked at 0 and
    merged into link3.
  Every moving body has a mass and principal moments well above 1e-9 kg*m^2, so neither the chain's
  nor Bullet's minimum mass or inertia applies. SI units: m, rad, kg, kg*m^2.
-->
<robot name="offset_arm6">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.04"/></inertial>
  </link>

  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0.02 -0.01 0.25" rpy="0 0 0.35"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="150" velocity="2.0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.01 0.02 -0.08" rpy="0.2 -0.1 0.3"/><mass value="3.1"/>
      <inertia ixx="0.021" ixy="0.0012" ixz="-0.0007" iyy="0.019" iyz="0.0015" izz="0.011"/>
    </inertial>
  </link>

  <joint name="j2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.06 0.03 0.12" rpy="1.5707963267948966 0.1 -0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9" upper="1.9" effort="150" velocity="2.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.15 0.01 0.02" rpy="0 0.4 0"/><mass value="2.4"/>
      <inertia ixx="0.004" ixy="-0.0009" ixz="0.0011" iyy="0.031" iyz="0.0004" izz="0.029"/>
    </inertial>
  </link>

  <joint name="j3" type="prismatic">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.32 0 0.015" rpy="0 0.25 -0.1"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.05" upper="0.12" effort="200" velocity="0.5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.03 -0.01 0.04" rpy="0 0 0"/><mass value="1.3"/>
      <inertia ixx="0.006" ixy="0.0004" ixz="-0.0006" iyy="0.007" iyz="0.0003" izz="0.004"/>
    </inertial>
  </link>
  <joint name="j3_mount" type="fixed">
    <parent link="link3"/><child link="link3_mount"/>
    <origin xyz="0.05 0.02 0.07" rpy="-0.3 0.2 0.1"/>
  </joint>
  <link name="link3_mount">
    <inertial>
      <origin xyz="0.0 0.01 0.02" rpy="0.1 0 -0.2"/><mass value="0.6"/>
      <inertia ixx="0.0009" ixy="0.0001" ixz="0.00005" iyy="0.0011" iyz="-0.0001" izz="0.0007"/>
    </inertial>
  </link>
  <!-- a side branch off the chain: locked at 0, its mass merged into link3 -->
  <joint name="cable_guide_joint" type="revolute">
    <parent link="link3"/><child link="cable_guide"/>
    <origin xyz="0 0.06 0.02" rpy="0.5 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="1.0"/>
  </joint>
  <link name="cable_guide">
    <inertial>
      <origin xyz="0.02 0.03 0" rpy="0 0 0.4"/><mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0.00002" ixz="0" iyy="0.0003" iyz="0.00001" izz="0.00025"/>
    </inertial>
  </link>

  <joint name="j4" type="continuous">
    <parent link="link3_mount"/><child link="link4"/>
    <origin xyz="0.04 0 0.09" rpy="0 -1.5707963267948966 0.2"/>
    <axis xyz="0 0.6 0.8"/>
    <limit effort="60" velocity="3.0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.005 0.03 0.1" rpy="-0.2 0.3 0"/><mass value="1.1"/>
      <inertia ixx="0.0052" ixy="-0.0003" ixz="0.0004" iyy="0.0049" iyz="0.0006" izz="0.0018"/>
    </inertial>
  </link>

  <joint name="j5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0.02 0.21" rpy="1.2 0 0.3"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="3.0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.02 0 0.04" rpy="0 0 0.5"/><mass value="0.8"/>
      <inertia ixx="0.0011" ixy="0.0001" ixz="-0.0002" iyy="0.0014" iyz="0.00015" izz="0.0009"/>
    </inertial>
  </link>

  <joint name="j6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0.07 0 0.03" rpy="0 0.5 0"/>
    <axis xyz="0.48 0.6 0.64"/>
    <limit lower="-3.0" upper="3.0" effort="12" velocity="4.0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0.01 0.02" rpy="0.3 0.1 0"/><mass value="0.4"/>
      <inertia ixx="0.0003" ixy="0.00002" ixz="0.00001" iyy="0.00035" iyz="-0.00003" izz="0.0002"/>
    </inertial>
  </link>

  <joint name="flange" type="fixed">
    <parent link="link6"/><child link="tool"/>
    <origin xyz="0 0 0.06" rpy="0 0 0.7853981633974483"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0.01 0.04" rpy="0.1 0.2 0.3"/><mass value="0.35"/>
      <inertia ixx="0.0004" ixy="0.00003" ixz="-0.00002" iyy="0.00045" iyz="0.00001" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="tool"/><child link="tcp"/>
    <origin xyz="0.01 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>

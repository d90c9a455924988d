<?xml version="1.0"?>
<!--
  A Panda-like arm for the mvdc simulator: written by the mvdc project from published numbers
  (no file of Franka Emika's was copied). Units: m, kg, kg*m^2, rad, N*m, rad/s.

  Sources
  - Kinematics: the Craig (modified) DH table of Franka Emika's documentation, "Robot and
    interface specifications / control parameters" (frankaemika.github.io/docs/control_parameters.html):
      T(i-1, i) = Rot_x(alpha) Trans_x(a) Rot_z(theta_i) Trans_z(d), rows (a, d, alpha):
      1: 0, 0.333, 0   2: 0, 0, -pi/2   3: 0, 0.316, pi/2   4: 0.0825, 0, pi/2
      5: -0.0825, 0.384, -pi/2   6: 0, 0, pi/2   7: 0.088, 0, pi/2   flange: 0, 0.107, 0.
    Joint limits, torque (effort) limits and velocity limits from the same page.
  - Dynamics: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic
    identification of the Franka Emika Panda robot with retrieval of feasible parameters using
    penalty-based optimization", IEEE RA-L 4(4), 2019, supplementary material (Tables VIII, IX):
    link masses, COMs (in the DH frames) and inertia tensors about the COM (axes parallel to the DH
    frames). c1z is not identifiable; -0.0476 m is used. The hand: m = 0.73 kg,
    c = (-0.01, 0, 0.03) m, I = diag(0.001, 0.0025, 0.0017) kg*m^2 (in the flange frame).
  - Joint friction (Gaz et al., Table I) is not part of URDF: the simulator's `joint_friction: true`
    adds it (sim/urdf_arm.h, JointFriction::panda()).

  Frames: every link frame panda_linkI IS the DH frame I. Each DH row maps to a URDF joint origin
    Rot_x(alpha) Trans_x(a) Trans_z(d) = <origin xyz="a  -d sin(alpha)  d cos(alpha)" rpy="alpha 0 0"/>
  followed by the rotation theta_i about the joint's z axis (<axis xyz="0 0 1"/>), so q_i = theta_i.
  panda_link8 is the flange frame (d = 0.107 along z7). panda_hand is rigidly fixed to the flange
  with the same axes (the real hand is turned by -pi/4 about z; not modelled). The COMs and
  inertias below are therefore Gaz et al.'s numbers as printed.

  Collision shapes are simple cylinders (rough envelopes, not from CAD); the simulator does not use
  them (only a tip sphere around the tool point touches the environment). No visual meshes.
-->
<robot name="panda_like">
  <link name="panda_link0">
    <!-- the base is welded to the world; its mass does not enter the dynamics -->
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.9"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.12"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <!-- DH row 1: a = 0, d = 0.333, alpha = 0 -->
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 -0.0476" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/>
    </inertial>
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.14"/></geometry></collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <!-- DH row 2: a = 0, d = 0, alpha = -pi/2 -->
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/>
    </inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <!-- DH row 3: a = 0, d = 0.316, alpha = pi/2 -->
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/>
    </inertial>
    <collision><origin xyz="0 0 -0.075" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <!-- DH row 4: a = 0.0825, d = 0, alpha = pi/2 -->
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/>
    </inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <!-- DH row 5: a = -0.0825, d = 0.384, alpha = -pi/2 -->
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/>
    </inertial>
    <collision><origin xyz="0 0 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.22"/></geometry></collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <!-- DH row 6: a = 0, d = 0, alpha = pi/2 -->
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/>
    </inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.10"/></geometry></collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <!-- DH row 7: a = 0.088, d = 0, alpha = pi/2 -->
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/>
    </inertial>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.10"/></geometry></collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <!-- DH flange row: d = 0.107 -->
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand">
    <!-- Gaz et al. hand parameters, in the flange frame -->
    <inertial>
      <origin xyz="-0.01 0 0.03" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/>
    </inertial>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.08"/></geometry></collision>
  </link>
  <joint name="panda_tcp_joint" type="fixed">
    <!-- the hand's tool centre point between the fingertips, 0.1034 m along the flange z axis (Franka documentation) -->
    <parent link="panda_hand"/>
    <child link="panda_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="panda_tcp"/>
</robot>

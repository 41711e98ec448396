<?xml version="1.0"?>
<!--
  rprp4: 4-DOF RPRP arm of seed 003 (section 1.1), from its DH table
  (standard DH, T = Rz(theta) Tz(d) Tx(a) Rx(alpha)):
    1: theta = q1 + pi/2, d = l1, a = 0, alpha = pi/2
    2: theta = pi,        d = q2, a = 0, alpha = pi/2
    3: theta = q3 - pi,   d = 0,  a = 0, alpha = pi/2
    4: theta = 0,         d = q4, a = 0, alpha = 0
  with l1 = 0.5 m. Link i's frame is DH frame i-1 moved by joint i
  (Rz(theta_i) Tz(d_i)); joint origins are Tx(a) Rx(alpha) of the previous
  row times the constant part of Rz(theta) Tz(d) of this row.
  rprp4_link_ee = DH frame 4: x_end = [q4 c13 + q2 c1, q4 s13 + q2 s1, l1].
  Masses are our choice. See docs/robots.md.
-->
<robot name="rprp4">
  <link name="rprp4_base"/>

  <!-- Rz(pi/2) Tz(l1) -->
  <joint name="rprp4_joint_1" type="revolute">
    <parent link="rprp4_base"/>
    <child link="rprp4_link_1"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="50" velocity="2"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Rotating column below the frame origin: solid cylinder r = 0.05 m, h = l1. -->
  <link name="rprp4_link_1">
    <inertial>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.04291667" ixy="0" ixz="0" iyy="0.04291667" iyz="0" izz="0.0025"/>
    </inertial>
  </link>

  <!-- Rx(pi/2) Rz(pi): prismatic along DH z1 (horizontal). -->
  <joint name="rprp4_joint_2" type="prismatic">
    <parent link="rprp4_link_1"/>
    <child link="rprp4_link_2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.1" upper="1.0" effort="100" velocity="0.5"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Ram, 1 m long, ending at joint 3: cylinder r = 0.03 m along z. -->
  <link name="rprp4_link_2">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08355833" ixy="0" ixz="0" iyy="0.08355833" iyz="0" izz="0.00045"/>
    </inertial>
  </link>

  <!-- Rx(pi/2) Rz(-pi) (= Rx(pi/2) Rz(pi)): revolute about DH z2 (vertical). -->
  <joint name="rprp4_joint_3" type="revolute">
    <parent link="rprp4_link_2"/>
    <child link="rprp4_link_3"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="50" velocity="2"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Joint hub: solid cylinder r = 0.05 m, h = 0.1 m about z. -->
  <link name="rprp4_link_3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000729167" ixy="0" ixz="0" iyy="0.000729167" iyz="0" izz="0.000625"/>
    </inertial>
  </link>

  <!-- Rx(pi/2): prismatic along DH z3 (horizontal). -->
  <joint name="rprp4_joint_4" type="prismatic">
    <parent link="rprp4_link_3"/>
    <child link="rprp4_link_4"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.1" upper="1.0" effort="100" velocity="0.5"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Ram, 1 m long, ending at the tip: cylinder r = 0.02 m along z. -->
  <link name="rprp4_link_4">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.04171667" ixy="0" ixz="0" iyy="0.04171667" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- DH frame 4 = link 4's frame (a4 = 0, alpha4 = 0). -->
  <joint name="rprp4_joint_ee" type="fixed">
    <parent link="rprp4_link_4"/>
    <child link="rprp4_link_ee"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="rprp4_link_ee"/>
</robot>

<?xml version="1.0"?>
<!--
  rrr3: 3-DOF RRR arm of seed 001 (ME 739 HW5, Three_DOF_symbolic.m).
  m = 10 kg per link, L = 1 m, COM at L/2, Ia = m L^2/12 (about axes
  perpendicular to a link), Ib = m (0.1 L)^2 (about the link's own axis).
  DH: d1 = L, alpha1 = 90 deg; a2 = a3 = L. Joint frames are the DH frames
  0, 1, 2 (joint i turns about their z); rrr3_link_ee is DH frame 3.
  q = 0: link 1 vertical, links 2 and 3 horizontal along +x; q2, q3 > 0 lift.
  See docs/robots.md.
-->
<robot name="rrr3">
  <link name="rrr3_base"/>

  <joint name="rrr3_joint_1" type="revolute">
    <parent link="rrr3_base"/>
    <child link="rrr3_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="9000" velocity="15"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Vertical link of length d1 = L along +z; Ib about its own (vertical) axis. -->
  <link name="rrr3_link_1">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.8333333333333334" ixy="0" ixz="0" iyy="0.8333333333333334" iyz="0" izz="0.1"/>
    </inertial>
  </link>

  <!-- DH frame 1: Tz(d1) Rx(alpha1 = 90 deg); joint 2 turns about its z. -->
  <joint name="rrr3_joint_2" type="revolute">
    <parent link="rrr3_link_1"/>
    <child link="rrr3_link_2"/>
    <origin xyz="0 0 1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="9000" velocity="15"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Link along +x (a2 = L); Ib about x. -->
  <link name="rrr3_link_2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.8333333333333334" iyz="0" izz="0.8333333333333334"/>
    </inertial>
  </link>

  <!-- DH frame 2: Tx(a2 = L). -->
  <joint name="rrr3_joint_3" type="revolute">
    <parent link="rrr3_link_2"/>
    <child link="rrr3_link_3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="9000" velocity="15"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="rrr3_link_3">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.8333333333333334" iyz="0" izz="0.8333333333333334"/>
    </inertial>
  </link>

  <!-- DH frame 3 (task frame origin of the seed): Tx(a3 = L). -->
  <joint name="rrr3_joint_ee" type="fixed">
    <parent link="rrr3_link_3"/>
    <child link="rrr3_link_ee"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>

  <link name="rrr3_link_ee"/>
</robot>
<!-- a character cut off at the end of the file: ð
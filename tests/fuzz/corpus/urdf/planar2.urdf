<?xml version="1.0"?>
<!--
  planar2: 2-link pendulum of seed 003 (section 2), swinging in the vertical
  x-z plane. Parameters are our choice (the seed gives none): two uniform
  rods, m = 1 kg, l = 1 m, COM at l/2, I = m l^2/12 about the COM for the
  swing axis. Joint axes are -y, so q > 0 turns counter-clockwise seen with
  x to the right and z up. q = 0: both links hang straight down (-z).
  See docs/robots.md.
-->
<robot name="planar2">
  <link name="planar2_base"/>

  <joint name="planar2_joint_1" type="revolute">
    <parent link="planar2_base"/>
    <child link="planar2_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="200" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!-- Rod along -z; ixx = iyy = m l^2/12, izz (rod axis) small but positive. -->
  <link name="planar2_link_1">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08333333333333333" ixy="0" ixz="0" iyy="0.08333333333333333" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <joint name="planar2_joint_2" type="revolute">
    <parent link="planar2_link_1"/>
    <child link="planar2_link_2"/>
    <origin xyz="0 0 -1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="200" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="planar2_link_2">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08333333333333333" ixy="0" ixz="0" iyy="0.08333333333333333" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- Tip of link 2. -->
  <joint name="planar2_joint_ee" type="fixed">
    <parent link="planar2_link_2"/>
    <child link="planar2_link_ee"/>
    <origin xyz="0 0 -1" rpy="0 0 0"/>
  </joint>

  <link name="planar2_link_ee"/>
</robot>

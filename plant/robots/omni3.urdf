<?xml version="1.0"?>
<!--
  omni3: 3-DOF Phantom-Omni-like arm (waist, shoulder, elbow) for seed 002.
  No public inertial data exists for the device: geometry and position limits
  follow the public ROS phantom_omni description (omni_description), viscous
  friction F and the diagonal inertia B-bar at q = 0 are those implied by the
  seed's PID gains; masses are our estimates. Base +y points forward (toward
  the user), z up. q = 0: upper arm horizontal forward, forearm pointing
  straight down. q2, q3 > 0 lift the upper arm / forearm. See docs/robots.md.
-->
<robot name="omni3">
  <link name="omni3_base"/>

  <!-- Waist, 0.09 m above the base plate. -->
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="omni3_link_1"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.98" upper="0.98" effort="0.5" velocity="10"/>
    <dynamics damping="0.0089" friction="0"/>
  </joint>

  <!-- Turret; izz includes the lumped drive (capstan/rotor) inertia of joint 1. -->
  <link name="omni3_link_1">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00227" ixy="0" ixz="0" iyy="0.00227" iyz="0" izz="0.00444"/>
    </inertial>
  </link>

  <!-- Shoulder, 0.035 m above the waist frame. -->
  <joint name="omni3_joint_2" type="revolute">
    <parent link="omni3_link_1"/>
    <child link="omni3_link_2"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017" friction="0"/>
  </joint>

  <!-- Upper arm along +y (0.134 m); ixx includes the lumped drive inertia of joint 2. -->
  <link name="omni3_link_2">
    <inertial>
      <origin xyz="0 0.067 0" rpy="0 0 0"/>
      <mass value="0.035"/>
      <inertia ixx="0.00269" ixy="0" ixz="0" iyy="0.001325" iyz="0" izz="0.001375"/>
    </inertial>
  </link>

  <!-- Elbow at the end of the upper arm; q3 = 0 has the forearm at -90 deg to it. -->
  <joint name="omni3_joint_3" type="revolute">
    <parent link="omni3_link_2"/>
    <child link="omni3_link_3"/>
    <origin xyz="0 0.134 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7392" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0058" friction="0"/>
  </joint>

  <!-- Forearm + gimbal + stylus along +y (0.1325 m to the gimbal centre);
       ixx includes the lumped drive inertia of joint 3. -->
  <link name="omni3_link_3">
    <inertial>
      <origin xyz="0 0.085 0" rpy="0 0 0"/>
      <mass value="0.065"/>
      <inertia ixx="0.000768" ixy="0" ixz="0" iyy="0.000338" iyz="0" izz="0.000432"/>
    </inertial>
  </link>

  <!-- Gimbal centre (stylus pivot): the positioning point of the device. -->
  <joint name="omni3_joint_ee" type="fixed">
    <parent link="omni3_link_3"/>
    <child link="omni3_link_ee"/>
    <origin xyz="0 0.1325 0" rpy="0 0 0"/>
  </joint>

  <link name="omni3_link_ee"/>
</robot>

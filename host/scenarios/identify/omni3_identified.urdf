<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/omni3.urdf as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044399122479358497"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0089032492893749565" friction="0.0049988821256470002"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067022440133047798 -2.7312386507702853e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026893892956052485" ixy="-5.0668107008728925e-08" ixz="6.5824642505172376e-08" iyy="0.0013247722161955989" iyz="-8.0180576343178324e-07" izz="0.001375034743782845"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017004747378770266" friction="0.0079990337875628093"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="1.0445409278978601e-07 0.085002130369598694 4.0584837580962938e-07" rpy="0 0 0"/>
      <mass value="0.06500009868290757"/>
      <inertia ixx="0.00076744717377676239" ixy="7.2853542732753371e-08" ixz="4.2324044390833386e-08" iyy="0.00033755611152267399" iyz="3.2011167229736145e-08" izz="0.00043233188250223686"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0057969539732665564" friction="0.0040038921465589848"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-identify/plant/robots/omni3.urdf as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044399122479148604"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0089032492902417423" friction="0.0049988821253682068"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067022440222824345 -2.7312432574167613e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.002689389292425709" ixy="-5.0668124145223111e-08" ixz="6.5824739094688174e-08" iyy="0.0013247722162024803" iyz="-8.0180601032026293e-07" izz="0.0013750347433336939"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017004747396087507" friction="0.0079990337716421989"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="1.0445412811667801e-07 0.085002130391290634 4.0585228094026709e-07" rpy="0 0 0"/>
      <mass value="0.065000098683278593"/>
      <inertia ixx="0.00076744717271131258" ixy="7.2853541188200293e-08" ixz="4.2324090640019913e-08" iyy="0.00033755611142462786" iyz="3.2011184175684454e-08" izz="0.00043233188233691094"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0057969539733771971" friction="0.0040038921452619997"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

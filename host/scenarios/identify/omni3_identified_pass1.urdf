<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with omni3 as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.004438825481090385"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088782155531191929" friction="0.0050066411690904769"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.06701639570022537 -2.2129174848914526e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026899545855470814" ixy="3.8790392315154347e-07" ixz="-2.0886278582133539e-06" iyy="0.0013251764976987708" iyz="2.145024956467536e-06" izz="0.001373572061009379"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017005702089095954" friction="0.0079995900152482896"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-7.9967820242283775e-07 0.085000148535426895 -1.2464038744327939e-06" rpy="0 0 0"/>
      <mass value="0.065000053202428465"/>
      <inertia ixx="0.00076739705359226665" ixy="5.3617857806651671e-07" ixz="-1.4405524154494913e-06" iyy="0.00034056368773562203" iyz="3.2725522132128306e-06" izz="0.00042825976746385999"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.005800798204387534" friction="0.0040001690279700911"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

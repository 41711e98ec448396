<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with omni3 as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044388247070989775"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088789108284198053" friction="0.0050067854195888764"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067017343874308119 -2.1339442007007926e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026898259453317589" ixy="1.4210429845470418e-07" ixz="-1.8637059899848082e-06" iyy="0.0013248991271564941" iyz="2.2470204832661036e-06" izz="0.0013738442107056165"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017006021949616111" friction="0.0079992638779512754"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-2.9295320465655775e-07 0.084999944836690142 -1.6372696040772253e-06" rpy="0 0 0"/>
      <mass value="0.065000060385938169"/>
      <inertia ixx="0.00076745289190096808" ixy="5.359662901838387e-07" ixz="-1.1587837882465695e-06" iyy="0.00034027182735328951" iyz="3.1395296551269565e-06" izz="0.00042855305282682758"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0058008365700367324" friction="0.0039999752979942918"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

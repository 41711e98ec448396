<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with omni3 as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044396072419665596"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088988741840387298" friction="0.0050016227958699713"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067019716943808857 -2.5452998404170715e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026884091804191598" ixy="5.8844480229235326e-07" ixz="-9.6925984249707704e-07" iyy="0.0013253358593480686" iyz="8.7390070311280268e-07" izz="0.001374178873870572"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017002974398808053" friction="0.0080006662232031244"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-1.2131006128797182e-06 0.084998239190879732 -1.9482735732070229e-07" rpy="0 0 0"/>
      <mass value="0.065000052485336302"/>
      <inertia ixx="0.00076802992646178635" ixy="-3.1489108082241349e-07" ixz="-2.0397064751824452e-07" iyy="0.00033787928655798174" iyz="3.1870432051881209e-07" izz="0.00043174703276320601"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0058004672109478322" friction="0.0039990299585641546"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

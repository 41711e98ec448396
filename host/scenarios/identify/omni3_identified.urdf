<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with omni3 as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044396056568379288"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088988727369182091" friction="0.005001625097889228"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067019649571870468 -2.537453325195288e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026884052964204204" ixy="5.8903988519495908e-07" ixz="-9.6967853579064805e-07" iyy="0.0013253389096848926" iyz="8.7276139188053919e-07" izz="0.0013741745546119216"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017002979468128759" friction="0.0080006612979271925"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-1.2143274070475778e-06 0.084998236821952969 -1.9634799996822465e-07" rpy="0 0 0"/>
      <mass value="0.065000052010711101"/>
      <inertia ixx="0.00076803010327568754" ixy="-3.1506101464425801e-07" ixz="-2.0483565058452123e-07" iyy="0.00033788108748897261" iyz="3.2026484672802396e-07" izz="0.00043174367630830228"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.0058004659831246115" friction="0.0039990302902381467"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

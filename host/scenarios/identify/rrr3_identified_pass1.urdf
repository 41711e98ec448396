<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/rrr3.urdf as the prior; base parameters in identified.json -->
<robot name="rrr3_identified">
  <link name="rrr3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.83333333333333348" ixy="0" ixz="0" iyy="0.83333333333333348" iyz="0" izz="0.099730944001307539"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_1" type="revolute">
    <parent link="rrr3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.79603682290441391" friction="1.5080438591866301"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5000000877035643 -1.5863939497071513e-05 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.099951262556412818" ixy="-0.00060670583631739254" ixz="-0.00012618228623175384" iyy="0.83311213522586236" iyz="0.00022812260182186378" izz="0.83295677900870047"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 1" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="1.2025367280582493" friction="1.9944212276044164"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.50003819633279678 -1.5412880999416717e-05 1.2618979602385769e-05" rpy="0 0 0"/>
      <mass value="9.9994048811916247"/>
      <inertia ixx="0.09990674454349581" ixy="-2.5524558908890166e-06" ixz="0.00047926109323080467" iyy="0.83292435174788615" iyz="-0.00082617353913195407" izz="0.83330283128082794"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.50125609305921948" friction="0.69795957613879744"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>

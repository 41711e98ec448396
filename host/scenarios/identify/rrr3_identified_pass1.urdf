<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/rrr3.urdf as the prior; base parameters in identified.json -->
<robot name="rrr3_identified">
  <link name="rrr3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.83333333333333348" ixy="0" ixz="0" iyy="0.83333333333333348" iyz="0" izz="0.099730882320438224"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_1" type="revolute">
    <parent link="rrr3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.79603678731366656" friction="1.508043880962068"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.50000009828857139 -1.587037686085121e-05 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.099951295532529127" ixy="-0.00060667582792223781" ixz="-0.00012615326060486773" iyy="0.83311193471674327" iyz="0.00022804160929400997" izz="0.83295653673923864"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 1" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="1.2025358977776637" friction="1.9944221907393078"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.5000381996315878 -1.5401673682294039e-05 1.2616077024945764e-05" rpy="0 0 0"/>
      <mass value="9.9994047559653385"/>
      <inertia ixx="0.099906717427040173" ixy="-2.5111210815097852e-06" ixz="0.00047926934980260734" iyy="0.8329243155112791" iyz="-0.00082611306297383823" izz="0.8333030473605918"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.5012576610993722" friction="0.69795852255243007"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>

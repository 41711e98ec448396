<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/omni3.urdf as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044398839072141054"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0089019785299973512" friction="0.0049993358282327087"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067018430687991445 -1.7373351848177422e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026894571509746418" ixy="-9.0477630548770074e-08" ixz="-5.196304835655645e-08" iyy="0.0013247411995079017" iyz="-7.8085545050485681e-07" izz="0.0013750562453261974"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.01700565463337872" friction="0.0079985435449564397"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="1.8652288340186523e-07 0.085002632624830168 -1.154176057649447e-06" rpy="0 0 0"/>
      <mass value="0.065000080807317964"/>
      <inertia ixx="0.00076756240045868624" ixy="6.2183068892485136e-08" ixz="1.7842598660451028e-08" iyy="0.00033764341206267906" iyz="5.3498460325739511e-08" izz="0.0004322108202364077"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.005801225136118705" friction="0.0039988753694249748"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

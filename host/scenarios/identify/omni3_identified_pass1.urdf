<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/omni3.urdf as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044388620996192894"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088780748731749799" friction="0.0050063126106669829"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067023441370828649 -3.6617446740258547e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026900265510167529" ixy="1.2401006068734734e-06" ixz="-1.9227247980443449e-06" iyy="0.001325934074252027" iyz="3.0482799907800688e-06" izz="0.0013728180191763409"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017004326628371716" friction="0.0080004266349879109"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-2.5565121400769013e-06 0.084999927456857777 1.0089971135740762e-06" rpy="0 0 0"/>
      <mass value="0.065000075186831235"/>
      <inertia ixx="0.00076715807233485836" ixy="8.1444356298824746e-07" ixz="-2.0252685060953334e-06" iyy="0.00034103682884426033" iyz="3.9964492290340822e-06" izz="0.00042782552823665532"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.005796438536382004" friction="0.0040056201652251197"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

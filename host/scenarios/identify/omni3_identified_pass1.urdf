<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/omni3.urdf as the prior; base parameters in identified.json -->
<robot name="omni3_identified">
  <link name="omni3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0022699999999999999" ixy="0" ixz="0" iyy="0.0022699999999999999" iyz="0" izz="0.0044388621003860007"/>
    </inertial>
  </link>
  <joint name="omni3_joint_1" type="revolute">
    <parent link="omni3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.089999999999999997" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.97999999999999998" upper="0.97999999999999998" effort="0.5" velocity="10"/>
    <dynamics damping="0.0088780748627279703" friction="0.0050063126155701172"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0.067023441263043673 -3.6617416641348943e-05" rpy="0 0 0"/>
      <mass value="0.035000000000000003"/>
      <inertia ixx="0.0026900265597384907" ixy="1.240103763349471e-06" ixz="-1.9227266611800443e-06" iyy="0.0013259340765796256" iyz="3.0482836185826737e-06" izz="0.0013728180181212192"/>
    </inertial>
  </link>
  <joint name="omni3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.035000000000000003" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="0.5" velocity="10"/>
    <dynamics damping="0.017004326617865741" friction="0.0080004266436423527"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-2.5565186472812285e-06 0.084999927450973206 1.0089962931390074e-06" rpy="0 0 0"/>
      <mass value="0.065000075186445225"/>
      <inertia ixx="0.00076715807250306582" ixy="8.1444350211089803e-07" ixz="-2.0252691525259018e-06" iyy="0.00034103682921114096" iyz="3.9964503920416836e-06" izz="0.00042782552870429514"/>
    </inertial>
  </link>
  <joint name="omni3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.13400000000000001 0" rpy="-1.5707963267948963 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.73919999999999997" upper="1.3208" effort="0.5" velocity="10"/>
    <dynamics damping="0.005796438535371139" friction="0.0040056201669892554"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="0 0.13250000000000001 0" rpy="0 0 0"/>
  </joint>
</robot>

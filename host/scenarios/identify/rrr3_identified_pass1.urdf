<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with rrr3 as the prior; base parameters in identified.json -->
<robot name="rrr3_identified">
  <link name="rrr3_base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.83333333333333348" ixy="0" ixz="0" iyy="0.83333333333333348" iyz="0" izz="0.099982428340156485"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_1" type="revolute">
    <parent link="rrr3_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.7972494638133496" friction="1.5060217140724343"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.49998164687116003 -1.5703985018847093e-05 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.099829695733020307" ixy="-0.00065700255383649843" ixz="-0.00013843973690678011" iyy="0.8336695913943446" iyz="0.0005194755224220024" izz="0.83310243460604827"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 1" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="1.204905626571996" friction="1.9899912863973825"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.5000368899608868 -2.2032415279344998e-05 1.3844590086895051e-05" rpy="0 0 0"/>
      <mass value="9.9995547746714255"/>
      <inertia ixx="0.099905896698022412" ixy="-0.00020014877740380483" ixz="0.00034665513018724729" iyy="0.83315226582766222" iyz="-0.00078586500647841835" izz="0.83325702073669827"/>
    </inertial>
  </link>
  <joint name="rrr3_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="9000" velocity="15"/>
    <dynamics damping="0.50370138299919109" friction="0.69450155915477574"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link3"/>
    <child link="ee"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>

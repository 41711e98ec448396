<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with iiwa14 as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019953888502220903"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.79971959837959661" friction="1.9999352515770346"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00032071428570427062 0.05902027750951705 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050124434567455828" ixy="7.7925293398147219e-05" ixz="-0.00014173080907968179" iyy="0.017819829874951228" iyz="0.00019659761243574422" izz="0.043655968068815824"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80192467055753858" friction="1.9990216723673113"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-9.0401018115092201e-06 0.029981003421903178 0.1299993597872745" rpy="0 0 0"/>
      <mass value="3.0000082061964681"/>
      <inertia ixx="0.080171938241795443" ixy="-0.00027524927363712363" ixz="-0.00022331228163527714" iyy="0.074631793126225615" iyz="-0.00035474349414436543" izz="0.0096553488448864813"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.60113614614284183" friction="1.4991620454912615"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-6.5554106633848564e-06 0.066990592042108429 0.033993311936453004" rpy="0 0 0"/>
      <mass value="2.6999987155369696"/>
      <inertia ixx="0.030030233925119759" ixy="-1.5611197517396217e-05" ixz="-0.00018509254819813888" iyy="0.009795738667347063" iyz="6.3991248080847753e-05" izz="0.029006664928234005"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.59940575697406517" friction="1.500665232670666"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.00011646523876997428 0.021007411267453226 0.075991493423365836" rpy="0 0 0"/>
      <mass value="1.6999949951833042"/>
      <inertia ixx="0.019866679008400945" ixy="-9.7481735506773146e-05" ixz="6.1597686886478184e-05" iyy="0.018166092667276423" iyz="-3.9656848973607453e-05" izz="0.0049756585899577025"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40103250243712435" friction="0.79902908137679896"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="-1.7478624623964125e-05 0.00060841519725347566 0.00038823524287321661" rpy="0 0 0"/>
      <mass value="1.799993136688212"/>
      <inertia ixx="0.004930656532142294" ixy="2.6268179586305183e-06" ixz="4.6651103741286785e-05" iyy="0.0035105288804879358" iyz="4.311718528456675e-05" izz="0.0046631620947683245"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20101155845258001" friction="0.39893487680240136"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="-5.0135585136853786e-05 9.2291749010402666e-05 0.019993572451493323" rpy="0 0 0"/>
      <mass value="0.29999366676398725"/>
      <inertia ixx="0.0009497207847379937" ixy="1.9407973988609684e-05" ixz="-6.7649558945597843e-05" iyy="0.00094427429280960473" iyz="-1.6402727436646084e-06" izz="0.0010007713358232866"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20000861642445933" friction="0.40005370622607916"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

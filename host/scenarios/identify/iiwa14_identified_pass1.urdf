<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with iiwa14 as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019925442574931052"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.79957626011282312" friction="2.0000285557820705"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00031699529837934969 0.059023049189560806 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050078110125650166" ixy="8.0475046222467874e-05" ixz="-9.8656489830768068e-05" iyy="0.017836409162670853" iyz="0.00020693794413885469" izz="0.043654859308888308"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80178204137975106" friction="1.9991499906584425"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-8.943378375325955e-06 0.02998059753813204 0.12999692717639638" rpy="0 0 0"/>
      <mass value="3.0000085988270975"/>
      <inertia ixx="0.080164488226310324" ixy="-0.00027011268123561201" ixz="-0.00024117581224090748" iyy="0.074598272103802959" iyz="-0.00038206465082337403" izz="0.0096548376547501459"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.60120644953190405" friction="1.4990951921978062"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-7.8293490454275988e-06 0.066991177750698336 0.033991648826521434" rpy="0 0 0"/>
      <mass value="2.6999954647832958"/>
      <inertia ixx="0.030020501980605643" ixy="-3.4283714287193489e-06" ixz="-0.00016221582470700622" iyy="0.0097958940319028444" iyz="5.0860527391165256e-05" izz="0.029014678350062585"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.59953054592990096" friction="1.5005718732488202"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.00011553306320729943 0.021007517473274975 0.075992077676727929" rpy="0 0 0"/>
      <mass value="1.6999919404361419"/>
      <inertia ixx="0.019866264115793564" ixy="-9.077761130041666e-05" ixz="5.7890211670905511e-05" iyy="0.018164602137134635" iyz="-2.7504704429914817e-05" izz="0.0049792992927554123"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40094115393157576" friction="0.7991161353183891"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="-1.1299463064633057e-05 0.00060769697040877039 0.00038962256150809713" rpy="0 0 0"/>
      <mass value="1.7999901701227485"/>
      <inertia ixx="0.0049393256882793724" ixy="3.9537116953951736e-06" ixz="4.8796313114289107e-05" iyy="0.0035052289653369254" iyz="3.2383863573992241e-05" izz="0.0046609092598495537"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20094420902524202" friction="0.39900115517705098"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="-1.3115157494886413e-05 7.8126838459199874e-05 0.019992922958645916" rpy="0 0 0"/>
      <mass value="0.29999063742290455"/>
      <inertia ixx="0.00095355624922212204" ixy="1.7021817641197168e-05" ixz="-5.2323700903410351e-05" iyy="0.00094687305551357853" iyz="3.2237975812056553e-06" izz="0.0010051111086916658"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20001321569735497" friction="0.40008609845946563"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

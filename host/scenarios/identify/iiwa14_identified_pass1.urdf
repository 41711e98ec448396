<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.020020325282152189"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.79985841322136042" friction="2.0001951212897087"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.0003096223630400472 0.059017799174213084 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.05009343520164683" ixy="7.8858814456945553e-05" ixz="-6.7419793087538201e-05" iyy="0.017918464139003599" iyz="6.0018288390115831e-05" izz="0.04372175173643067"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80156409983166887" friction="1.9994070572795655"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-5.8511198832935028e-06 0.029997054630152561 0.13000050382689113" rpy="0 0 0"/>
      <mass value="3.0000075345647419"/>
      <inertia ixx="0.079939136175285835" ixy="-8.3655255541440653e-05" ixz="-5.3276151494047033e-05" iyy="0.074892361798092" iyz="-9.8131511025448953e-05" izz="0.0099473369957632819"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59963188652509969" friction="1.5002850247185984"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-3.3401475704233157e-06 0.06700773253616342 0.03399543889343689" rpy="0 0 0"/>
      <mass value="2.7000002701216617"/>
      <inertia ixx="0.029939624491216281" ixy="-5.646258971797995e-05" ixz="-5.553836003447681e-05" iyy="0.0099451974475022152" iyz="-3.9352922832436646e-06" izz="0.028900473109414519"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.60030318192748666" friction="1.5001199659603053"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="9.8847694891872001e-05 0.02099668670918545 0.075978668571361083" rpy="0 0 0"/>
      <mass value="1.6999988443717216"/>
      <inertia ixx="0.019971802061148021" ixy="3.7812144978943197e-06" ixz="1.1786322810123808e-06" iyy="0.017884329857399604" iyz="-8.0014687641460913e-06" izz="0.0050116351701674612"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.39996225502349569" friction="0.80002914631551569"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.419083859908402e-06 0.00060090909327310349 0.0004023309943356557" rpy="0 0 0"/>
      <mass value="1.7999838058754851"/>
      <inertia ixx="0.0049906971775322264" ixy="3.5093167768265185e-06" ixz="-1.7833676715276254e-06" iyy="0.0035867389085307735" iyz="-1.0812620977208123e-06" izz="0.0046956454586099027"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19993606116902218" friction="0.40006968478867366"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="-6.3131181061077104e-06 -2.1204607897211714e-05 0.019999127832038856" rpy="0 0 0"/>
      <mass value="0.29998384807494166"/>
      <inertia ixx="0.00099324785231694667" ixy="2.7228316671034877e-06" ixz="6.6304064680225788e-06" iyy="0.00099313578186092629" iyz="-1.8132793122802701e-06" izz="0.00098805618950862707"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19996437810347517" friction="0.3999757575149136"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

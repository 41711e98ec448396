<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.020020325282558996"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.7998584132280836" friction="2.00019512128554"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00030962236313580562 0.059017799174293353 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050093435201870248" ixy="7.8858813330658474e-05" ixz="-6.74197955290605e-05" iyy="0.017918464139148847" iyz="6.0018288091363489e-05" izz="0.04372175173320407"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80156409983372734" friction="1.99940705728081"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-5.8511200634681384e-06 0.029997054630061956 0.13000050382660153" rpy="0 0 0"/>
      <mass value="3.0000075345646851"/>
      <inertia ixx="0.079939136175040809" ixy="-8.3655258105039211e-05" ixz="-5.3276150983824018e-05" iyy="0.074892361795879964" iyz="-9.8131508284440144e-05" izz="0.0099473369983289206"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59963188652239163" friction="1.500285024717763"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-3.3401472976498398e-06 0.067007732536061779 0.033995438893766688" rpy="0 0 0"/>
      <mass value="2.7000002701212802"/>
      <inertia ixx="0.029939624492957957" ixy="-5.6462589353594629e-05" ixz="-5.553836154382985e-05" iyy="0.0099451974477398793" iyz="-3.9352909961109378e-06" izz="0.028900473110995924"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.60030318190989551" friction="1.5001199659670772"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="9.884769476960251e-05 0.020996686709613903 0.075978668571916749" rpy="0 0 0"/>
      <mass value="1.6999988443713974"/>
      <inertia ixx="0.019971802059731987" ixy="3.7812132055718682e-06" ixz="1.1786314858235064e-06" iyy="0.017884329861808091" iyz="-8.0014679118963969e-06" izz="0.0050116351714384897"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.39996225502866983" friction="0.80002914631276012"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.4190839072547723e-06 0.00060090909326074163 0.0004023309940278732" rpy="0 0 0"/>
      <mass value="1.7999838058755124"/>
      <inertia ixx="0.0049906971750961733" ixy="3.5093190734420458e-06" ixz="-1.7833680842433267e-06" iyy="0.0035867389110252573" iyz="-1.0812605680379346e-06" izz="0.0046956454599732401"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19993606119088203" friction="0.40006968477086391"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="-6.3131214282340919e-06 -2.1204606081754682e-05 0.019999127831383925" rpy="0 0 0"/>
      <mass value="0.29998384807496031"/>
      <inertia ixx="0.00099324785106233199" ixy="2.7228316639427949e-06" ixz="6.6304055125997507e-06" iyy="0.00099313578205803858" iyz="-1.8132801939181997e-06" izz="0.00098805618891288985"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19996437809903389" friction="0.39997575751496728"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

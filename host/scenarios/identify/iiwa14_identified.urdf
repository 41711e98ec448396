<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-identify/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019987724784911447"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.8001761467070525" friction="1.9999366654377468"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00031681602969545658 0.059007114776539353 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050004632947105554" ixy="3.5058731831662032e-05" ixz="-9.9961134408311345e-06" iyy="0.017979691971212457" iyz="1.999592607379759e-05" izz="0.043951786916324773"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80172635985398899" friction="1.9992841964252099"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-1.6148001539171309e-06 0.029997364813311046 0.13000428084512458" rpy="0 0 0"/>
      <mass value="3.0000042799864399"/>
      <inertia ixx="0.079924007194090721" ixy="2.2008933937566416e-05" ixz="-4.3273928915083587e-06" iyy="0.075032818465159912" iyz="-0.00010489712809478961" izz="0.010005998338997148"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59974704591866146" friction="1.5001906261291251"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-2.1921868931230389e-06 0.067001442845645978 0.033994489324193113" rpy="0 0 0"/>
      <mass value="2.7000054574426664"/>
      <inertia ixx="0.029968447565392336" ixy="-3.0420420895301315e-05" ixz="-8.6064870853187707e-05" iyy="0.0099654927062940227" iyz="4.4032196567884638e-06" izz="0.028941658344235725"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.60022517217932103" friction="1.5001168031940073"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.00010111866177992566 0.020997328065304865 0.075982870971043559" rpy="0 0 0"/>
      <mass value="1.7000031866277061"/>
      <inertia ixx="0.019956821772735951" ixy="-1.919218297693683e-05" ixz="6.185813142482197e-07" iyy="0.01796237529773332" iyz="-1.8171389349620672e-05" izz="0.0050170798309249112"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40006376591655424" friction="0.79996130150649136"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.2959712253241763e-06 0.00060087743148695726 0.00040042632813384535" rpy="0 0 0"/>
      <mass value="1.7999927929553226"/>
      <inertia ixx="0.0049855520212498871" ixy="3.3781319057327817e-06" ixz="-1.000913469828008e-06" iyy="0.003583560872482518" iyz="-5.2792476903744701e-06" izz="0.0047005773323624779"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19994945602341974" friction="0.40005467058600924"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="3.2731057677402205e-07 -1.6890232161178132e-05 0.01999824037388185" rpy="0 0 0"/>
      <mass value="0.29999282955768591"/>
      <inertia ixx="0.00099144197748676256" ixy="-9.1480645727586818e-07" ixz="7.8914842382784133e-06" iyy="0.00099473966566917594" iyz="9.1099723040150574e-07" izz="0.00099090775124297524"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19998320491391419" friction="0.39997739472899269"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019987724784491866"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80017614670796855" friction="1.9999366654378468"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00031681602967565525 0.059007114776497449 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050004632946571537" ixy="3.5058732888243747e-05" ixz="-9.9961130938565357e-06" iyy="0.017979691971346714" iyz="1.9995926337690664e-05" izz="0.043951786918402611"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80172635986440788" friction="1.9992841964181485"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-1.6148001447121803e-06 0.029997364813208773 0.13000428084527255" rpy="0 0 0"/>
      <mass value="3.0000042799864683"/>
      <inertia ixx="0.079924007196030086" ixy="2.2008934583216816e-05" ixz="-4.3273917279369654e-06" iyy="0.075032818464511403" iyz="-0.00010489712927366779" izz="0.010005998337565705"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.5997470459077785" friction="1.5001906261374502"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-2.1921870758462136e-06 0.0670014428456501 0.033994489324212" rpy="0 0 0"/>
      <mass value="2.7000054574428614"/>
      <inertia ixx="0.029968447564548032" ixy="-3.0420421655094294e-05" ixz="-8.606487064008903e-05" iyy="0.0099654927077156164" iyz="4.4032201840706747e-06" izz="0.028941658343692674"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.60022517219194182" friction="1.5001168031868763"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.00010111866205422578 0.020997328065078615 0.075982870970751668" rpy="0 0 0"/>
      <mass value="1.7000031866278587"/>
      <inertia ixx="0.019956821772549583" ixy="-1.9192182533367661e-05" ixz="6.18581549343644e-07" iyy="0.017962375296705801" iyz="-1.8171389684588837e-05" izz="0.005017079830500433"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40006376591650245" friction="0.79996130150636346"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.2959711731214544e-06 0.00060087743151094773 0.00040042632831036463" rpy="0 0 0"/>
      <mass value="1.7999927929553066"/>
      <inertia ixx="0.004985552022584599" ixy="3.3781303929086601e-06" ixz="-1.0009131000254818e-06" iyy="0.0035835608704297985" iyz="-5.279248950475078e-06" izz="0.0047005773316240018"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19994945600678016" friction="0.40005467059953181"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="3.2731331190026296e-07 -1.6890233376067253e-05 0.019998240374348508" rpy="0 0 0"/>
      <mass value="0.29999282955767731"/>
      <inertia ixx="0.00099144197819058628" ixy="-9.1480660235096506e-07" ixz="7.8914850932224196e-06" iyy="0.00099473966555074203" iyz="9.1099805856717314e-07" izz="0.00099090775177468685"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19998320491823218" friction="0.39997739472875121"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

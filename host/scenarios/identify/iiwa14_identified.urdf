<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019987724783882239"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80017614670769543" friction="1.9999366654386417"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00031681602956992196 0.059007114776423251 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050004632945930813" ixy="3.5058733541940638e-05" ixz="-9.9961126702623857e-06" iyy="0.017979691971413105" iyz="1.9995926973699271e-05" izz="0.043951786920898989"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80172635987251584" friction="1.9992841964133112"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-1.6148000809428977e-06 0.029997364813075387 0.13000428084541643" rpy="0 0 0"/>
      <mass value="3.0000042799864826"/>
      <inertia ixx="0.079924007197945499" ixy="2.2008935602816883e-05" ixz="-4.3273912049781673e-06" iyy="0.075032818464180362" iyz="-0.000104897130992666" izz="0.010005998336163374"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59974704589498418" friction="1.5001906261474283"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-2.192187365421856e-06 0.067001442845681283 0.033994489324223567" rpy="0 0 0"/>
      <mass value="2.7000054574430519"/>
      <inertia ixx="0.029968447563472896" ixy="-3.0420422106575144e-05" ixz="-8.6064870096608839e-05" iyy="0.0099654927093515006" iyz="4.403220018961429e-06" izz="0.028941658343574345"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.60022517219766547" friction="1.5001168031847731"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.00010111866237690836 0.020997328064796532 0.075982870970547914" rpy="0 0 0"/>
      <mass value="1.700003186628027"/>
      <inertia ixx="0.019956821772462434" ixy="-1.9192182149551761e-05" ixz="6.1858155581777601e-07" iyy="0.0179623752957494" iyz="-1.8171390052160695e-05" izz="0.0050170798299398458"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40006376591690912" friction="0.79996130150591926"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.2959711218836276e-06 0.00060087743153683696 0.00040042632853600239" rpy="0 0 0"/>
      <mass value="1.7999927929553488"/>
      <inertia ixx="0.0049855520241881566" ixy="3.3781286198556516e-06" ixz="-1.0009125923692206e-06" iyy="0.0035835608680861134" iyz="-5.2792503368239757e-06" izz="0.0047005773306281282"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19994945598730512" friction="0.40005467061540367"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="3.2731642075247626e-07 -1.6890234849579361e-05 0.019998240374828984" rpy="0 0 0"/>
      <mass value="0.29999282955772744"/>
      <inertia ixx="0.00099144197907683807" ixy="-9.1480665261259308e-07" ixz="7.8914860229875736e-06" iyy="0.00099473966526102521" iyz="9.1099899911479924e-07" izz="0.00099090775234772998"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.19998320492289368" friction="0.39997739472858329"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with iiwa14 as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.020062715354049059"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.79982098748941832" friction="2.000133962350501"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00030967524074935115 0.058992699124575915 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050151689349466011" ixy="-8.689284452199912e-05" ixz="0.00010046280556273626" iyy="0.017914448209553145" iyz="0.00027846080686538821" izz="0.043975842110916666"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80128677784907421" friction="1.9998216151138826"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="6.8447644002760316e-06 0.029971228192821452 0.13000675607668563" rpy="0 0 0"/>
      <mass value="2.9999990740597746"/>
      <inertia ixx="0.080024794727390255" ixy="-2.0785714280211741e-05" ixz="-4.052441610678448e-05" iyy="0.075090537407606586" iyz="-0.00024590867368094564" izz="0.010013573083762675"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59972176107082042" friction="1.499993380633498"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="1.0779412383600702e-05 0.06699312171630975 0.034013085580132621" rpy="0 0 0"/>
      <mass value="2.7000090195628244"/>
      <inertia ixx="0.030039982703985592" ixy="2.7878999389202734e-07" ixz="8.9526720870661981e-06" iyy="0.0099909057493740537" iyz="-1.7405898845422423e-05" izz="0.028991340883590802"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.59975039732334201" friction="1.5000897066801846"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="9.5764818150538542e-05 0.020970284210700147 0.075995392484878438" rpy="0 0 0"/>
      <mass value="1.7000066863981906"/>
      <inertia ixx="0.020003589934135771" ixy="2.647048684383851e-06" ixz="1.8604522929294302e-06" iyy="0.018029674002043979" iyz="-2.3929440689420944e-05" izz="0.00496616226452794"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.39997032022530848" friction="0.80003055941904477"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="3.4988440512877723e-06 0.00060061024909246043 0.0004255986407116837" rpy="0 0 0"/>
      <mass value="1.8000064473400985"/>
      <inertia ixx="0.004981483573582436" ixy="-1.4002843988067762e-05" ixz="3.7806926907897414e-06" iyy="0.0035828033254813366" iyz="-2.3369889011702764e-07" izz="0.0047092590932345767"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20001194846099757" friction="0.39999296229589898"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="1.2119063817489049e-05 1.0384954078170437e-05 0.019998265717816585" rpy="0 0 0"/>
      <mass value="0.3000064761577913"/>
      <inertia ixx="0.00098913651571535936" ixy="5.2159712705592737e-06" ixz="-3.5922044698170108e-06" iyy="0.0010016832226612895" iyz="4.9179593320949833e-06" izz="0.00099945690232302415"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20000263588448897" friction="0.39998917349468455"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with /work/wt-id2/plant/robots/iiwa14.urdf as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.019902749635478483"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80019658534969895" friction="1.9998457239458625"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00031668476080007671 0.059001272162044364 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050024192795694242" ixy="0.00013117969483033017" ixz="-6.0466837718398522e-05" iyy="0.017877915215874812" iyz="-2.9150115113870181e-05" izz="0.04399170321742079"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80136379555551673" friction="1.9995325788234564"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="6.4458754290688783e-06 0.0299993641969616 0.13000395655682287" rpy="0 0 0"/>
      <mass value="3.0000017573483455"/>
      <inertia ixx="0.079980206510869012" ixy="-2.7429208238050431e-05" ixz="-4.2538621534322766e-05" iyy="0.075030812605694247" iyz="-0.00011499945354546785" izz="0.0099346145983971353"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.60066333761126078" friction="1.4994786626500367"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-7.8993690439401657e-06 0.06700139881906815 0.033991434119131129" rpy="0 0 0"/>
      <mass value="2.7000051603937774"/>
      <inertia ixx="0.029932601349312395" ixy="-3.9824187165367335e-05" ixz="-6.2520068373354427e-05" iyy="0.0099877136612429914" iyz="1.6618096578894549e-05" izz="0.028996876514820105"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.6000346209807671" friction="1.5001049447225019"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="9.9009434574947398e-05 0.021000505444543675 0.075986850772189279" rpy="0 0 0"/>
      <mass value="1.7000035031289424"/>
      <inertia ixx="0.019960305580692245" ixy="-3.4953026544357731e-05" ixz="-1.4238413236885769e-05" iyy="0.017975381624589837" iyz="2.0497169160972953e-06" izz="0.0049208164398948286"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.40057688833691674" friction="0.79939800031625863"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="2.0467623463166435e-05 0.00060054477464065766 0.00039977588799941554" rpy="0 0 0"/>
      <mass value="1.7999954446238753"/>
      <inertia ixx="0.0049378970819184643" ixy="2.3117834798723593e-05" ixz="-2.5105196117153192e-05" iyy="0.0035399213494285904" iyz="-1.851893702397819e-06" izz="0.0047341862762551885"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.2008362596066422" friction="0.39917188185053049"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="8.1565573885233317e-05 -1.6198223415363693e-05 0.019988496486630817" rpy="0 0 0"/>
      <mass value="0.29999534068759065"/>
      <inertia ixx="0.0009760489084581185" ixy="-4.7354116869057035e-05" ixz="2.2495528101491957e-05" iyy="0.00099631488514651803" iyz="1.3297715238145479e-05" izz="0.0010228557570280566"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20017339890518804" friction="0.39995621553251504"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- identified by tauq identify from 1 log(s) with iiwa14 as the prior; base parameters in identified.json -->
<robot name="iiwa14_identified">
  <link name="iiwa_link_0"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.029999999999999999 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.10000000000000001" ixy="0" ixz="0" iyy="0.090000000000000011" iyz="0" izz="0.020062578200380758"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="320" velocity="1.4835"/>
    <dynamics damping="0.79981956932826126" friction="2.0001349418102667"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.00030973906663809739 0.058992669883354797 0.042000000000000003" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.050151322379033969" ixy="-8.7330857924435167e-05" ixz="0.00010041975713754923" iyy="0.017914691668323282" iyz="0.00027832824288871912" izz="0.043976605204820655"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.20250000000000001" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="320" velocity="1.4835"/>
    <dynamics damping="0.80128575041370453" friction="1.9998218452296477"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="6.9873687689241684e-06 0.0299711822737426 0.13000676772034248" rpy="0 0 0"/>
      <mass value="2.9999990655588009"/>
      <inertia ixx="0.08002536204762084" ixy="-2.0572256632087287e-05" ixz="-4.0709150208949241e-05" iyy="0.075090329150232366" iyz="-0.00024650161632580603" izz="0.010013426235244254"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0.20449999999999999 0" rpy="1.5707963267948963 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7453000000000001"/>
    <dynamics damping="0.59972213641640648" friction="1.4999939141427368"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="1.0678398018059673e-05 0.066993090989348567 0.034013090518145855" rpy="0 0 0"/>
      <mass value="2.700009035472958"/>
      <inertia ixx="0.030039853207187849" ixy="1.162015264795088e-06" ixz="9.0674436588689791e-06" iyy="0.0099914573319724552" iyz="-1.812072162500275e-05" izz="0.028991618342280603"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.3089999999999999"/>
    <dynamics damping="0.59974942320141822" friction="1.5000893590841651"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="9.5545412220757157e-05 0.020970421652635258 0.075995371602839271" rpy="0 0 0"/>
      <mass value="1.7000066915143355"/>
      <inertia ixx="0.020003680114785892" ixy="2.9413746584808327e-06" ixz="1.4183903584440932e-06" iyy="0.018029711615505727" iyz="-2.3896470722024974e-05" izz="0.0049653859211909838"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.1845 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.2688999999999999"/>
    <dynamics damping="0.39996979357674611" friction="0.80003152957588819"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="3.644283726139672e-06 0.00060058042748154493 0.00042547068351170872" rpy="0 0 0"/>
      <mass value="1.8000064507781366"/>
      <inertia ixx="0.0049816503385100444" ixy="-1.4110226145082726e-05" ixz="3.5382195894180159e-06" iyy="0.0035819650186710108" iyz="-1.3422366640156493e-07" izz="0.0047091910340602292"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20001398547161275" friction="0.39999291699633593"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="1.2379444685011088e-05 1.1946271616362581e-05 0.019998139941356768" rpy="0 0 0"/>
      <mass value="0.3000064758934789"/>
      <inertia ixx="0.00098880294849999404" ixy="5.3395908193090767e-06" ixz="-3.4462228438169782e-06" iyy="0.0010021181787904423" iyz="5.0877665425967641e-06" izz="0.0010000556067299049"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0.081000000000000003 0" rpy="1.5707963267948968 1.2246467991473532e-16 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900763" upper="3.0543261909900763" effort="40" velocity="2.3561999999999999"/>
    <dynamics damping="0.20000335427842408" friction="0.39998726332615592"/>
  </joint>
  <link name="ee"/>
  <joint name="ee_fixed" type="fixed">
    <parent link="link7"/>
    <child link="ee"/>
    <origin xyz="0 0 0.044999999999999998" rpy="0 -1.5707963267948963 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!--
  The differential-drive robot of Table 1 of the paper:
    m_G = 10 kg, I_G = 4 kg m^2, a = 0.2 m,
    m_W = 2 kg,  I_W = 0.1 kg m^2, I_D = 0.05 kg m^2,
    b = 0.3 m,   r = 0.15 m.
  Frames follow REP-103 (x forward, y left, z up). base_link sits at M, the
  midpoint of the wheel axle; the platform centre of mass G is a = 0.2 m ahead
  of it. The caster carries no mass so that the platform keeps exactly
  m_G = 10 kg and I_G = 4 kg m^2 about G.
  Note: I_W = 0.1 kg m^2 exceeds m_W r^2 = 0.045 kg m^2, which no real wheel
  can do; these are the paper's values, and the loader warns about them.
-->
<robot name="wmr_table1">

  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>

  <!-- Platform: 10 kg, G at (0.2 0 0); a flat plate, ixx + iyy >= izz = 4. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1.2" ixy="0" ixz="0" iyy="2.9" iyz="0" izz="4"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.9 0.5 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.9 0.5 0.1"/></geometry>
    </collision>
  </link>

  <!-- Drive wheels: axle along y, r = 0.15 m, 2 kg,
       I_W = iyy = 0.1 (about the axle), I_D = izz = ixx = 0.05 (a diameter). -->
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.3 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.3 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Massless ball caster at the front, touching the ground (z = -r). -->
  <link name="caster_link">
    <visual>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="0.45 0 -0.1" rpy="0 0 0"/>
  </joint>

<gazebo a0="0" a1="1" a2="2" a3="3" a4="4" a5="5" a6="6" a7="7" a8="8" a9="9" a10="10" a11="11" a12="12" a13="13" a14="14" a15="15" a16="16" a17="17" a18="18" a19="19" a20="20" a21="21" a22="22" a23="23" a24="24" a25="25" a26="26" a27="27" a28="28" a29="29" a30="30" a31="31" a32="32" a33="33" a34="34" a35="35" a36="36" a37="37" a38="38" a39="39" a40="40" a41="41" a42="42" a43="43" a44="44" a45="45" a46="46" a47="47" a48="48" a49="49" a50="50" a51="51" a52="52" a53="53" a54="54" a55="55" a56="56" a57="57" a58="58" a59="59" a60="60" a61="61" a62="62" a63="63" a64="64" a65="65" a66="66" a67="67" a68="68" a69="69" a70="70" a71="71" a72="72" a73="73" a74="74" a75="75" a76="76" a77="77" a78="78" a79="79" a80="80" a81="81" a82="82" a83="83" a84="84" a85="85" a86="86" a87="87" a88="88" a89="89" a90="90" a91="91" a92="92" a93="93" a94="94" a95="95" a96="96" a97="97" a98="98" a99="99" a100="100"/>
</robot>

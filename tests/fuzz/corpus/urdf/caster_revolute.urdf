<?xml version="1.0"?>
<!-- revolute wheels in rotated frames, a swivel caster with its own wheel, a fixed payload -->
<robot name="c">
  <link name="base_link"><inertial><origin xyz="0.15 0 0.05" rpy="0 0 0.1"/><mass value="8"/><inertia ixx="0.5" ixy="0.01" ixz="0" iyy="0.8" iyz="0" izz="1.1"/></inertial></link>
  <link name="payload"><inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="payload_joint" type="fixed"><parent link="base_link"/><child link="payload"/><origin xyz="0.1 0 0.2"/></joint>
  <link name="right_wheel"><inertial><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial>
    <collision><geometry><cylinder radius="0.12" length="0.04"/></geometry></collision><visual><geometry><mesh filename="package://wheel.dae" scale="1 1 1"/></geometry></visual></link>
  <joint name="right_wheel_joint" type="revolute"><parent link="base_link"/><child link="right_wheel"/><origin xyz="0 -0.25 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 -1"/><limit lower="-1e9" upper="1e9" effort="10" velocity="10"/></joint>
  <link name="left_wheel"><inertial><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial>
    <collision><geometry><cylinder radius="0.12" length="0.04"/></geometry></collision></link>
  <joint name="left_wheel_joint" type="revolute"><parent link="base_link"/><child link="left_wheel"/><origin xyz="0 0.25 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit lower="-1e9" upper="1e9" effort="10" velocity="10"/></joint>
  <link name="caster_swivel"><inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="caster_swivel_joint" type="continuous"><parent link="base_link"/><child link="caster_swivel"/><origin xyz="0.4 0 -0.05"/><axis xyz="0 0 1"/></joint>
  <link name="caster_wheel"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="caster_wheel_joint" type="continuous"><parent link="caster_swivel"/><child link="caster_wheel"/><origin xyz="-0.03 0 -0.04"/><axis xyz="0 1 0"/></joint>
</robot>

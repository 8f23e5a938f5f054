<?xml version="1.0"?>
<!-- wmr-asmc test robot (tests/urdf/test_urdf.cpp, "drive motors from the wheel joints' <limit>"):
     a small two-wheel robot; no <limit> on the wheel joints: no motor model -->
<robot name="motor_test">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.01 0 0.05"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <link name="right_wheel">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="0.000015" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000015"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.08 0.033"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="0.000015" ixy="0" ixz="0" iyy="0.000025" iyz="0" izz="0.000015"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.08 0.033"/>
    <axis xyz="0 1 0"/>
  </joint>
  <!-- Ball caster behind the axle (massless; docs/URDF.md "Casters"): its
       contact 0.07 m behind M, so the loader needs no fallback caster. -->
  <link name="caster_link">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.07 0 0.01"/>
  </joint>
</robot>

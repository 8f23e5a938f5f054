<?xml version="1.0"?>
<!-- A xacro file saved as .urdf without running xacro. -->
<robot name="wmr" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="wheel_radius" value="0.15"/>
  <link name="base_link"/>
</robot>

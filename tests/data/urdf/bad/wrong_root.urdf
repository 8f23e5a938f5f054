<?xml version="1.0"?>
<!-- Bad robot fixture (issue 4): well-formed XML whose root is not <robot>. -->
<launch>
  <node pkg="wmr" type="wmr_sim" name="sim"/>
</launch>

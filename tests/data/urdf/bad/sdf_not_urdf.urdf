<?xml version="1.0"?>
<!-- Bad robot fixture (issue 4): an SDF file, not a URDF. -->
<sdf version="1.6">
  <model name="wmr"><link name="base_link"/></model>
</sdf>

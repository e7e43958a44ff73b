<?xml version="1.0"?>
<!-- tests/kdl/prismatic.urdf: a gantry (three prismatic axes, x y and -z,
     some tilted by a fixed mount) carrying a two-joint wrist with a tilted
     axis; a side branch at the root.  Written for swarmik's tests. -->
<robot name="gantry">
  <link name="floor"/>
  <link name="rail_x"/>
  <link name="rail_y"/>
  <link name="mount"/>
  <link name="ram"/>
  <link name="wrist1"/>
  <link name="wrist2"/>
  <link name="cabinet"/>
  <joint name="cabinet" type="fixed">
    <parent link="floor"/><child link="cabinet"/><origin xyz="-1 0 0"/>
  </joint>
  <joint name="x" type="prismatic">
    <parent link="floor"/><child link="rail_x"/>
    <origin xyz="0 0 2"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="rail_x"/><child link="rail_y"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="rail_y"/><child link="mount"/>
    <origin xyz="0 0 -0.2" rpy="0.1 0.2 0"/>
  </joint>
  <joint name="z" type="prismatic">
    <parent link="mount"/><child link="ram"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="a" type="revolute">
    <parent link="ram"/><child link="wrist1"/>
    <origin xyz="0 0 -0.3"/><axis xyz="0 0.3 0.4"/>
    <limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>
  </joint>
  <joint name="b" type="revolute">
    <parent link="wrist1"/><child link="wrist2"/>
    <origin xyz="0.1 0 -0.1" rpy="0 1.5708 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>

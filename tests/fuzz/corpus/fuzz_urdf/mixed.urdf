<?xml version="1.0" encoding="utf-8"?>
<!-- tests/kdl/mixed.urdf: a made-up arm with every feature swarmik's URDF
     reader converts: a fixed base offset, revolute, continuous and prismatic
     joints, axes of any direction and sign, fixed joints between moving
     ones, rpy of any value (and URDF's pi approximations), side branches.
     Written for swarmik's tests (checked against Orocos KDL). -->
<robot name="mixed" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="world"/>
  <link name="base_link"><visual><origin xyz="1 2 3" rpy="0 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="l1"/>
  <link name="l1_fixed"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l3_sensor"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="l5_flange"/>
  <link name="l6"/>
  <link name="tool0"/>
  <link name="camera"/>
  <link name="finger"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0.25 -0.1 0.8" rpy="0.1 -0.2 0.3"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="l1"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1"/>
  </joint>
  <joint name="l1_offset" type="fixed">
    <parent link="l1"/>
    <child link="l1_fixed"/>
    <origin xyz="0.05 0.02 0.1" rpy="1.5708 0 0"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1_fixed"/>
    <child link="l2"/>
    <origin xyz="0 0.1 0" rpy="0 0.3 0"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.1" upper="0.4" effort="100" velocity="0.5"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.2 0 0.05" rpy="-3.1416 0.7 1.57079632679"/>
    <axis xyz="1 1 1"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="l3"/>
    <child link="l3_sensor"/>
    <origin xyz="0 0.04 0" rpy="0 0 0.5"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="l3_sensor"/>
    <child link="camera"/>
    <origin xyz="0.1 0.1 0.1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3_sensor"/>
    <child link="l4"/>
    <origin xyz="0.3 -0.02 0.01" rpy="0.2 1.5708 -0.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="10" velocity="1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="l4"/>
    <child link="finger"/>
    <origin xyz="0.01 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="l5"/>
    <child link="l5_flange"/>
    <origin xyz="0 0.1 0.02" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="j6" type="continuous">
    <parent link="l5_flange"/>
    <child link="l6"/>
    <origin xyz="0.0 0.0 0.12" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0 0.7071 -0.7071"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="l6"/>
    <child link="tool0"/>
    <origin xyz="0.01 0.02 0.15" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <transmission name="t1"><joint name="j1"><hardwareInterface>x</hardwareInterface></joint></transmission>
  <gazebo reference="l1"><material>Gazebo/Grey</material></gazebo>
</robot>

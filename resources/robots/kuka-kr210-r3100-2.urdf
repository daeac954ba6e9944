<?xml version="1.0"?>
<!--
  KUKA KR 210 R3100-2, written for GeoCover from the published kinematics collected in
  shared/robots/robots.md §2 (ros-industrial/kuka_experimental PR #259, kr210_r3100-2_macro.xacro
  @ e2e224e; not merged in that snapshot). Lengths m, angles rad, speeds rad/s. Joint values =
  KUKA axis values. The zero pose (A2 = 0) lies outside the A2 limit. No acceleration limits are
  published. Link shapes are coarse envelopes, not vendor CAD.
-->
<robot name="kuka-kr210-r3100-2">
  <link name="base_link">
    <visual><origin xyz="0 0 0.18"/><geometry><box size="0.90 0.80 0.36"/></geometry></visual>
    <collision><origin xyz="0 0 0.18"/><geometry><box size="0.90 0.80 0.36"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><origin xyz="0.12 0 -0.14"/><geometry><box size="0.80 0.70 0.28"/></geometry></visual>
    <collision><origin xyz="0.12 0 -0.14"/><geometry><box size="0.80 0.70 0.28"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><origin xyz="0.675 0 0"/><geometry><box size="1.65 0.36 0.40"/></geometry></visual>
    <collision><origin xyz="0.675 0 0"/><geometry><box size="1.65 0.36 0.40"/></geometry></collision>
  </link>
  <link name="link_3">
    <visual><origin xyz="0.60 0 0.06"/><geometry><box size="1.50 0.32 0.32"/></geometry></visual>
    <collision><origin xyz="0.60 0 0.06"/><geometry><box size="1.50 0.32 0.32"/></geometry></collision>
  </link>
  <link name="link_4">
    <visual><origin xyz="-0.10 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.14" length="0.20"/></geometry></visual>
    <collision><origin xyz="-0.10 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.14" length="0.20"/></geometry></collision>
  </link>
  <link name="link_5">
    <visual><origin xyz="0.06 0 0"/><geometry><box size="0.26 0.24 0.24"/></geometry></visual>
    <collision><origin xyz="0.06 0 0"/><geometry><box size="0.26 0.24 0.24"/></geometry></collision>
  </link>
  <link name="link_6">
    <visual><origin xyz="-0.03 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.10" length="0.06"/></geometry></visual>
    <collision><origin xyz="-0.03 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.10" length="0.06"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="joint_a1" type="revolute">
    <origin xyz="0 0 0.645" rpy="0 0 0"/><parent link="base_link"/><child link="link_1"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" velocity="1.8325957145940461" effort="0"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <origin xyz="0.33 0 0" rpy="0 0 0"/><parent link="link_1"/><child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.443460952792061" upper="-0.08726646259971647" velocity="1.6406094968746698" effort="0"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <origin xyz="1.35 0 0" rpy="0 0 0"/><parent link="link_2"/><child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.9321531433504737" velocity="1.7453292519943295" effort="0"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <origin xyz="1.42 0 0.115" rpy="0 0 0"/><parent link="link_3"/><child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="2.3736477827122884" effort="0"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><parent link="link_4"/><child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.138028333693054" upper="2.138028333693054" velocity="2.251474735072685" effort="0"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <origin xyz="0.24 0 0" rpy="0 0 0"/><parent link="link_5"/><child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="3.595378259108319" effort="0"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/><parent link="link_6"/><child link="flange"/>
  </joint>
  <joint name="joint_a6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/><parent link="link_6"/><child link="tool0"/>
  </joint>
</robot>

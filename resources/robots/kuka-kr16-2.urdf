<?xml version="1.0"?>
<!--
  KUKA KR 16-2, written for GeoCover from the published kinematics collected in
  shared/robots/robots.md §1 (ros-industrial/kuka_experimental kr16_2_macro.xacro @ e78bbd1).
  Lengths m, angles rad, speeds rad/s. Joint values = KUKA axis values (A1, A4, A6 turn about
  -Z / -X / -X). No acceleration limits are published. Link shapes are coarse envelopes
  (boxes, cylinders) for drawing and later collision checks, not vendor CAD.
-->
<robot name="kuka-kr16-2">
  <link name="base_link">
    <visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.22" length="0.30"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.22" length="0.30"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><origin xyz="0.08 0 -0.19"/><geometry><box size="0.46 0.36 0.38"/></geometry></visual>
    <collision><origin xyz="0.08 0 -0.19"/><geometry><box size="0.46 0.36 0.38"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><origin xyz="0.34 0 0"/><geometry><box size="0.86 0.20 0.22"/></geometry></visual>
    <collision><origin xyz="0.34 0 0"/><geometry><box size="0.86 0.20 0.22"/></geometry></collision>
  </link>
  <link name="link_3">
    <visual><origin xyz="0.28 0 -0.02"/><geometry><box size="0.68 0.18 0.18"/></geometry></visual>
    <collision><origin xyz="0.28 0 -0.02"/><geometry><box size="0.68 0.18 0.18"/></geometry></collision>
  </link>
  <link name="link_4">
    <visual><origin xyz="-0.06 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.07" length="0.12"/></geometry></visual>
    <collision><origin xyz="-0.06 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.07" length="0.12"/></geometry></collision>
  </link>
  <link name="link_5">
    <visual><geometry><box size="0.12 0.12 0.12"/></geometry></visual>
    <collision><geometry><box size="0.12 0.12 0.12"/></geometry></collision>
  </link>
  <link name="link_6">
    <visual><origin xyz="0.119 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.078"/></geometry></visual>
    <collision><origin xyz="0.119 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.078"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="joint_a1" type="revolute">
    <origin xyz="0 0 0.675" rpy="0 0 0"/><parent link="base_link"/><child link="link_1"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" velocity="2.722713633111154" effort="0"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <origin xyz="0.26 0 0" rpy="0 0 0"/><parent link="link_1"/><child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.705260340591211" upper="0.6108652381980153" velocity="2.722713633111154" effort="0"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <origin xyz="0.68 0 0" rpy="0 0 0"/><parent link="link_2"/><child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280275926285" upper="2.6878070480712677" velocity="2.722713633111154" effort="0"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <origin xyz="0.67 0 -0.035" rpy="0 0 0"/><parent link="link_3"/><child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="5.759586531581287" effort="0"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><parent link="link_4"/><child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280275926285" upper="2.2689280275926285" velocity="5.759586531581287" effort="0"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><parent link="link_5"/><child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="10.733774899765127" effort="0"/>
  </joint>
  <joint name="joint_a6-flange" type="fixed">
    <origin xyz="0.158 0 0" rpy="0 0 0"/><parent link="link_6"/><child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/><parent link="flange"/><child link="tool0"/>
  </joint>
</robot>

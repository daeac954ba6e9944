<?xml version="1.0"?>
<!--
  ABB IRB 4600-60/2.05, written for GeoCover from the published kinematics collected in
  shared/robots/robots.md §3 (ros-industrial/abb_experimental irb4600_60_205_macro.xacro
  @ 20b9cf8; limits from ABB Product Specification 3HAC032885-001 Rev Z as cited there).
  Lengths m, angles rad, speeds rad/s. No acceleration limits are published. Link shapes are
  coarse envelopes, not vendor CAD.
-->
<robot name="abb-irb4600-60-205">
  <link name="base_link">
    <visual><origin xyz="0 0 0.13"/><geometry><box size="0.68 0.56 0.26"/></geometry></visual>
    <collision><origin xyz="0 0 0.13"/><geometry><box size="0.68 0.56 0.26"/></geometry></collision>
  </link>
  <link name="link_1">
    <visual><origin xyz="0.05 0 0.25"/><geometry><box size="0.50 0.46 0.50"/></geometry></visual>
    <collision><origin xyz="0.05 0 0.25"/><geometry><box size="0.50 0.46 0.50"/></geometry></collision>
  </link>
  <link name="link_2">
    <visual><origin xyz="0 0 0.45"/><geometry><box size="0.26 0.22 1.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.45"/><geometry><box size="0.26 0.22 1.12"/></geometry></collision>
  </link>
  <link name="link_3">
    <visual><origin xyz="0.05 0 0.12"/><geometry><box size="0.42 0.26 0.34"/></geometry></visual>
    <collision><origin xyz="0.05 0 0.12"/><geometry><box size="0.42 0.26 0.34"/></geometry></collision>
  </link>
  <link name="link_4">
    <visual><origin xyz="0.48 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.10" length="0.80"/></geometry></visual>
    <collision><origin xyz="0.48 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.10" length="0.80"/></geometry></collision>
  </link>
  <link name="link_5">
    <visual><geometry><box size="0.16 0.18 0.16"/></geometry></visual>
    <collision><geometry><box size="0.16 0.18 0.16"/></geometry></collision>
  </link>
  <link name="link_6">
    <visual><origin xyz="-0.02 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry></visual>
    <collision><origin xyz="-0.02 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.04"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.495" rpy="0 0 0"/><parent link="base_link"/><child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141" upper="3.141" velocity="3.054" effort="0"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.175 0 0" rpy="0 0 0"/><parent link="link_1"/><child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570" upper="2.617" velocity="3.054" effort="0"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.9" rpy="0 0 0"/><parent link="link_2"/><child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141" upper="1.308" velocity="3.054" effort="0"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.175" rpy="0 0 0"/><parent link="link_3"/><child link="link_4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.981" upper="6.981" velocity="4.363" effort="0"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.960 0 0" rpy="0 0 0"/><parent link="link_4"/><child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181" upper="2.094" velocity="4.363" effort="0"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.135 0 0" rpy="0 0 0"/><parent link="link_5"/><child link="link_6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.981" upper="6.981" velocity="6.283" effort="0"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/><parent link="link_6"/><child link="flange"/>
  </joint>
  <joint name="link_6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/><parent link="flange"/><child link="tool0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!--
  Universal Robots UR10 (CB3), written for GeoCover from the published kinematics collected in
  shared/robots/robots.md §5 (ros-industrial/universal_robot @ a7a2c54: ur10
  default_kinematics.yaml, joint_limits.yaml, urdf/inc/ur_macro.xacro). Offset wrist: no closed
  form for the OPW solver, use the numeric one. Lengths m, angles rad, speeds rad/s. The elbow
  range is the halved one of joint_limits.yaml; accelerations are not published. Link shapes are
  coarse envelopes, not vendor CAD.
-->
<robot name="ur10">
  <link name="base_link"/>
  <link name="base_link_inertia">
    <visual><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.095" length="0.08"/></geometry></visual>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.095" length="0.08"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <visual><geometry><cylinder radius="0.08" length="0.17"/></geometry></visual>
    <collision><geometry><cylinder radius="0.08" length="0.17"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <visual><origin xyz="-0.306 0 0.176" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.612"/></geometry></visual>
    <collision><origin xyz="-0.306 0 0.176" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.612"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <visual><origin xyz="-0.286 0 0.045" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.5723"/></geometry></visual>
    <collision><origin xyz="-0.286 0 0.045" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.045" length="0.5723"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <visual><geometry><cylinder radius="0.045" length="0.12"/></geometry></visual>
    <collision><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <visual><geometry><cylinder radius="0.045" length="0.12"/></geometry></visual>
    <collision><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <visual><origin xyz="0 0 -0.02"/><geometry><cylinder radius="0.045" length="0.04"/></geometry></visual>
    <collision><origin xyz="0 0 -0.02"/><geometry><cylinder radius="0.045" length="0.04"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="base_link-base_link_inertia" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/><parent link="base_link"/><child link="base_link_inertia"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <origin xyz="0 0 0.1273" rpy="0 0 0"/><parent link="base_link_inertia"/><child link="shoulder_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0943951023931953" effort="330"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/><parent link="shoulder_link"/><child link="upper_arm_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0943951023931953" effort="330"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <origin xyz="-0.612 0 0" rpy="0 0 0"/><parent link="upper_arm_link"/><child link="forearm_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <origin xyz="-0.5723 0 0.163941" rpy="0 0 0"/><parent link="forearm_link"/><child link="wrist_1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <origin xyz="0 -0.1157 -2.373046667922381e-11" rpy="1.570796327 0 0"/><parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <origin xyz="0 0.0922 -1.891053610911353e-11" rpy="1.570796326589793 3.141592653589793 3.141592653589793"/><parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="56"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/><parent link="wrist_3_link"/><child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/><parent link="flange"/><child link="tool0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- Planar three-link arm in the horizontal plane (no gravity work): shoulder active,
     elbow and wrist passive with viscous friction: a robot with n - m = 2 passive joints. -->
<robot name="rrr">
  <link name="base"/>
  <link name="link1">
    <inertial><origin xyz="0.25 0 0"/><mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.020833333333333332" iyz="0" izz="0.020833333333333332"/></inertial>
    <visual><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="a"><color rgba="0.2 0.35 0.7 1"/></material></visual>
    <collision><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.5"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0.2 0 0"/><mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.006666666666666668" iyz="0" izz="0.006666666666666668"/></inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.4"/></geometry>
      <material name="b"><color rgba="0.85 0.45 0.1 1"/></material></visual>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.4"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0.15 0 0"/><mass value="0.3"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.00225" iyz="0" izz="0.00225"/></inertial>
    <visual><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.3"/></geometry>
      <material name="b"><color rgba="0.85 0.45 0.1 1"/></material></visual>
    <collision><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.3"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="link1"/><origin xyz="0.0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="100" velocity="100"/><dynamics damping="0.0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="100" velocity="100"/><dynamics damping="0.05"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="100" velocity="100"/><dynamics damping="0.02"/>
  </joint>
</robot>

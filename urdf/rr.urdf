<?xml version="1.0"?>
<!-- RR-bar manipulator of the paper (Sec. 4.2, Fig. 2): a planar double pendulum with an actuated
     shoulder and a passive elbow, moving in the horizontal x-y plane (joint axes along z), so that
     gravity -z does no work, as in the paper.  Uniform rods: l1 = l2 = 0.5, m1 = 1, m2 = 0.5;
     the inertia of a rod about its centre is m l^2 / 12.  Friction is set per task. -->
<robot name="rr">
  <material name="base"><color rgba="0.3 0.3 0.3 1"/></material>
  <material name="link1"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="link2"><color rgba="0.85 0.45 0.1 1"/></material>
  <material name="joint"><color rgba="0.1 0.1 0.1 1"/></material>

  <link name="base">
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
      <material name="base"/>
    </visual>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="1000" velocity="100"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.020833333333333332" iyz="0" izz="0.020833333333333332"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.5"/></geometry>
      <material name="link1"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
      <material name="joint"/>
    </visual>
    <collision><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.015" length="0.5"/></geometry></collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="0" velocity="100"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.010416666666666666" iyz="0" izz="0.010416666666666666"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.012" length="0.5"/></geometry>
      <material name="link2"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
      <material name="joint"/>
    </visual>
    <collision><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.012" length="0.5"/></geometry></collision>
  </link>

  <joint name="tip" type="fixed">
    <parent link="link2"/>
    <child link="tip_link"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip_link"/>
</robot>

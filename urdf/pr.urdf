<?xml version="1.0"?>
<!-- PR-bar manipulator of the paper (Sec. 4.1, Fig. 1): an actuated cart on a rail carrying a
     passive pendulum, moving in the vertical x-z plane under gravity -z.
     m1 = 3 (cart), m2 = 0.1 (point mass at the pendulum tip), l2 = 0.2.
     Pendulum angle 0: horizontal along +x; pi/2: upright against gravity.  With these
     conventions the paper's closed-form f and G (Sec. 4.1) hold.  Friction is set per task. -->
<robot name="pr">
  <material name="rail"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="cart"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="rod"><color rgba="0.85 0.45 0.1 1"/></material>
  <material name="bob"><color rgba="0.7 0.1 0.1 1"/></material>

  <link name="world">
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.008" length="1.6"/></geometry>
      <material name="rail"/>
    </visual>
  </link>

  <joint name="cart" type="prismatic">
    <parent link="world"/>
    <child link="cart_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1000" velocity="100"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="cart_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.12 0.07 0.05"/></geometry>
      <material name="cart"/>
    </visual>
    <collision><origin xyz="0 0 -0.03" rpy="0 0 0"/><geometry><box size="0.12 0.07 0.05"/></geometry></collision>
  </link>

  <joint name="pendulum" type="revolute">
    <parent link="cart_link"/>
    <child link="pendulum_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <!-- rotation about -y turns +x towards +z: angle pi/2 is upright -->
    <axis xyz="0 -1 0"/>
    <limit lower="-100" upper="100" effort="0" velocity="100"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="pendulum_link">
    <inertial>
      <!-- point mass m2 at the tip -->
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.006" length="0.2"/></geometry>
      <material name="rod"/>
    </visual>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="bob"/>
    </visual>
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.006" length="0.2"/></geometry></collision>
    <collision><origin xyz="0.2 0 0" rpy="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>

  <joint name="tip" type="fixed">
    <parent link="pendulum_link"/>
    <child link="tip_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip_link"/>
</robot>

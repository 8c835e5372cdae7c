<?xml version="1.0"?>
<!-- Two revolute joints; the link after the second has no mass, so a passive second joint
     has M_bb = 0 and cannot be moved through inertial coupling. -->
<robot name="massless_tip">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="10" velocity="10"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.25 0 0"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="10" velocity="10"/>
  </joint>
  <link name="l2"/>
</robot>

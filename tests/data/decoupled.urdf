<?xml version="1.0"?>
<!-- A cart on x carrying a passive pendulum that swings about the x axis: the cart's
     acceleration exerts no torque about that axis (M_ba = 0), so the cart cannot move the
     pendulum and the Gram matrix (9) is singular along every lambda. -->
<robot name="decoupled">
  <link name="world"/>
  <joint name="cart" type="prismatic">
    <parent link="world"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="-5" upper="5" effort="100" velocity="10"/>
  </joint>
  <link name="carriage">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="roll" type="revolute">
    <parent link="carriage"/><child link="bob"/><axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="10"/>
  </joint>
  <link name="bob">
    <inertial><origin xyz="0 0 -0.3"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>

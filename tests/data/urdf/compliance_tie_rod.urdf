<?xml version="1.0"?>
<!-- A wheel carrier on a rigid vertical kingpin at (0, 0.9, 0.3), its steering arm 0.2 m behind
     the kingpin, and a 0.5 m tie rod along y from a rubber bushing on the chassis (1e6 N/m in
     every direction, no rotational rate) to a ball joint on the arm: the compliance solver's
     test of compliance steer against the hand-solved lever (tests/compliance.rs). -->
<robot name="compliance_tie_rod" xmlns:drake="http://drake.mit.edu" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="chassis"/>
  <link name="knuckle">
    <inertial><mass value="50"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="kingpin" type="revolute">
    <parent link="chassis"/><child link="knuckle"/>
    <origin xyz="0 0.9 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
  </joint>
  <link name="tie_rod">
    <inertial><origin xyz="0 0 0.25"/><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.001"/></inertial>
  </link>
  <drake:joint name="tie_rod_inner" type="universal">
    <parent link="chassis"/><child link="tie_rod"/>
    <origin xyz="-0.2 0.4 0.4" rpy="-1.5707963267948966 0 0"/>
  </drake:joint>
  <drake:ball_constraint name="tie_rod_outer">
    <drake:ball_constraint_body_A name="tie_rod"/>
    <drake:ball_constraint_body_B name="knuckle"/>
    <drake:ball_constraint_p_AP value="0 0 0.5"/>
    <drake:ball_constraint_p_BQ value="-0.2 0 0.1"/>
  </drake:ball_constraint>
  <truckdyn:bushing name="tie_rod_end" stiffness="1e6 1e6 1e6 0 0 0" damping="0 0 0 0 0 0">
    <truckdyn:body_a link="chassis" xyz="-0.2 0.4 0.4"/>
    <truckdyn:body_b link="tie_rod" xyz="0 0 0"/>
  </truckdyn:bushing>
</robot>

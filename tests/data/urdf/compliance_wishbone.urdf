<?xml version="1.0"?>
<!-- A wishbone on two rubber bushings and a coil spring, for the compliance solver's test
     against a hand-solved spring network (tests/compliance.rs): the arm pivots about x at
     (0, 0, 0.4) on bushings 0.2 m ahead of and behind the pivot (axial 2e5 N/m, radial 1e6 N/m,
     conical 500 N m/rad, no torsion), a vertical spring of 1e5 N/m 0.3 m out along the arm. -->
<robot name="compliance_wishbone" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="chassis"/>
  <link name="arm">
    <inertial><mass value="10"/><inertia ixx="0.3" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.3"/></inertial>
  </link>
  <joint name="pivot" type="revolute">
    <parent link="chassis"/><child link="arm"/>
    <origin xyz="0 0 0.4"/><axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
  </joint>
  <truckdyn:bushing name="front" stiffness="2e5 1e6 1e6 0 500 500" damping="0 0 0 0 0 0">
    <truckdyn:body_a link="chassis" xyz="0.2 0 0.4"/>
    <truckdyn:body_b link="arm" xyz="0.2 0 0"/>
  </truckdyn:bushing>
  <truckdyn:bushing name="rear" stiffness="2e5 1e6 1e6 0 500 500" damping="0 0 0 0 0 0">
    <truckdyn:body_a link="chassis" xyz="-0.2 0 0.4"/>
    <truckdyn:body_b link="arm" xyz="-0.2 0 0"/>
  </truckdyn:bushing>
  <truckdyn:spring_damper name="spring" stiffness="1e5" damping="0">
    <truckdyn:body_a link="chassis" xyz="0 0.3 1.0"/>
    <truckdyn:body_b link="arm" xyz="0 0.3 0"/>
  </truckdyn:spring_damper>
</robot>

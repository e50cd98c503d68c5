<?xml version="1.0"?>
<!-- One double-wishbone corner of a heavy-truck individual front suspension (left side) on a
     chassis fixed to the ground: the template urdf/subsystems/double_wishbone.xacro (named
     hardpoints; the design point of docs/kinematics.md) with its rack. Lower and upper
     wishbones on the chassis, knuckle on the lower ball joint (a tree ball joint) closed to the
     upper wishbone by a drake:ball_constraint, wheel on the knuckle, rack on the chassis, tie
     rod on the rack (Drake universal joint) closed to the steering arm by a second ball
     constraint, and a coil-over spring (undamped here).  Mobility: 9 tree DoF - 2 x 3 closure
     constraints = 3 (wheel travel, rack travel, wheel spin).
     Axes ISO 8855: x forward, y left, z up; origin on the road under the vehicle centre line. -->
<robot name="double_wishbone_corner"
       xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:drake="http://drake.mit.edu"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">

  <xacro:property name="damper_c" value="0"/>
  <link name="chassis">
    <visual><origin xyz="0 0 0.9"/><geometry><box size="1.2 0.8 0.3"/></geometry></visual>
  </link>
  <xacro:include filename="subsystems/double_wishbone.xacro"/>
  <xacro:double_wishbone_hardpoints parent="chassis"/>
  <xacro:steering_rack parent="chassis"/>
  <xacro:double_wishbone_upper_arm side="left" reflect="1" parent="chassis"/>
  <xacro:double_wishbone_corner side="left" reflect="1" parent="chassis"/>
</robot>

<?xml version="1.0"?>
<!-- Heavy-truck individual front suspension (IFS): both double-wishbone corners written once by
     the `upper_arm` and `corner` macros (mirrored with reflect = -1), sharing one steering rack, on the link
     `parent` (the chassis or the tractor frame). Included by urdf/ifs_front_axle.urdf.xacro
     (the axle alone) and urdf/tractor_semitrailer.urdf.xacro; a file that includes it may set
     any design parameter first (they are defined with default=).
     Per corner:
     lower and upper wishbones on the chassis, knuckle on the lower ball joint (a tree ball
     joint) and closed to the upper wishbone by a drake:ball_constraint, wheel on the knuckle,
     rack on the chassis, tie rod on the rack (Drake universal joint) closed to the steering arm
     by a second ball constraint, and a coil-over spring-damper.  Mobility: 17 tree DoF − 4 × 3
     closure constraints = 5 (two wheel travels, rack travel, two wheel spins).
     Design parameters of the thesis: P1 = rack_length (distance between the inner tie-rod
     joints), P2 = steering_arm_joint_z (height of the steering-arm / tie-rod joint above the road).
     Axes ISO 8855: x forward, y left, z up; origin on the road under the vehicle centre line.
     Hardpoints are documented in docs/model-format.md. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:drake="http://drake.mit.edu"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">

  <!-- Design parameters (m, kg, N/m, N s/m) -->
  <xacro:property name="wheel_radius" default="0.5"/>
  <xacro:property name="track" default="2.0"/>
  <xacro:property name="lca_inner_y" default="0.35"/>
  <xacro:property name="lca_inner_z" default="0.35"/>
  <xacro:property name="lbj_y" default="0.85"/>
  <xacro:property name="lbj_z" default="0.30"/>
  <xacro:property name="uca_inner_y" default="0.45"/>
  <xacro:property name="uca_inner_z" default="0.75"/>
  <xacro:property name="ubj_x" default="-0.03"/>
  <xacro:property name="ubj_y" default="0.80"/>
  <xacro:property name="ubj_z" default="0.75"/>
  <xacro:property name="rack_length" default="0.80"/>
  <xacro:property name="steering_arm_x" default="-0.25"/>
  <xacro:property name="steering_arm_y" default="0.85"/>
  <xacro:property name="steering_arm_joint_z" default="0.45"/>
  <xacro:property name="spring_k" default="250000"/>
  <xacro:property name="damper_c" default="8000"/>
  <xacro:property name="coilover_preload" default="0"/>   <!-- N, compression at the design pose -->
  <!-- Anti-roll bar: roll stiffness at the wheels (N m/rad of body roll); 0: none. A torsion
       spring on the sum of the two lower arms' angles (truckdyn:joint_coupling, ratio -1),
       k_arm = roll_k (track/2 - lca_inner_y)^2 / track^2 at the pivots. -->
  <xacro:property name="roll_k" default="0"/>
  <!-- Steering gear stiffness holding the rack (N/m); 0: the rack is free. -->
  <xacro:property name="rack_k" default="0"/>
  <xacro:property name="rack_c" default="0"/>

  <xacro:macro name="ifs_box_inertial" params="m x y z">
    <inertial>
      <mass value="${m}"/>
      <inertia ixx="${m*(y*y + z*z)/12}" ixy="0" ixz="0" iyy="${m*(x*x + z*z)/12}" iyz="0" izz="${m*(x*x + y*y)/12}"/>
    </inertial>
  </xacro:macro>

  <xacro:macro name="upper_arm" params="side reflect parent">
    <link name="upper_arm_${side}">
      <xacro:ifs_box_inertial m="25" x="0.25" y="${ubj_y - uca_inner_y}" z="0.06"/>
      <visual><origin xyz="${ubj_x/2} ${reflect*(ubj_y - uca_inner_y)/2} 0"/>
        <geometry><box size="0.25 ${ubj_y - uca_inner_y} 0.04"/></geometry></visual>
    </link>
    <joint name="upper_arm_${side}_pivot" type="revolute">
      <parent link="${parent}"/><child link="upper_arm_${side}"/>
      <origin xyz="0 ${reflect*uca_inner_y} ${uca_inner_z}"/><axis xyz="1 0 0"/>
      <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
    </joint>
  </xacro:macro>
  <xacro:macro name="corner" params="side reflect parent">
    <!-- Lower wishbone: pivots about the chassis x axis at its inner point. -->
    <link name="lower_arm_${side}">
      <xacro:ifs_box_inertial m="40" x="0.3" y="${lbj_y - lca_inner_y}" z="0.08"/>
      <visual><origin xyz="0 ${reflect*(lbj_y - lca_inner_y)/2} ${(lbj_z - lca_inner_z)/2}"/>
        <geometry><box size="0.3 ${lbj_y - lca_inner_y} 0.05"/></geometry></visual>
    </link>
    <joint name="lower_arm_${side}_pivot" type="revolute">
      <parent link="${parent}"/><child link="lower_arm_${side}"/>
      <origin xyz="0 ${reflect*lca_inner_y} ${lca_inner_z}"/><axis xyz="1 0 0"/>
      <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
    </joint>

    <!-- Knuckle on the lower ball joint (a tree ball joint, `type="ball"` alias of Drake's). -->
    <link name="knuckle_${side}">
      <!-- Knuckle with hub and brake: centre of mass out at the spindle (0.1 m outboard, 0.2 m
           above the lower ball joint), the inertia of a 0.35 x 0.25 x 0.45 m box. -->
      <inertial><origin xyz="0 ${reflect*0.1} 0.2"/><mass value="80"/><inertia ixx="${80*(0.25**2+0.45**2)/12}" ixy="0" ixz="0" iyy="${80*(0.35**2+0.45**2)/12}" iyz="0" izz="${80*(0.35**2+0.25**2)/12}"/></inertial>
      <visual><origin xyz="0 0 ${(ubj_z - lbj_z)/2}"/><geometry><box size="0.12 0.12 ${ubj_z - lbj_z}"/></geometry></visual>
    </link>
    <joint name="lower_ball_${side}" type="ball">
      <parent link="lower_arm_${side}"/><child link="knuckle_${side}"/>
      <origin xyz="0 ${reflect*(lbj_y - lca_inner_y)} ${lbj_z - lca_inner_z}"/>
    </joint>
    <drake:ball_constraint name="upper_ball_${side}">
      <drake:ball_constraint_body_A name="upper_arm_${side}"/>
      <drake:ball_constraint_body_B name="knuckle_${side}"/>
      <drake:ball_constraint_p_AP value="${ubj_x} ${reflect*(ubj_y - uca_inner_y)} 0"/>
      <drake:ball_constraint_p_BQ value="${ubj_x} ${reflect*(ubj_y - lbj_y)} ${ubj_z - lbj_z}"/>
    </drake:ball_constraint>

    <!-- Wheel: frame origin at the wheel centre, y axis the spin axis. -->
    <link name="wheel_${side}">
      <inertial><mass value="150"/><inertia ixx="12" ixy="0" ixz="0" iyy="20" iyz="0" izz="12"/></inertial>
      <visual><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="${wheel_radius}" length="0.3"/></geometry></visual>
      <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="${wheel_radius}" length="0.3"/></geometry></collision>
    </link>
    <joint name="wheel_${side}_spin" type="continuous">
      <parent link="knuckle_${side}"/><child link="wheel_${side}"/>
      <origin xyz="0 ${reflect*(track/2 - lbj_y)} ${wheel_radius - lbj_z}"/><axis xyz="0 1 0"/>
    </joint>

    <!-- Tie rod: universal joint on the rack end (axes normal to the rod), ball at the arm. -->
    <link name="tie_rod_${side}">
      <xacro:ifs_box_inertial m="5" x="0.03" y="0.03" z="${steering_arm_y - rack_length/2}"/>
      <visual><origin xyz="0 0 ${(steering_arm_y - rack_length/2)/2}"/>
        <geometry><cylinder radius="0.015" length="${steering_arm_y - rack_length/2}"/></geometry></visual>
    </link>
    <drake:joint name="tie_rod_${side}_inner" type="universal">
      <parent link="rack"/><child link="tie_rod_${side}"/>
      <origin xyz="0 ${reflect*rack_length/2} 0" rpy="${-reflect*pi/2} 0 0"/>
    </drake:joint>
    <drake:ball_constraint name="tie_rod_${side}_outer">
      <drake:ball_constraint_body_A name="tie_rod_${side}"/>
      <drake:ball_constraint_body_B name="knuckle_${side}"/>
      <drake:ball_constraint_p_AP value="0 0 ${steering_arm_y - rack_length/2}"/>
      <drake:ball_constraint_p_BQ value="${steering_arm_x} ${reflect*(steering_arm_y - lbj_y)} ${steering_arm_joint_z - lbj_z}"/>
    </drake:ball_constraint>

    <!-- Coil-over between the lower wishbone and the chassis. -->
    <truckdyn:spring_damper name="coilover_${side}" stiffness="${spring_k}" damping="${damper_c}" preload="${coilover_preload}">
      <truckdyn:body_a link="${parent}" xyz="0 ${reflect*0.70} 1.0"/>
      <truckdyn:body_b link="lower_arm_${side}" xyz="0 ${reflect*0.30} 0"/>
    </truckdyn:spring_damper>
  </xacro:macro>

  <xacro:macro name="steering_rack" params="parent">
    <!-- Steering rack: slides along y at the height of the steering-arm joint. -->
    <link name="rack">
      <xacro:ifs_box_inertial m="10" x="0.05" y="${rack_length}" z="0.05"/>
      <visual><geometry><cylinder radius="0.03" length="${rack_length}"/></geometry>
        <origin rpy="1.5707963267948966 0 0"/></visual>
    </link>
    <joint name="rack" type="prismatic">
      <parent link="${parent}"/><child link="rack"/>
      <origin xyz="${steering_arm_x} 0 ${steering_arm_joint_z}"/><axis xyz="0 1 0"/>
      <limit lower="-0.1" upper="0.1" effort="0" velocity="0"/>
    </joint>
    <xacro:if value="${rack_k > 0}">
      <truckdyn:spring_damper name="steering_gear" stiffness="${rack_k}" damping="${rack_c}">
        <truckdyn:body_a link="${parent}" xyz="${steering_arm_x} 0.5 ${steering_arm_joint_z}"/>
        <truckdyn:body_b link="rack" xyz="0 0 0"/>
      </truckdyn:spring_damper>
    </xacro:if>
  </xacro:macro>
  <!-- The order of the links and joints below is kinematically irrelevant but not numerically:
       Rapier colours the joints greedily in the order they are written and solves them colour
       by colour, once per sub-step. This order (both upper arms, the rack, then each corner)
       puts each knuckle's closures after the joints of their bodies, with the tie-rod closure
       last; the corner-by-corner order left one closure per knuckle 5e-5 m open under the
       static wheel load (docs/vehicle.md). -->
  <xacro:macro name="ifs_front_axle" params="parent">
    <xacro:upper_arm side="left" reflect="1" parent="${parent}"/>
    <xacro:upper_arm side="right" reflect="-1" parent="${parent}"/>
    <xacro:steering_rack parent="${parent}"/>
    <xacro:corner side="left" reflect="1" parent="${parent}"/>
    <xacro:corner side="right" reflect="-1" parent="${parent}"/>
    <xacro:if value="${roll_k > 0}">
      <truckdyn:joint_coupling name="front_anti_roll_bar" input="lower_arm_left_pivot"
          output="lower_arm_right_pivot" ratio="-1"
          stiffness="${roll_k * (track/2 - lca_inner_y)**2 / track**2}" damping="0"/>
    </xacro:if>
  </xacro:macro>
</robot>

<?xml version="1.0"?>
<!-- Double-wishbone suspension template with rack-and-pinion steering: the corner, the upper arm
     and the rack as macros on named 3-D hardpoints, the left side given and the right one
     mirrored (y -> -y) by `reflect`, as Chrono's ChDoubleWishbone point list or an Adams/Car
     hardpoint table. Included by urdf/subsystems/ifs.xacro (the axle: the tractor's IFS and
     urdf/ifs_front_axle.urdf.xacro) and urdf/double_wishbone_corner.urdf.xacro (one corner).

     Hardpoints, in the frame of the link `parent` (ISO 8855: x forward, y left, z up; origin
     on the road under the axle's centre line), left side, metres. Each hardpoint NAME is the
     three properties NAME_x, NAME_y, NAME_z (set, vary or read from a
     hardpoint CSV) and one <truckdyn:hardpoint> (`truckdyn model hardpoints FILE` prints them):
       lca_front, lca_rear   lower control arm pivots on the parent (their line is the pivot axis)
       uca_front, uca_rear   upper control arm pivots
       lbj, ubj              lower and upper ball joints
       tierod_inner          inner tie-rod joint on the rack (y = rack_length / 2 unless given)
       steering_arm_joint    outer tie-rod joint on the steering arm
       coilover_upper        coil-over (spring and damper) end on the parent
       coilover_lower        coil-over end on the lower arm
       wheel_centre          (y = track / 2 and z = wheel_radius unless given)
     Spindle direction: static_camber_deg (top outboard positive) and static_toe_deg (toe-in
     positive) turn the wheel's spin axis from the parent's y axis.
     The design point, with the reason or source of every number: docs/kinematics.md.

     Links: lower_arm_SIDE and upper_arm_SIDE on revolute joints about their pivot axes (link
     frames at the middle of the two pivots, parallel to the parent's), knuckle_SIDE on the
     lower ball joint (a tree ball joint, frame at the ball joint) closed to the upper arm by a
     drake:ball_constraint, wheel_SIDE on the knuckle (frame at the wheel centre, y the spin
     axis), rack on a prismatic joint along y (frame at the inner tie-rod joints' height and x),
     tie_rod_SIDE on the rack by a universal joint (axes normal to the rod; frame z along the
     rod) closed to the steering arm by a second ball constraint. With `bushings` true, the
     rubber bushings of the arm pivots and the tie-rod ends are declared as truckdyn:bushing
     elements between the bodies the pivot joins: the kinematic sweeps and Rapier keep the
     joints rigid (the bushings carry no load there: their torsional rate about the pivot
     axis is zero), the compliance sweeps (`truckdyn sweep` with its force option) release each joint
     a bushing spans and let the bushing carry it. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:drake="http://drake.mit.edu"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">

  <!-- Design point (m): a heavy-truck IFS for 315/80 R22.5 tyres; reasons in docs/kinematics.md. -->
  <xacro:property name="wheel_radius" default="0.5"/>
  <xacro:property name="track" default="2.0"/>
  <xacro:property name="lca_front_x" default="0.20"/>
  <xacro:property name="lca_front_y" default="0.35"/>
  <xacro:property name="lca_front_z" default="0.40"/>
  <xacro:property name="lca_rear_x" default="-0.20"/>
  <xacro:property name="lca_rear_y" default="0.35"/>
  <xacro:property name="lca_rear_z" default="0.40"/>
  <xacro:property name="uca_front_x" default="0.15"/>
  <xacro:property name="uca_front_y" default="0.48"/>
  <xacro:property name="uca_front_z" default="0.74"/>
  <xacro:property name="uca_rear_x" default="-0.15"/>
  <xacro:property name="uca_rear_y" default="0.48"/>
  <xacro:property name="uca_rear_z" default="0.74"/>
  <xacro:property name="lbj_x" default="0"/>
  <xacro:property name="lbj_y" default="0.87"/>
  <xacro:property name="lbj_z" default="0.32"/>
  <xacro:property name="ubj_x" default="-0.025"/>
  <xacro:property name="ubj_y" default="0.815"/>
  <xacro:property name="ubj_z" default="0.72"/>
  <!-- P1 of the thesis: the distance between the inner tie-rod joints. -->
  <xacro:property name="rack_length" default="0.73"/>
  <xacro:property name="tierod_inner_x" default="-0.25"/>
  <xacro:property name="tierod_inner_y" default="${rack_length / 2}"/>
  <xacro:property name="tierod_inner_z" default="0.504"/>
  <!-- P2 of the thesis: steering_arm_joint_z, the height of the steering-arm / tie-rod joint
       above the road (varying it leaves the rack where it is). -->
  <xacro:property name="steering_arm_joint_x" default="-0.25"/>
  <xacro:property name="steering_arm_joint_y" default="0.80"/>
  <xacro:property name="steering_arm_joint_z" default="0.45"/>
  <xacro:property name="coilover_upper_x" default="0"/>
  <xacro:property name="coilover_upper_y" default="0.70"/>
  <xacro:property name="coilover_upper_z" default="1.00"/>
  <xacro:property name="coilover_lower_x" default="0"/>
  <xacro:property name="coilover_lower_y" default="0.65"/>
  <xacro:property name="coilover_lower_z" default="0.354"/>
  <xacro:property name="wheel_centre_x" default="0"/>
  <xacro:property name="wheel_centre_y" default="${track / 2}"/>
  <xacro:property name="wheel_centre_z" default="${wheel_radius}"/>
  <xacro:property name="static_camber_deg" default="0.25"/>
  <xacro:property name="static_toe_deg" default="0"/>
  <!-- Coil-over (N/m, N s/m, N compression at the design pose). -->
  <xacro:property name="spring_k" default="250000"/>
  <xacro:property name="damper_c" default="8000"/>
  <xacro:property name="coilover_preload" default="0"/>
  <!-- Rubber bushings: arm pivots radial / axial (N/m) and conical (N m/rad) rates, the
       tie-rod ends' rate in every direction (N/m); estimates, docs/kinematics.md. -->
  <xacro:property name="bushings" default="false"/>
  <xacro:property name="arm_bushing_radial_k" default="2.0e7"/>
  <xacro:property name="arm_bushing_axial_k" default="4.0e6"/>
  <xacro:property name="arm_bushing_conical_k" default="2000"/>
  <xacro:property name="tierod_end_k" default="1.5e7"/>

  <xacro:macro name="dw_box_inertial" params="m x y z">
    <inertial>
      <mass value="${m}"/>
      <inertia ixx="${m*(y*y + z*z)/12}" ixy="0" ixz="0" iyy="${m*(x*x + z*z)/12}" iyz="0" izz="${m*(x*x + y*y)/12}"/>
    </inertial>
  </xacro:macro>

  <!-- A pivot bushing between `parent` and `child` at hardpoint (x, y, z) of the parent, frame
       x along the pivot axis (ax, ay, az); `at` is the point in the child's frame. -->
  <xacro:macro name="dw_pivot_bushing" params="name parent child x y z ax ay az at">
    <xacro:if value="${bushings}">
      <truckdyn:bushing name="${name}"
          stiffness="${arm_bushing_axial_k} ${arm_bushing_radial_k} ${arm_bushing_radial_k} 0 ${arm_bushing_conical_k} ${arm_bushing_conical_k}"
          damping="0 0 0 0 0 0">
        <truckdyn:body_a link="${parent}" xyz="${x} ${y} ${z}" rpy="0 ${-asin(az / sqrt(ax**2 + ay**2 + az**2))} ${atan2(ay, ax)}"/>
        <truckdyn:body_b link="${child}" xyz="${at}" rpy="0 ${-asin(az / sqrt(ax**2 + ay**2 + az**2))} ${atan2(ay, ax)}"/>
      </truckdyn:bushing>
    </xacro:if>
  </xacro:macro>

  <xacro:macro name="double_wishbone_upper_arm" params="side reflect parent">
    <xacro:property name="mx" value="${(uca_front_x + uca_rear_x) / 2}"/>
    <xacro:property name="my" value="${reflect * (uca_front_y + uca_rear_y) / 2}"/>
    <xacro:property name="mz" value="${(uca_front_z + uca_rear_z) / 2}"/>
    <xacro:property name="ax" value="${uca_front_x - uca_rear_x}"/>
    <xacro:property name="ay" value="${reflect * (uca_front_y - uca_rear_y)}"/>
    <xacro:property name="az" value="${uca_front_z - uca_rear_z}"/>
    <link name="upper_arm_${side}">
      <xacro:dw_box_inertial m="25" x="0.25" y="${fabs(ubj_y - uca_front_y)}" z="0.06"/>
      <visual><origin xyz="${(ubj_x - mx)/2} ${(reflect*ubj_y - my)/2} ${(ubj_z - mz)/2}"/>
        <geometry><box size="0.25 ${fabs(ubj_y - (uca_front_y + uca_rear_y)/2)} 0.04"/></geometry></visual>
    </link>
    <joint name="upper_arm_${side}_pivot" type="revolute">
      <parent link="${parent}"/><child link="upper_arm_${side}"/>
      <origin xyz="${mx} ${my} ${mz}"/><axis xyz="${ax} ${ay} ${az}"/>
      <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
    </joint>
    <xacro:dw_pivot_bushing name="uca_front_bushing_${side}" parent="${parent}" child="upper_arm_${side}"
        x="${uca_front_x}" y="${reflect*uca_front_y}" z="${uca_front_z}" ax="${ax}" ay="${ay}" az="${az}"
        at="${uca_front_x - mx} ${reflect*uca_front_y - my} ${uca_front_z - mz}"/>
    <xacro:dw_pivot_bushing name="uca_rear_bushing_${side}" parent="${parent}" child="upper_arm_${side}"
        x="${uca_rear_x}" y="${reflect*uca_rear_y}" z="${uca_rear_z}" ax="${ax}" ay="${ay}" az="${az}"
        at="${uca_rear_x - mx} ${reflect*uca_rear_y - my} ${uca_rear_z - mz}"/>
  </xacro:macro>

  <xacro:macro name="double_wishbone_corner" params="side reflect parent">
    <xacro:property name="mx" value="${(lca_front_x + lca_rear_x) / 2}"/>
    <xacro:property name="my" value="${reflect * (lca_front_y + lca_rear_y) / 2}"/>
    <xacro:property name="mz" value="${(lca_front_z + lca_rear_z) / 2}"/>
    <xacro:property name="ax" value="${lca_front_x - lca_rear_x}"/>
    <xacro:property name="ay" value="${reflect * (lca_front_y - lca_rear_y)}"/>
    <xacro:property name="az" value="${lca_front_z - lca_rear_z}"/>
    <xacro:property name="umx" value="${(uca_front_x + uca_rear_x) / 2}"/>
    <xacro:property name="umy" value="${reflect * (uca_front_y + uca_rear_y) / 2}"/>
    <xacro:property name="umz" value="${(uca_front_z + uca_rear_z) / 2}"/>
    <!-- Lower wishbone. -->
    <link name="lower_arm_${side}">
      <xacro:dw_box_inertial m="40" x="0.3" y="${fabs(lbj_y - lca_front_y)}" z="0.08"/>
      <visual><origin xyz="${(lbj_x - mx)/2} ${(reflect*lbj_y - my)/2} ${(lbj_z - mz)/2}"/>
        <geometry><box size="0.3 ${fabs(lbj_y - (lca_front_y + lca_rear_y)/2)} 0.05"/></geometry></visual>
    </link>
    <joint name="lower_arm_${side}_pivot" type="revolute">
      <parent link="${parent}"/><child link="lower_arm_${side}"/>
      <origin xyz="${mx} ${my} ${mz}"/><axis xyz="${ax} ${ay} ${az}"/>
      <limit lower="-0.6" upper="0.6" effort="0" velocity="0"/>
    </joint>
    <xacro:dw_pivot_bushing name="lca_front_bushing_${side}" parent="${parent}" child="lower_arm_${side}"
        x="${lca_front_x}" y="${reflect*lca_front_y}" z="${lca_front_z}" ax="${ax}" ay="${ay}" az="${az}"
        at="${lca_front_x - mx} ${reflect*lca_front_y - my} ${lca_front_z - mz}"/>
    <xacro:dw_pivot_bushing name="lca_rear_bushing_${side}" parent="${parent}" child="lower_arm_${side}"
        x="${lca_rear_x}" y="${reflect*lca_rear_y}" z="${lca_rear_z}" ax="${ax}" ay="${ay}" az="${az}"
        at="${lca_rear_x - mx} ${reflect*lca_rear_y - my} ${lca_rear_z - mz}"/>

    <!-- Knuckle on the lower ball joint (a tree ball joint, `type="ball"` alias of Drake's). -->
    <link name="knuckle_${side}">
      <!-- Knuckle with hub and brake: centre of mass out at the spindle (0.1 m outboard, 0.2 m
           above the lower ball joint), the inertia of a 0.35 x 0.25 x 0.45 m box. -->
      <inertial><origin xyz="0 ${reflect*0.1} 0.2"/><mass value="80"/><inertia ixx="${80*(0.25**2+0.45**2)/12}" ixy="0" ixz="0" iyy="${80*(0.35**2+0.45**2)/12}" iyz="0" izz="${80*(0.35**2+0.25**2)/12}"/></inertial>
      <visual><origin xyz="${(ubj_x - lbj_x)/2} ${reflect*(ubj_y - lbj_y)/2} ${(ubj_z - lbj_z)/2}"/><geometry><box size="0.12 0.12 ${ubj_z - lbj_z}"/></geometry></visual>
    </link>
    <joint name="lower_ball_${side}" type="ball">
      <parent link="lower_arm_${side}"/><child link="knuckle_${side}"/>
      <origin xyz="${lbj_x - mx} ${reflect*lbj_y - my} ${lbj_z - mz}"/>
    </joint>
    <drake:ball_constraint name="upper_ball_${side}">
      <drake:ball_constraint_body_A name="upper_arm_${side}"/>
      <drake:ball_constraint_body_B name="knuckle_${side}"/>
      <drake:ball_constraint_p_AP value="${ubj_x - umx} ${reflect*ubj_y - umy} ${ubj_z - umz}"/>
      <drake:ball_constraint_p_BQ value="${ubj_x - lbj_x} ${reflect*(ubj_y - lbj_y)} ${ubj_z - lbj_z}"/>
    </drake:ball_constraint>

    <!-- Wheel: frame origin at the wheel centre, y axis the spin axis (camber and toe). -->
    <link name="wheel_${side}">
      <inertial><mass value="150"/><inertia ixx="12" ixy="0" ixz="0" iyy="20" iyz="0" izz="12"/></inertial>
      <visual><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="${wheel_radius}" length="0.3"/></geometry></visual>
      <collision><origin rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="${wheel_radius}" length="0.3"/></geometry></collision>
    </link>
    <joint name="wheel_${side}_spin" type="continuous">
      <parent link="knuckle_${side}"/><child link="wheel_${side}"/>
      <origin xyz="${wheel_centre_x - lbj_x} ${reflect*(wheel_centre_y - lbj_y)} ${wheel_centre_z - lbj_z}"
              rpy="${-reflect*radians(static_camber_deg)} 0 ${-reflect*radians(static_toe_deg)}"/>
      <axis xyz="0 1 0"/>
    </joint>

    <!-- Tie rod: universal joint on the rack end (axes normal to the rod, frame z along it),
         ball at the steering arm. -->
    <xacro:property name="dx" value="${steering_arm_joint_x - tierod_inner_x}"/>
    <xacro:property name="dy" value="${reflect * (steering_arm_joint_y - tierod_inner_y)}"/>
    <xacro:property name="dz" value="${steering_arm_joint_z - tierod_inner_z}"/>
    <xacro:property name="rod" value="${sqrt(dx**2 + dy**2 + dz**2)}"/>
    <link name="tie_rod_${side}">
      <xacro:dw_box_inertial m="5" x="0.03" y="0.03" z="${rod}"/>
      <visual><origin xyz="0 0 ${rod/2}"/>
        <geometry><cylinder radius="0.015" length="${rod}"/></geometry></visual>
    </link>
    <drake:joint name="tie_rod_${side}_inner" type="universal">
      <parent link="rack"/><child link="tie_rod_${side}"/>
      <origin xyz="0 ${reflect*tierod_inner_y} 0" rpy="${-asin(dy / rod)} ${atan2(dx, dz)} 0"/>
    </drake:joint>
    <drake:ball_constraint name="tie_rod_${side}_outer">
      <drake:ball_constraint_body_A name="tie_rod_${side}"/>
      <drake:ball_constraint_body_B name="knuckle_${side}"/>
      <drake:ball_constraint_p_AP value="0 0 ${rod}"/>
      <drake:ball_constraint_p_BQ value="${steering_arm_joint_x - lbj_x} ${reflect*(steering_arm_joint_y - lbj_y)} ${steering_arm_joint_z - lbj_z}"/>
    </drake:ball_constraint>
    <xacro:if value="${bushings}">
      <!-- Tie-rod ends: translational rate only (ball joints), frame z along the rod. -->
      <truckdyn:bushing name="tierod_inner_bushing_${side}" stiffness="${tierod_end_k} ${tierod_end_k} ${tierod_end_k} 0 0 0" damping="0 0 0 0 0 0">
        <truckdyn:body_a link="rack" xyz="0 ${reflect*tierod_inner_y} 0" rpy="${-asin(dy / rod)} ${atan2(dx, dz)} 0"/>
        <truckdyn:body_b link="tie_rod_${side}" xyz="0 0 0"/>
      </truckdyn:bushing>
      <truckdyn:bushing name="tierod_outer_bushing_${side}" stiffness="${tierod_end_k} ${tierod_end_k} ${tierod_end_k} 0 0 0" damping="0 0 0 0 0 0">
        <truckdyn:body_a link="tie_rod_${side}" xyz="0 0 ${rod}"/>
        <truckdyn:body_b link="knuckle_${side}" xyz="${steering_arm_joint_x - lbj_x} ${reflect*(steering_arm_joint_y - lbj_y)} ${steering_arm_joint_z - lbj_z}"/>
      </truckdyn:bushing>
    </xacro:if>

    <!-- Coil-over between the parent and the lower wishbone. -->
    <truckdyn:spring_damper name="coilover_${side}" stiffness="${spring_k}" damping="${damper_c}" preload="${coilover_preload}">
      <truckdyn:body_a link="${parent}" xyz="${coilover_upper_x} ${reflect*coilover_upper_y} ${coilover_upper_z}"/>
      <truckdyn:body_b link="lower_arm_${side}" xyz="${coilover_lower_x - mx} ${reflect*coilover_lower_y - my} ${coilover_lower_z - mz}"/>
    </truckdyn:spring_damper>
  </xacro:macro>

  <!-- Steering rack: slides along y at the inner tie-rod joints' x and height. -->
  <xacro:macro name="steering_rack" params="parent">
    <link name="rack">
      <xacro:dw_box_inertial m="10" x="0.05" y="${2*tierod_inner_y}" z="0.05"/>
      <visual><geometry><cylinder radius="0.03" length="${2*tierod_inner_y}"/></geometry>
        <origin rpy="1.5707963267948966 0 0"/></visual>
    </link>
    <joint name="rack" type="prismatic">
      <parent link="${parent}"/><child link="rack"/>
      <origin xyz="${tierod_inner_x} 0 ${tierod_inner_z}"/><axis xyz="0 1 0"/>
      <limit lower="-0.1" upper="0.1" effort="0" velocity="0"/>
    </joint>
  </xacro:macro>

  <!-- The hardpoint table (left side) of one suspension on `parent`. -->
  <xacro:macro name="double_wishbone_hardpoints" params="parent">
    <truckdyn:hardpoint name="lca_front" link="${parent}" xyz="${lca_front_x} ${lca_front_y} ${lca_front_z}"/>
    <truckdyn:hardpoint name="lca_rear" link="${parent}" xyz="${lca_rear_x} ${lca_rear_y} ${lca_rear_z}"/>
    <truckdyn:hardpoint name="uca_front" link="${parent}" xyz="${uca_front_x} ${uca_front_y} ${uca_front_z}"/>
    <truckdyn:hardpoint name="uca_rear" link="${parent}" xyz="${uca_rear_x} ${uca_rear_y} ${uca_rear_z}"/>
    <truckdyn:hardpoint name="lbj" link="${parent}" xyz="${lbj_x} ${lbj_y} ${lbj_z}"/>
    <truckdyn:hardpoint name="ubj" link="${parent}" xyz="${ubj_x} ${ubj_y} ${ubj_z}"/>
    <truckdyn:hardpoint name="tierod_inner" link="${parent}" xyz="${tierod_inner_x} ${tierod_inner_y} ${tierod_inner_z}"/>
    <truckdyn:hardpoint name="steering_arm_joint" link="${parent}" xyz="${steering_arm_joint_x} ${steering_arm_joint_y} ${steering_arm_joint_z}"/>
    <truckdyn:hardpoint name="coilover_upper" link="${parent}" xyz="${coilover_upper_x} ${coilover_upper_y} ${coilover_upper_z}"/>
    <truckdyn:hardpoint name="coilover_lower" link="${parent}" xyz="${coilover_lower_x} ${coilover_lower_y} ${coilover_lower_z}"/>
    <truckdyn:hardpoint name="wheel_centre" link="${parent}" xyz="${wheel_centre_x} ${wheel_centre_y} ${wheel_centre_z}"/>
  </xacro:macro>
</robot>

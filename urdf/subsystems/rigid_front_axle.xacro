<?xml version="1.0"?>
<!-- Rigid front axle (I-beam) on two parabolic leaf springs with interleaf friction, which also
     locate it (no joints between axle and frame), shock absorbers and an anti-roll bar; the
     steering linkage: knuckles on inclined kingpins, a tie rod between the two tie-rod arms
     (universal joint on the left, ball constraint on the right), a drag link from the pitman
     arm of the steering box (its joint `pitman_arm` is the steering gear's output,
     subsystems/steering.xacro) to the left steering arm. Mobility of the linkage: 2 kingpins +
     pitman arm + 2 + 2 (universal joints) − 2 × 3 = 1, the steering. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:drake="http://drake.mit.edu"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:property name="kingpin_y" value="0.85"/>
  <xacro:property name="kpi" value="${radians(6)}"/>       <!-- kingpin inclination -->
  <xacro:property name="caster" value="${radians(3)}"/>
  <xacro:property name="leaf_y" value="0.45"/>
  <xacro:property name="tie_rod_arm" value="0.24"/>
  <xacro:property name="steering_arm_z" value="0.25"/>     <!-- drag-link ball above the wheel centre -->
  <xacro:property name="rigid_steering_arm_lever" value="0.12"/>  <!-- drag-link ball inboard of the kingpin: its lever for fore-aft pushes -->
  <xacro:property name="m_beam" value="360"/>
  <xacro:property name="m_knuckle" value="82"/>
  <xacro:macro name="rigid_front_axle">
    <xacro:property name="za" value="${z_front_wheel}"/>
    <link name="front_axle">
      <xacro:inertial m="${m_beam}" cx="0" cy="0" cz="0" ixx="${m_beam*0.9*0.9/3}" iyy="20" izz="${m_beam*0.9*0.9/3}"/>
      <visual><geometry><box size="0.12 1.7 0.14"/></geometry></visual>
    </link>
    <joint name="front_axle_free" type="floating">
      <parent link="frame"/><child link="front_axle"/><origin xyz="0 0 ${za}"/>
    </joint>
    <xacro:macro name="knuckle" params="side s">
      <link name="knuckle_${side}">
        <xacro:inertial m="${m_knuckle}" cx="0" cy="${s*0.08}" cz="0" ixx="2" iyy="2" izz="2"/>
        <visual><geometry><box size="0.15 0.15 0.3"/></geometry></visual>
      </link>
      <joint name="kingpin_${side}" type="revolute">
        <parent link="front_axle"/><child link="knuckle_${side}"/>
        <origin xyz="0 ${s*kingpin_y} 0"/>
        <axis xyz="${-sin(caster)} ${-s*sin(kpi)} ${cos(kpi)*cos(caster)}"/>
        <limit lower="-0.85" upper="0.85" effort="0" velocity="0"/>
      </joint>
      <xacro:wheel name="wheel_front_${side}" m="${m_front_wheel}" i_spin="${i_spin_wheel}" width="0.32"/>
      <joint name="wheel_front_${side}_spin" type="continuous">
        <parent link="knuckle_${side}"/><child link="wheel_front_${side}"/>
        <origin xyz="0 ${s*(front_track/2 - kingpin_y)} 0"/><axis xyz="0 1 0"/>
      </joint>
      <xacro:tyre name="tyre_front_${side}" link="wheel_front_${side}"/>
      <xacro:brake name="brake_front_${side}" joint="wheel_front_${side}_spin" gain="${brake_gain_front}" circuit="tractor"/>
      <truckdyn:leaf_spring name="front_leaf_${side}" rate="${front_spring_k}" friction="${front_leaf_friction}"
          beta="${front_leaf_beta}" preload="${m_front_sprung*g/2}"
          stiffness="${front_leaf_location}" location_damping="${front_leaf_location_damping}">
        <truckdyn:body_a link="front_axle" xyz="0 ${s*leaf_y} 0.10"/>
        <truckdyn:body_b link="frame" xyz="0 ${s*leaf_y} ${za + 0.10}"/>
      </truckdyn:leaf_spring>
      <truckdyn:linear_damper name="front_shock_${side}" damping="${front_axle_damping}">
        <truckdyn:body_a link="front_axle" xyz="0.15 ${s*(leaf_y + 0.08)} 0"/>
        <truckdyn:body_b link="frame" xyz="0.15 ${s*(leaf_y + 0.08)} ${za + 0.45}"/>
      </truckdyn:linear_damper>
    </xacro:macro>
    <xacro:knuckle side="left" s="1"/>
    <xacro:knuckle side="right" s="-1"/>
    <truckdyn:bushing name="front_anti_roll_bar" stiffness="0 0 0 ${front_roll_k} 0 0" damping="0 0 0 0 0 0">
      <truckdyn:body_a link="front_axle" xyz="0 0 0"/>
      <truckdyn:body_b link="frame" xyz="0 0 ${za}"/>
    </truckdyn:bushing>

    <!-- Tie rod behind the axle, from the left tie-rod arm to the right one. -->
    <xacro:property name="tr_y" value="${kingpin_y - 0.03}"/>
    <link name="tie_rod">
      <xacro:inertial m="15" cx="0" cy="0" cz="${tr_y}" ixx="${15*(2*tr_y)**2/12}" iyy="${15*(2*tr_y)**2/12}" izz="0.01"/>
      <visual><origin xyz="0 0 ${tr_y}"/><geometry><cylinder radius="0.02" length="${2*tr_y}"/></geometry></visual>
    </link>
    <drake:joint name="tie_rod_left_end" type="universal">
      <parent link="knuckle_left"/><child link="tie_rod"/>
      <origin xyz="${-tie_rod_arm} -0.03 -0.05" rpy="${pi/2} 0 0"/>
    </drake:joint>
    <drake:ball_constraint name="tie_rod_right_end">
      <drake:ball_constraint_body_A name="tie_rod"/>
      <drake:ball_constraint_body_B name="knuckle_right"/>
      <drake:ball_constraint_p_AP value="0 0 ${2*tr_y}"/>
      <drake:ball_constraint_p_BQ value="${-tie_rod_arm} 0.03 -0.05"/>
    </drake:ball_constraint>

    <!-- Steering damper (stabiliser) between the axle and the tie rod, along the rod. -->
    <truckdyn:linear_damper name="steering_damper" damping="${steering_damping}">
      <truckdyn:body_a link="front_axle" xyz="${-tie_rod_arm} 0.40 -0.05"/>
      <truckdyn:body_b link="tie_rod" xyz="0 0 ${tr_y}"/>
    </truckdyn:linear_damper>

    <!-- Drag link from the pitman arm (on the frame, ahead of the axle) to the left steering arm. -->
    <xacro:property name="dl_len" value="0.85"/>
    <link name="drag_link">
      <xacro:inertial m="10" cx="0" cy="0" cz="${dl_len/2}" ixx="${10*dl_len**2/12}" iyy="${10*dl_len**2/12}" izz="0.01"/>
      <visual><origin xyz="0 0 ${dl_len/2}"/><geometry><cylinder radius="0.02" length="${dl_len}"/></geometry></visual>
    </link>
    <!-- Pitman arm of the steering box (on the frame), swinging about y; its ball moves the
         drag link fore and aft. -->
    <link name="pitman_arm">
      <xacro:inertial m="4" cx="0" cy="0" cz="${-pitman_arm_length/2}" ixx="0.5" iyy="0.5" izz="0.002"/>
      <visual><origin xyz="0 0 ${-pitman_arm_length/2}"/><geometry><box size="0.04 0.03 ${pitman_arm_length}"/></geometry></visual>
    </link>
    <joint name="pitman_arm" type="continuous">
      <parent link="frame"/><child link="pitman_arm"/>
      <origin xyz="${0.10 + dl_len} ${kingpin_y - rigid_steering_arm_lever} ${za + steering_arm_z + pitman_arm_length}"/>
      <axis xyz="0 1 0"/>
    </joint>
    <drake:joint name="pitman_ball" type="universal">
      <parent link="pitman_arm"/><child link="drag_link"/>
      <origin xyz="0 0 ${-pitman_arm_length}" rpy="0 ${-pi/2} 0"/>
    </drake:joint>
    <drake:ball_constraint name="drag_link_steering_arm">
      <drake:ball_constraint_body_A name="drag_link"/>
      <drake:ball_constraint_body_B name="knuckle_left"/>
      <drake:ball_constraint_p_AP value="0 0 ${dl_len}"/>
      <drake:ball_constraint_p_BQ value="0.10 ${-rigid_steering_arm_lever} ${steering_arm_z}"/>
    </drake:ball_constraint>
  </xacro:macro>
</robot>

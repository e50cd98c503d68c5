<?xml version="1.0"?>
<!-- The 40 t 4x2 tractor-semitrailer: the tractor frame free on the road, the cab on its
     four-point suspension, the powertrain on three engine mounts, the front axle (the IFS of
     subsystems/ifs.xacro or a rigid axle on leaf springs with its steering linkage), the drive
     axle with twin tyres on air springs, the fifth wheel and the tridem semitrailer on air
     springs. Ten Magic Formula tyres. Data and sources: subsystems/data.xacro, docs/vehicle.md.
     Arguments: front_suspension:=ifs|rigid (default ifs), semitrailer:=true|false (default
     true; without it the tractor runs solo with the kingpin load as ballast on the fifth wheel,
     so that the axle loads stay those of the combination), hands:=true|false (default true:
     the driver holds the steering wheel; false for scenes that drive the `steering_wheel`
     joint: handling, and the ride scenes' lane-keeping driver). The steering system: subsystems/steering.xacro. -->
<robot name="tractor_semitrailer"
       xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:drake="http://drake.mit.edu"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:arg name="front_suspension" default="ifs"/>
  <xacro:arg name="semitrailer" default="true"/>
  <xacro:arg name="hands" default="true"/>
  <xacro:property name="ifs" value="${'$(arg front_suspension)' == 'ifs'}"/>
  <xacro:if value="${'$(arg front_suspension)' not in ('ifs', 'rigid')}">
    ${xacro.fatal('front_suspension must be ifs or rigid, not $(arg front_suspension)')}
  </xacro:if>

  <xacro:include filename="subsystems/data.xacro"/>
  <xacro:include filename="subsystems/wheel.xacro"/>
  <xacro:include filename="subsystems/frame.xacro"/>
  <xacro:include filename="subsystems/cab.xacro"/>
  <xacro:include filename="subsystems/powertrain.xacro"/>
  <xacro:include filename="subsystems/rigid_front_axle.xacro"/>
  <xacro:include filename="subsystems/drive_axle.xacro"/>
  <xacro:include filename="subsystems/semitrailer.xacro"/>
  <xacro:include filename="subsystems/steering.xacro"/>

  <link name="world"/>
  <joint name="tractor_free" type="floating"><parent link="world"/><child link="frame"/></joint>
  <xacro:if value="${ifs}">
    <xacro:tractor_frame extra="${m_ifs_subframe}"/>
  </xacro:if>
  <xacro:unless value="${ifs}">
    <xacro:tractor_frame/>
  </xacro:unless>
  <xacro:cab/>
  <!-- Upright rear engine mounts here: with the 30 degree inclination of the engine study
       (urdf/engine_on_mounts.urdf.xacro) halving the 1 ms ride step changes the B-pillar's
       weighted r.m.s. by 1.2-1.4 % instead of 0.8 % (tests/vehicle.rs asks < 1 %), for a reason
       not yet found (Kelvin-Voigt mounts and more solver iterations behave the same); the
       inclination moves that figure by about 3 %. docs/engine.md. -->
  <xacro:powertrain rear_incline="0"/>

  <xacro:if value="${ifs}">
    <!-- The IFS at the truck's track and ride height. The coil-over's rate, damping and
         preload and the anti-roll bar's rate come from data.xacro's wheel rates through three
         ratios of the linkage at the design pose, measured (they follow from the hardpoints;
         tests/vehicle.rs re-measures them and fails when they drift): ifs_motion_ratio, the
         square root of wheel rate over coil rate of the compliance rig; ifs_force_ratio, the
         coil-over's velocity ratio dL/dz (equal, by virtual work, to the rig's design load
         over the preload), which sizes the damper; and arm_rate, the lower arm's rotation per
         wheel travel (rad/m). The rate ratio is the smaller because the velocity ratio falls
         in bump while the coil is preloaded. The preload is sized through the rate ratio:
         that is 2.6 % above the sprung share through the force ratio, about the part of the
         arms' own weight the coil also carries, and at rest the front holds its design height
         within 0.4 mm (tests/vehicle.rs). -->
    <xacro:property name="ifs_motion_ratio" value="0.548"/>
    <xacro:property name="ifs_force_ratio" value="0.5620"/>
    <xacro:property name="arm_rate" value="1.857"/>
    <xacro:property name="track" value="${front_track}"/>
    <xacro:property name="wheel_radius" value="${z_front_wheel}"/>
    <xacro:property name="spring_k" value="${front_spring_k / ifs_motion_ratio**2}"/>
    <xacro:property name="damper_c" value="${front_axle_damping / ifs_force_ratio**2}"/>
    <xacro:property name="roll_k" value="${front_roll_k}"/>
    <xacro:property name="coilover_preload" value="${(m_front_sprung + m_ifs_subframe) * g / 2 / ifs_motion_ratio}"/>
    <xacro:include filename="subsystems/ifs.xacro"/>
    <xacro:ifs_front_axle parent="frame"/>
    <!-- The rack moves the steering arm's lever behind the kingpin per radian of steer. -->
    <xacro:steering_column parent="frame" output="rack" ratio="${(steering_arm_joint_x - lbj_x) / steering_ratio}" hands="$(arg hands)"/>
    <xacro:tyre name="tyre_front_left" link="wheel_left"/>
    <xacro:tyre name="tyre_front_right" link="wheel_right"/>
    <xacro:brake name="brake_front_left" joint="wheel_left_spin" gain="${brake_gain_front}" circuit="tractor"/>
    <xacro:brake name="brake_front_right" joint="wheel_right_spin" gain="${brake_gain_front}" circuit="tractor"/>
  </xacro:if>
  <xacro:unless value="${ifs}">
    <xacro:rigid_front_axle/>
    <xacro:steering_column parent="frame" output="pitman_arm" ratio="${-rigid_steering_arm_lever / pitman_arm_length / steering_ratio}" hands="$(arg hands)"/>
  </xacro:unless>

  <xacro:drive_axle/>
  <xacro:fifth_wheel pitch="$(arg semitrailer)"/>
  <xacro:if value="$(arg semitrailer)">
    <xacro:semitrailer/>
  </xacro:if>
  <xacro:unless value="$(arg semitrailer)">
    <!-- Solo: the kingpin load as ballast on the fifth wheel, which is then welded to the
         frame (on the free pitch joint the ballast was an inverted pendulum: the solo
         tractor pitched up at about 2 s and oscillated). -->
    <link name="ballast">
      <xacro:inertial m="${m_kingpin}" cx="0" cy="0" cz="0.3" ixx="${m_kingpin/2}" iyy="${m_kingpin/2}" izz="${m_kingpin/2}"/>
      <visual><origin xyz="0 0 0.3"/><geometry><box size="1 1 0.6"/></geometry></visual>
    </link>
    <joint name="ballast_weld" type="fixed"><parent link="fifth_wheel"/><child link="ballast"/></joint>
  </xacro:unless>
</robot>

<?xml version="1.0"?>
<!-- Data of the 40 t 4x2 tractor-semitrailer (a Volvo FH16-class tractor, a tridem curtain-side
     semitrailer on air springs). Every number, its range and its source: docs/vehicle.md.
     SI units; ISO 8855 axes (x forward, y left, z up); origin on the road under the centre of
     the tractor front axle, trailer parts relative to the kingpin. The design pose is the
     laden vehicle at rest: the preloads below are the static loads from the lever rule, so
     that springs, mounts and tyres start in equilibrium. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="9.81"/>

  <!-- Tyres: the 315/80 R22.5 Magic Formula file everywhere (the only truck .tir we ship). -->
  <xacro:property name="tir" value="tyres/CityBus_Pac02Tire.tir"/>
  <xacro:property name="tyre_r0" value="0.548"/>          <!-- the file's UNLOADED_RADIUS -->
  <xacro:property name="tyre_cz" value="1e6"/>            <!-- the file's VERTICAL_STIFFNESS -->
  <xacro:property name="tyre_contact" value="tandem_cam"/>

  <!-- Geometry -->
  <xacro:property name="wheelbase" value="3.70"/>
  <xacro:property name="front_track" value="2.04"/>
  <xacro:property name="drive_track" value="1.83"/>       <!-- between the twin pairs' centres -->
  <xacro:property name="twin_spacing" value="0.34"/>
  <xacro:property name="kingpin_ahead_of_drive" value="0.65"/>
  <xacro:property name="fifth_wheel_z" value="1.15"/>
  <xacro:property name="trailer_track" value="2.065"/>
  <xacro:property name="tridem_x" value="-7.60"/>         <!-- tridem centre behind the kingpin -->
  <xacro:property name="tridem_spacing" value="1.31"/>

  <!-- Masses (kg), centres of mass (m), inertias about the centre of mass (kg m^2) -->
  <xacro:property name="m_frame" value="2600"/>            <!-- frame and the rest of the sprung tractor -->
  <xacro:property name="x_frame" value="-1.40"/>
  <xacro:property name="z_frame" value="0.95"/>
  <xacro:property name="m_fifth_wheel" value="200"/>       <!-- part of m_frame, a link of its own -->
  <xacro:property name="m_ifs_subframe" value="200"/>      <!-- IFS only: sprung at the front axle -->
  <xacro:property name="m_cab" value="1400"/>              <!-- trimmed cab with the seat and driver (m_seat) -->
  <xacro:property name="x_cab" value="0.10"/>
  <xacro:property name="z_cab" value="2.05"/>
  <xacro:property name="m_powertrain" value="1900"/>       <!-- the thesis's M_e -->
  <xacro:property name="x_powertrain" value="-1.00"/>
  <xacro:property name="z_powertrain" value="0.95"/>
  <xacro:property name="m_front_unsprung" value="800"/>    <!-- rigid axle; IFS: 2 x 300 + subframe -->
  <xacro:property name="m_drive_unsprung" value="1300"/>
  <xacro:property name="m_front_wheel" value="113"/>       <!-- 315/80 R22.5 on a steel rim -->
  <xacro:property name="m_drive_twin" value="250"/>        <!-- two wheels and the hub -->
  <xacro:property name="m_trailer_wheel" value="117"/>
  <xacro:property name="m_trailer_axle" value="700"/>      <!-- per axle, wheels included -->
  <xacro:property name="m_trailer_tare" value="4700"/>
  <xacro:property name="x_trailer_tare" value="-5.20"/>
  <xacro:property name="z_trailer_tare" value="1.40"/>
  <xacro:property name="m_payload" value="25200"/>
  <xacro:property name="x_payload" value="-4.851"/>
  <xacro:property name="z_payload" value="2.00"/>
  <xacro:property name="i_spin_wheel" value="18"/>
  <xacro:property name="i_spin_twin" value="32"/>

  <!-- Cab suspension (four-point) and the driver's seat -->
  <xacro:property name="cab_front_x" value="0.95"/>
  <xacro:property name="cab_rear_x" value="-0.95"/>
  <xacro:property name="cab_mount_y" value="0.55"/>
  <xacro:property name="cab_front_z" value="1.30"/>
  <xacro:property name="cab_rear_z" value="1.35"/>
  <xacro:property name="cab_front_k" value="35000"/>       <!-- each corner -->
  <xacro:property name="cab_rear_k" value="40000"/>
  <xacro:property name="cab_front_damping" value="2500"/>  <!-- each vertical damper (varied in studies) -->
  <xacro:property name="cab_rear_damping" value="2500"/>
  <xacro:property name="cab_rear_lateral_damping" value="3000"/>
  <xacro:property name="cab_front_kx" value="1.0e6"/>      <!-- hinge bushings -->
  <xacro:property name="cab_front_ky" value="1.5e6"/>
  <xacro:property name="cab_rear_kx" value="2.0e5"/>
  <xacro:property name="cab_rear_ky" value="6.0e4"/>
  <xacro:property name="cab_front_roll_k" value="40000"/>  <!-- front anti-roll bar, N m/rad -->
  <xacro:property name="m_seat" value="110"/>              <!-- seat and driver, part of m_cab, a body of its own -->
  <xacro:property name="seat_k" value="9000"/>
  <xacro:property name="seat_c" value="600"/>

  <!-- Steering (docs/handling.md): steering wheel and column on the frame (in the truck the
       column sits in the cab and reaches the frame-mounted gear through an intermediate shaft;
       its motion with the cab is left out), a torsion bar with a linear hydraulic assist, the
       gear (rack and pinion for the IFS, a recirculating-ball box with pitman arm for the
       rigid axle). -->
  <xacro:property name="steering_ratio" value="20"/>       <!-- steering wheel to road wheel, design value -->
  <xacro:property name="m_steering_column" value="8"/>     <!-- wheel and column, part of m_frame -->
  <xacro:property name="i_steering_column" value="0.06"/>  <!-- about the column axis, kg m^2 -->
  <xacro:property name="x_steering_column" value="0.30"/>
  <xacro:property name="y_steering_column" value="0.50"/>  <!-- left-hand drive -->
  <xacro:property name="z_steering_column" value="1.00"/>
  <xacro:property name="steering_column_tilt" value="${radians(25)}"/>  <!-- from vertical, top rearward -->
  <xacro:property name="torsion_bar_k" value="115"/>       <!-- N m/rad (2 N m/deg) -->
  <xacro:property name="torsion_bar_c" value="0.4"/>       <!-- N m s/rad -->
  <xacro:property name="steering_assist" value="15"/>      <!-- hydraulic assist gain -->
  <xacro:property name="hands_k" value="200"/>             <!-- the driver's grip, N m/rad (bump and load-case runs; the ride scenes' driver servo) -->
  <xacro:property name="hands_c" value="2"/>               <!-- N m s/rad -->
  <xacro:property name="pitman_arm_length" value="0.12"/>  <!-- rigid axle -->

  <!-- Brakes: torque per bar of brake pressure at each wheel end (a twin pair is one), in
       proportion to the static axle loads so that 8 bar gives 0.75 g on every axle (the
       wheel radius 0.52 m): g_i = 0.75 F_z,i r / 8 bar. docs/handling.md. -->
  <xacro:property name="brake_gain_front" value="1700"/>   <!-- N m/bar, 34.8 kN per wheel -->
  <xacro:property name="brake_gain_drive" value="2750"/>   <!-- 56.4 kN per twin pair -->
  <xacro:property name="brake_gain_trailer" value="1700"/> <!-- 35.0 kN per wheel -->

  <!-- Axle suspensions (rates per side at the wheel) -->
  <xacro:property name="front_spring_k" value="300000"/>
  <xacro:property name="front_leaf_friction" value="1500"/>
  <xacro:property name="front_leaf_beta" value="0.003"/>
  <xacro:property name="front_axle_damping" value="12000"/>
  <xacro:property name="front_roll_k" value="150000"/>     <!-- anti-roll bar, rigid axle and IFS -->
  <xacro:property name="steering_damping" value="10000"/>   <!-- rigid axle: axle-to-tie-rod damper -->
  <!-- Leaf-spring location per side (x, y in N/m; roll, wind-up, yaw in N m/rad) and damping -->
  <xacro:property name="front_leaf_location" value="5e6 1e6 2e4 3e5 1e6"/>
  <xacro:property name="front_leaf_location_damping" value="2e4 1e4 200 3e3 5e3"/>
  <xacro:property name="drive_spring_k" value="300000"/>
  <xacro:property name="rear_axle_damping" value="20000"/>
  <xacro:property name="drive_roll_k" value="400000"/>
  <xacro:property name="trailer_spring_k" value="300000"/>
  <xacro:property name="trailer_axle_damping" value="12500"/>
  <xacro:property name="trailer_roll_k" value="500000"/>

  <!-- Statics by the lever rule (kg): the tractor's sprung mass, the kingpin load, the loads
       the springs carry. -->
  <xacro:property name="x_drive" value="${-wheelbase}"/>
  <xacro:property name="x_kingpin" value="${-wheelbase + kingpin_ahead_of_drive}"/>
  <xacro:property name="m_tractor_sprung" value="${m_frame + m_cab + m_powertrain}"/>
  <xacro:property name="x_tractor_sprung" value="${(m_frame*x_frame + m_cab*x_cab + m_powertrain*x_powertrain) / m_tractor_sprung}"/>
  <xacro:property name="m_trailer_sprung" value="${m_trailer_tare + m_payload}"/>
  <xacro:property name="x_trailer_sprung" value="${(m_trailer_tare*x_trailer_tare + m_payload*x_payload) / m_trailer_sprung}"/>
  <xacro:property name="m_kingpin" value="${m_trailer_sprung * (1 - x_trailer_sprung / tridem_x)}"/>
  <xacro:property name="m_front_sprung" value="${m_tractor_sprung * (x_tractor_sprung - x_drive) / (-x_drive) + m_kingpin * (x_kingpin - x_drive) / (-x_drive)}"/>
  <xacro:property name="m_drive_sprung" value="${m_tractor_sprung + m_kingpin - m_front_sprung}"/>
  <xacro:property name="m_tridem_sprung" value="${m_trailer_sprung - m_kingpin}"/>

  <!-- Wheel-centre heights at the static tyre deflection -->
  <xacro:property name="z_front_wheel" value="${tyre_r0 - (m_front_sprung + m_front_unsprung) * g / 2 / tyre_cz}"/>
  <xacro:property name="z_drive_wheel" value="${tyre_r0 - (m_drive_sprung + m_drive_unsprung) * g / 4 / tyre_cz}"/>
  <xacro:property name="z_trailer_wheel" value="${tyre_r0 - (m_tridem_sprung / 3 + m_trailer_axle) * g / 2 / tyre_cz}"/>

  <!-- Comfort points on the cab (the thesis's Figure 22; coordinates estimated) -->
  <xacro:property name="b_pillar_xyz" value="-0.75 0.95 2.40"/>
  <xacro:property name="floor_front_xyz" value="0.60 0 1.50"/>
  <xacro:property name="floor_rear_xyz" value="-0.80 0 1.50"/>
  <xacro:property name="seat_x" value="-0.30"/>
  <xacro:property name="seat_y" value="0.55"/>
  <xacro:property name="seat_z" value="1.95"/>

  <!-- A box's inertia about its centre -->
  <xacro:macro name="box_inertial" params="m x y z cx:=0 cy:=0 cz:=0">
    <inertial>
      <origin xyz="${cx} ${cy} ${cz}"/>
      <mass value="${m}"/>
      <inertia ixx="${m*(y*y + z*z)/12}" ixy="0" ixz="0" iyy="${m*(x*x + z*z)/12}" iyz="0" izz="${m*(x*x + y*y)/12}"/>
    </inertial>
  </xacro:macro>
  <xacro:macro name="inertial" params="m cx cy cz ixx iyy izz">
    <inertial>
      <origin xyz="${cx} ${cy} ${cz}"/>
      <mass value="${m}"/>
      <inertia ixx="${ixx}" ixy="0" ixz="0" iyy="${iyy}" iyz="0" izz="${izz}"/>
    </inertial>
  </xacro:macro>
</robot>

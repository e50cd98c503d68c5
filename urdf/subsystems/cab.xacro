<?xml version="1.0"?>
<!-- Cab on its four-point suspension: a vertical spring and damper at each corner (front pair
     on the tilt hinge, rear pair at the rear wall), hinge and rear bushings for the horizontal
     directions, a front anti-roll bar, and the rear lateral damper; the driver's seat on its
     own spring and damper. The cab is a free body: only these elements hold it. The
     thesis varies the cab front vertical, cab rear vertical and cab rear lateral dampers. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:macro name="cab">
    <link name="cab">
      <!-- m_cab is the cab with the seat and driver; the seat is a body of its own, so the
           shell takes the rest, its centre placed so that the two together are at x_cab, z_cab. -->
      <xacro:inertial m="${m_cab - m_seat}" cx="${(m_cab*x_cab - m_seat*seat_x) / (m_cab - m_seat)}"
          cy="${-m_seat*seat_y / (m_cab - m_seat)}" cz="${(m_cab*z_cab - m_seat*seat_z) / (m_cab - m_seat)}"
          ixx="1300" iyy="1800" izz="1500"/>
      <visual><origin xyz="0.15 0 2.35"/><geometry><box size="2.3 2.5 1.8"/></geometry></visual>
    </link>
    <joint name="cab_free" type="floating"><parent link="frame"/><child link="cab"/></joint>

    <!-- Static loads on the corners (lever rule about the mount lines). -->
    <xacro:property name="cab_front_share" value="${(x_cab - cab_rear_x) / (cab_front_x - cab_rear_x)}"/>
    <xacro:macro name="cab_corner" params="name x y z k c load kx ky">
      <truckdyn:spring_damper name="cab_${name}" stiffness="${k}" damping="${c}" preload="${load}">
        <truckdyn:body_a link="frame" xyz="${x} ${y} ${z - 0.25}"/>
        <truckdyn:body_b link="cab" xyz="${x} ${y} ${z}"/>
      </truckdyn:spring_damper>
      <truckdyn:bushing name="cab_${name}_bushing" stiffness="${kx} ${ky} 0 0 0 0" damping="${kx/300} ${ky/300} 0 0 0 0">
        <truckdyn:body_a link="frame" xyz="${x} ${y} ${z}"/>
        <truckdyn:body_b link="cab" xyz="${x} ${y} ${z}"/>
      </truckdyn:bushing>
    </xacro:macro>
    <xacro:cab_corner name="front_left" x="${cab_front_x}" y="${cab_mount_y}" z="${cab_front_z}"
        k="${cab_front_k}" c="${cab_front_damping}" load="${m_cab*g*cab_front_share/2}" kx="${cab_front_kx}" ky="${cab_front_ky}"/>
    <xacro:cab_corner name="front_right" x="${cab_front_x}" y="${-cab_mount_y}" z="${cab_front_z}"
        k="${cab_front_k}" c="${cab_front_damping}" load="${m_cab*g*cab_front_share/2}" kx="${cab_front_kx}" ky="${cab_front_ky}"/>
    <xacro:cab_corner name="rear_left" x="${cab_rear_x}" y="${cab_mount_y}" z="${cab_rear_z}"
        k="${cab_rear_k}" c="${cab_rear_damping}" load="${m_cab*g*(1 - cab_front_share)/2}" kx="${cab_rear_kx}" ky="${cab_rear_ky}"/>
    <xacro:cab_corner name="rear_right" x="${cab_rear_x}" y="${-cab_mount_y}" z="${cab_rear_z}"
        k="${cab_rear_k}" c="${cab_rear_damping}" load="${m_cab*g*(1 - cab_front_share)/2}" kx="${cab_rear_kx}" ky="${cab_rear_ky}"/>
    <truckdyn:bushing name="cab_front_anti_roll" stiffness="0 0 0 ${cab_front_roll_k} 0 0" damping="0 0 0 0 0 0">
      <truckdyn:body_a link="frame" xyz="${cab_front_x} 0 ${cab_front_z}"/>
      <truckdyn:body_b link="cab" xyz="${cab_front_x} 0 ${cab_front_z}"/>
    </truckdyn:bushing>
    <truckdyn:linear_damper name="cab_rear_lateral" damping="${cab_rear_lateral_damping}">
      <truckdyn:body_a link="frame" xyz="${cab_rear_x - 0.05} -0.40 1.40"/>
      <truckdyn:body_b link="cab" xyz="${cab_rear_x - 0.05} 0.30 1.40"/>
    </truckdyn:linear_damper>

    <!-- The driver's seat (seat and driver), on the cab floor. -->
    <link name="seat">
      <xacro:inertial m="${m_seat}" cx="${seat_x}" cy="${seat_y}" cz="${seat_z}" ixx="8" iyy="8" izz="6"/>
      <visual><origin xyz="${seat_x} ${seat_y} ${seat_z - 0.05}"/><geometry><box size="0.5 0.5 0.12"/></geometry></visual>
    </link>
    <joint name="seat_free" type="floating"><parent link="cab"/><child link="seat"/></joint>
    <truckdyn:spring_damper name="seat_suspension" stiffness="${seat_k}" damping="${seat_c}" preload="${m_seat*g}">
      <truckdyn:body_a link="cab" xyz="${seat_x} ${seat_y} ${seat_z - 0.30}"/>
      <truckdyn:body_b link="seat" xyz="${seat_x} ${seat_y} ${seat_z}"/>
    </truckdyn:spring_damper>
    <truckdyn:bushing name="seat_guide" stiffness="2e5 2e5 0 2e4 2e4 2e4" damping="2e3 2e3 0 200 200 200">
      <truckdyn:body_a link="cab" xyz="${seat_x} ${seat_y} ${seat_z}"/>
      <truckdyn:body_b link="seat" xyz="${seat_x} ${seat_y} ${seat_z}"/>
    </truckdyn:bushing>

    <!-- Comfort points (the thesis's Figure 22) -->
    <truckdyn:frame name="b_pillar" link="cab" xyz="${b_pillar_xyz}"/>
    <truckdyn:frame name="cab_floor_front" link="cab" xyz="${floor_front_xyz}"/>
    <truckdyn:frame name="cab_floor_rear" link="cab" xyz="${floor_rear_xyz}"/>
    <truckdyn:frame name="driver_seat" link="seat" xyz="${seat_x} ${seat_y} ${seat_z}"/>
  </xacro:macro>
</robot>

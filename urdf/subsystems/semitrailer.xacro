<?xml version="1.0"?>
<!-- Fifth wheel and tridem semitrailer. The fifth-wheel plate pitches on the tractor frame
     (revolute about y at the kingpin height); the kingpin turns in the plate (revolute about
     z): articulation in yaw, roll transmitted. The semitrailer's frame is at the kingpin;
     positions along it are relative to the kingpin. Its three axles hang on air springs
     (bellows of one group carry equal loads) with shock absorbers, each located by a bushing
     for the trailing arms (the axle welded to rigid arms acts as a stabiliser in roll). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:property name="trailer_bellows_y" value="0.65"/>
  <!-- pitch: false welds the plate to the frame (the solo tractor, whose ballast would
       otherwise stand on the free pitch joint as an inverted pendulum). -->
  <xacro:macro name="fifth_wheel" params="pitch:=true">
    <link name="fifth_wheel">
      <xacro:inertial m="${m_fifth_wheel}" cx="0" cy="0" cz="-0.05" ixx="30" iyy="20" izz="40"/>
      <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.9 0.9 0.08"/></geometry></visual>
    </link>
    <xacro:if value="${pitch}">
      <joint name="fifth_wheel_pitch" type="continuous">
        <parent link="frame"/><child link="fifth_wheel"/>
        <origin xyz="${x_kingpin} 0 ${fifth_wheel_z}"/><axis xyz="0 1 0"/>
      </joint>
    </xacro:if>
    <xacro:unless value="${pitch}">
      <joint name="fifth_wheel_weld" type="fixed">
        <parent link="frame"/><child link="fifth_wheel"/>
        <origin xyz="${x_kingpin} 0 ${fifth_wheel_z}"/>
      </joint>
    </xacro:unless>
  </xacro:macro>
  <xacro:macro name="semitrailer">
    <xacro:property name="zt" value="${z_trailer_wheel - fifth_wheel_z}"/>
    <xacro:property name="z_cg" value="${(m_trailer_tare*z_trailer_tare + m_payload*z_payload) / m_trailer_sprung - fifth_wheel_z}"/>
    <link name="semitrailer">
      <xacro:inertial m="${m_trailer_sprung}" cx="${x_trailer_sprung}" cy="0" cz="${z_cg}"
                      ixx="25500" iyy="461000" izz="470000"/>
      <visual><origin xyz="-5.2 0 1.25"/><geometry><box size="13.6 2.48 2.7"/></geometry></visual>
    </link>
    <joint name="kingpin" type="continuous">
      <parent link="fifth_wheel"/><child link="semitrailer"/><axis xyz="0 0 1"/>
    </joint>
    <xacro:macro name="trailer_axle" params="n x">
      <xacro:property name="m_beam" value="${m_trailer_axle - 2*m_trailer_wheel}"/>
      <link name="trailer_axle_${n}">
        <xacro:inertial m="${m_beam}" cx="0" cy="0" cz="0" ixx="${m_beam*0.9*0.9/3}" iyy="15" izz="${m_beam*0.9*0.9/3}"/>
        <visual><geometry><box size="0.15 1.8 0.15"/></geometry></visual>
      </link>
      <joint name="trailer_axle_${n}_free" type="floating">
        <parent link="semitrailer"/><child link="trailer_axle_${n}"/><origin xyz="${x} 0 ${zt}"/>
      </joint>
      <xacro:macro name="trailer_side" params="side s">
        <xacro:wheel name="wheel_trailer_${n}_${side}" m="${m_trailer_wheel}" i_spin="${i_spin_wheel}" width="0.38"/>
        <joint name="wheel_trailer_${n}_${side}_spin" type="continuous">
          <parent link="trailer_axle_${n}"/><child link="wheel_trailer_${n}_${side}"/>
          <origin xyz="0 ${s*trailer_track/2} 0"/><axis xyz="0 1 0"/>
        </joint>
        <xacro:tyre name="tyre_trailer_${n}_${side}" link="wheel_trailer_${n}_${side}"/>
        <xacro:brake name="brake_trailer_${n}_${side}" joint="wheel_trailer_${n}_${side}_spin" gain="${brake_gain_trailer}" circuit="trailer"/>
        <truckdyn:spring_damper name="trailer_air_spring_${n}_${side}" stiffness="${trailer_spring_k}" damping="0"
            preload="${m_tridem_sprung*g/6}">
          <truckdyn:body_a link="trailer_axle_${n}" xyz="-0.20 ${s*trailer_bellows_y} 0.10"/>
          <truckdyn:body_b link="semitrailer" xyz="${x - 0.20} ${s*trailer_bellows_y} ${zt + 0.40}"/>
        </truckdyn:spring_damper>
        <truckdyn:linear_damper name="trailer_shock_${n}_${side}" damping="${trailer_axle_damping}">
          <truckdyn:body_a link="trailer_axle_${n}" xyz="0.10 ${s*(trailer_bellows_y + 0.12)} 0"/>
          <truckdyn:body_b link="semitrailer" xyz="${x + 0.10} ${s*(trailer_bellows_y + 0.12)} ${zt + 0.40}"/>
        </truckdyn:linear_damper>
      </xacro:macro>
      <xacro:trailer_side side="left" s="1"/>
      <xacro:trailer_side side="right" s="-1"/>
      <truckdyn:bushing name="trailer_axle_${n}_location" stiffness="3e6 3e6 0 ${trailer_roll_k} 3e6 3e6"
          damping="1e4 1e4 0 2e3 1e4 1e4">
        <truckdyn:body_a link="trailer_axle_${n}" xyz="0 0 0"/>
        <truckdyn:body_b link="semitrailer" xyz="${x} 0 ${zt}"/>
      </truckdyn:bushing>
    </xacro:macro>
    <xacro:trailer_axle n="1" x="${tridem_x + tridem_spacing}"/>
    <xacro:trailer_axle n="2" x="${tridem_x}"/>
    <xacro:trailer_axle n="3" x="${tridem_x - tridem_spacing}"/>
  </xacro:macro>
</robot>

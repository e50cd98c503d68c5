<?xml version="1.0"?>
<!-- Tractor frame: the ladder frame with everything sprung that is not the cab or the
     powertrain (rails, cross-members, tanks, batteries, cooling, bumper, after-treatment); the
     fifth-wheel plate and the steering column are links of their own (the fifth_wheel macro of semitrailer.xacro). `extra` adds mass at the front
     axle (the IFS's sprung subframe and inner arm halves). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="tractor_frame" params="extra:=0">
    <xacro:property name="m_rest" value="${m_frame - m_fifth_wheel - m_steering_column}"/>
    <xacro:property name="x_rest" value="${(m_frame*x_frame - m_fifth_wheel*x_kingpin - m_steering_column*x_steering_column) / m_rest}"/>
    <xacro:property name="m_link" value="${m_rest + extra}"/>
    <link name="frame">
      <xacro:inertial m="${m_link}" cx="${m_rest*x_rest / m_link}" cy="0" cz="${(m_rest*z_frame + extra*0.70) / m_link}"
                      ixx="700" iyy="9000" izz="9300"/>
      <visual><origin xyz="-1.7 0.43 0.85"/><geometry><box size="6.2 0.08 0.28"/></geometry></visual>
      <visual><origin xyz="-1.7 -0.43 0.85"/><geometry><box size="6.2 0.08 0.28"/></geometry></visual>
      <visual><origin xyz="-1.5 0.75 0.65"/><geometry><box size="1.0 0.45 0.55"/></geometry></visual>
    </link>
  </xacro:macro>
</robot>

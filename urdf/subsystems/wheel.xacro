<?xml version="1.0"?>
<!-- The wheel subsystem: a wheel link (frame at the wheel centre, y the spin axis), its
     Magic Formula tyre and its brake, used by every axle. The tyre file `tir` (data.xacro) is relative to
     urdf/; element files resolve relative to this file, hence the `../`. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <!-- A wheel link: mass m (kg), spin inertia i_spin (kg m²), width (m) for the visual and the
       transverse inertia. -->
  <xacro:macro name="wheel" params="name m i_spin width">
    <link name="${name}">
      <inertial><mass value="${m}"/><inertia ixx="${i_spin/2 + m*width*width/12}" ixy="0" ixz="0" iyy="${i_spin}" iyz="0" izz="${i_spin/2 + m*width*width/12}"/></inertial>
      <visual><origin rpy="${pi/2} 0 0"/><geometry><cylinder radius="${tyre_r0}" length="${width}"/></geometry></visual>
    </link>
  </xacro:macro>
  <!-- The tyre on wheel link `link`; twin:=0.34 makes it a twin pair that far apart (m). -->
  <xacro:macro name="tyre" params="name link twin:=0">
    <xacro:if value="${twin == 0}">
      <truckdyn:tyre name="${name}" link="${link}" tir="../${tir}" contact="${tyre_contact}"/>
    </xacro:if>
    <xacro:unless value="${twin == 0}">
      <truckdyn:tyre name="${name}" link="${link}" tir="../${tir}" contact="${tyre_contact}" twin_spacing="${twin}"/>
    </xacro:unless>
  </xacro:macro>
  <!-- The friction brake on spin joint `joint`: gain N m/bar, circuit `tractor` or `trailer`
       (the scenes' brake_pressure inputs address circuits). -->
  <xacro:macro name="brake" params="name joint gain circuit">
    <truckdyn:brake name="${name}" joint="${joint}" gain="${gain}" circuit="${circuit}"/>
  </xacro:macro>
</robot>

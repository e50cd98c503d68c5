<?xml version="1.0"?>
<!-- Powertrain (engine and gearbox, the thesis's 1900 kg) on three engine mounts: one front
     mount in the middle and two rear mounts on the sides (the thesis's layout), each a
     truckdyn:mount with the Berg models of urdf/mounts/*.toml along x, y, z of its frame and its
     share of the static load as preload. The rear pair is inclined: each rear mount frame is
     rolled by mount_rear_incline about x so that its z axis (the stiff compression direction)
     leans towards the crankshaft plane, as the flywheel-housing brackets of heavy-truck
     engines are. x is along the crankshaft, z up (thesis Figure 14).
     Macro parameters: parent (the frame link), mount_model = berg | kv (kv: the Kelvin-Voigt
     equivalents urdf/mounts/*_kv.toml, docs/engine.md), rear_incline (rad, default
     mount_rear_incline; the tractor-semitrailer passes 0, see its file). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:property name="mount_front_x" value="-0.05"/>
  <xacro:property name="mount_front_z" value="0.90"/>
  <xacro:property name="mount_rear_x" value="-1.30"/>
  <xacro:property name="mount_rear_y" value="0.45"/>
  <xacro:property name="mount_rear_z" value="0.95"/>
  <xacro:property name="mount_rear_incline" value="${radians(30)}"/>
  <xacro:macro name="powertrain" params="parent:=frame mount_model:=berg rear_incline:=${mount_rear_incline}">
    <xacro:if value="${mount_model not in ('berg', 'kv')}">
      ${xacro.fatal('mount_model must be berg or kv, not ' + mount_model)}
    </xacro:if>
    <xacro:property name="sfx" value="${'' if mount_model == 'berg' else '_kv'}"/>
    <link name="powertrain">
      <xacro:inertial m="${m_powertrain}" cx="${x_powertrain}" cy="0" cz="${z_powertrain}" ixx="180" iyy="750" izz="700"/>
      <visual><origin xyz="${x_powertrain} 0 ${z_powertrain}"/><geometry><box size="2.0 0.9 1.1"/></geometry></visual>
    </link>
    <joint name="powertrain_free" type="floating"><parent link="${parent}"/><child link="powertrain"/></joint>
    <xacro:property name="front_share" value="${(x_powertrain - mount_rear_x) / (mount_front_x - mount_rear_x)}"/>
    <truckdyn:mount name="engine_mount_front" params_x="../mounts/front_x${sfx}.toml" params_y="../mounts/front_y${sfx}.toml"
        params_z="../mounts/front_z${sfx}.toml" preload="0 0 ${m_powertrain*g*front_share}">
      <truckdyn:body_a link="${parent}" xyz="${mount_front_x} 0 ${mount_front_z}"/>
      <truckdyn:body_b link="powertrain" xyz="${mount_front_x} 0 ${mount_front_z}"/>
    </truckdyn:mount>
    <!-- A rear mount rolled by `roll` about x carries its vertical share W as (0, W sin roll,
         W cos roll) in its own axes. -->
    <xacro:macro name="rear_mount" params="side y roll">
      <xacro:property name="w_rear" value="${m_powertrain*g*(1 - front_share)/2}"/>
      <truckdyn:mount name="engine_mount_rear_${side}" params_x="../mounts/rear_x${sfx}.toml" params_y="../mounts/rear_y${sfx}.toml"
          params_z="../mounts/rear_z${sfx}.toml" preload="0 ${w_rear*sin(roll)} ${w_rear*cos(roll)}">
        <truckdyn:body_a link="${parent}" xyz="${mount_rear_x} ${y} ${mount_rear_z}" rpy="${roll} 0 0"/>
        <truckdyn:body_b link="powertrain" xyz="${mount_rear_x} ${y} ${mount_rear_z}" rpy="${roll} 0 0"/>
      </truckdyn:mount>
    </xacro:macro>
    <xacro:rear_mount side="left" y="${mount_rear_y}" roll="${rear_incline}"/>
    <xacro:rear_mount side="right" y="${-mount_rear_y}" roll="${-rear_incline}"/>
  </xacro:macro>
</robot>

<?xml version="1.0"?>
<!-- Drive axle with twin tyres on air springs: two bellows (one per side), shock absorbers, and
     the axle location of the trailing arms and the V-rod lumped into one bushing (stiff along
     x and y, in wind-up and steer; the stabiliser's roll stiffness about x). The wheels are
     driven through their spin joints (a drive torque input or the speed controller). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:property name="bellows_y" value="0.60"/>
  <xacro:macro name="drive_axle">
    <xacro:property name="za" value="${z_drive_wheel}"/>
    <xacro:property name="m_housing" value="${m_drive_unsprung - 2*m_drive_twin}"/>
    <link name="drive_axle">
      <xacro:inertial m="${m_housing}" cx="0" cy="0" cz="0" ixx="${m_housing*0.8*0.8/3}" iyy="40" izz="${m_housing*0.8*0.8/3}"/>
      <visual><geometry><box size="0.3 1.6 0.25"/></geometry></visual>
    </link>
    <joint name="drive_axle_free" type="floating">
      <parent link="frame"/><child link="drive_axle"/><origin xyz="${x_drive} 0 ${za}"/>
    </joint>
    <xacro:macro name="drive_side" params="side s">
      <xacro:wheel name="wheel_drive_${side}" m="${m_drive_twin}" i_spin="${i_spin_twin}" width="0.66"/>
      <joint name="wheel_drive_${side}_spin" type="continuous">
        <parent link="drive_axle"/><child link="wheel_drive_${side}"/>
        <origin xyz="0 ${s*drive_track/2} 0"/><axis xyz="0 1 0"/>
      </joint>
      <xacro:tyre name="tyres_drive_${side}" link="wheel_drive_${side}" twin="${twin_spacing}"/>
      <xacro:brake name="brake_drive_${side}" joint="wheel_drive_${side}_spin" gain="${brake_gain_drive}" circuit="tractor"/>
      <truckdyn:spring_damper name="drive_air_spring_${side}" stiffness="${drive_spring_k}" damping="0"
          preload="${m_drive_sprung*g/2}">
        <truckdyn:body_a link="drive_axle" xyz="-0.05 ${s*bellows_y} 0.10"/>
        <truckdyn:body_b link="frame" xyz="${x_drive - 0.05} ${s*bellows_y} ${za + 0.40}"/>
      </truckdyn:spring_damper>
      <truckdyn:linear_damper name="drive_shock_${side}" damping="${rear_axle_damping}">
        <truckdyn:body_a link="drive_axle" xyz="0.15 ${s*(bellows_y + 0.12)} 0"/>
        <truckdyn:body_b link="frame" xyz="${x_drive + 0.15} ${s*(bellows_y + 0.12)} ${za + 0.45}"/>
      </truckdyn:linear_damper>
    </xacro:macro>
    <xacro:drive_side side="left" s="1"/>
    <xacro:drive_side side="right" s="-1"/>
    <truckdyn:bushing name="drive_axle_location" stiffness="3e6 3e6 0 ${drive_roll_k} 3e6 3e6"
        damping="1e4 1e4 0 2e3 1e4 1e4">
      <truckdyn:body_a link="drive_axle" xyz="0 0 0"/>
      <truckdyn:body_b link="frame" xyz="${x_drive} 0 ${za}"/>
    </truckdyn:bushing>
  </xacro:macro>
</robot>

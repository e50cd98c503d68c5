<?xml version="1.0"?>
<!-- The powertrain on its three engine mounts (thesis §3.3, Papers A and B): the same
     subsystem as the tractor-semitrailer's (subsystems/powertrain.xacro with the data of
     subsystems/data.xacro), hung from a chassis link whose motion a scene prescribes (a
     `body_motion` input: the tractor frame recorded by a ride run). The chassis link's frame
     is the tractor frame's, so the mount points are where they are on the truck.
     Arguments: mount_model:=berg|kv (default berg; kv = the Kelvin-Voigt equivalents,
     docs/engine.md); actuators:=false|true - the adaptronic mounting system of thesis §3.2:
     two truckdyn:actuator elements (Eq. 10, |F_a| <= act_f_max = 500 N, about 2.7 % of the
     engine weight) in parallel with the front mount (lateral, chassis y) and the left rear
     mount (vertical, chassis z); their coefficients act_{front,rear}_{a,b,c,d} (SI), an optional
     skyhook gain act_{front,rear}_skyhook on the engine's absolute velocity (N s/m, beyond the
     thesis), the axes and the rear actuator's side act_rear_y are properties, so studies vary
     them (set and vary flags). -->
<robot name="engine_on_mounts"
       xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:arg name="mount_model" default="berg"/>
  <xacro:arg name="actuators" default="false"/>
  <xacro:property name="act_f_max" value="500"/>
  <xacro:property name="act_front_a" value="0"/>
  <xacro:property name="act_front_b" value="0"/>
  <xacro:property name="act_front_c" value="0"/>
  <xacro:property name="act_front_d" value="0"/>
  <xacro:property name="act_front_skyhook" value="0"/>
  <xacro:property name="act_front_axis" value="0 1 0"/>
  <xacro:property name="act_rear_a" value="0"/>
  <xacro:property name="act_rear_b" value="0"/>
  <xacro:property name="act_rear_c" value="0"/>
  <xacro:property name="act_rear_d" value="0"/>
  <xacro:property name="act_rear_skyhook" value="0"/>
  <xacro:property name="act_rear_axis" value="0 0 1"/>
  <xacro:property name="act_rear_y" value="0.45"/>
  <xacro:include filename="subsystems/data.xacro"/>
  <xacro:include filename="subsystems/powertrain.xacro"/>
  <link name="chassis"/>
  <xacro:powertrain parent="chassis" mount_model="$(arg mount_model)"/>
  <xacro:if value="$(arg actuators)">
    <truckdyn:actuator name="actuator_front" a="${act_front_a}" b="${act_front_b}" c="${act_front_c}"
        d="${act_front_d}" skyhook="${act_front_skyhook}" f_max="${act_f_max}" axis="${act_front_axis}">
      <truckdyn:body_a link="chassis" xyz="${mount_front_x} 0 ${mount_front_z}"/>
      <truckdyn:body_b link="powertrain" xyz="${mount_front_x} 0 ${mount_front_z}"/>
    </truckdyn:actuator>
    <truckdyn:actuator name="actuator_rear" a="${act_rear_a}" b="${act_rear_b}" c="${act_rear_c}"
        d="${act_rear_d}" skyhook="${act_rear_skyhook}" f_max="${act_f_max}" axis="${act_rear_axis}">
      <truckdyn:body_a link="chassis" xyz="${mount_rear_x} ${act_rear_y} ${mount_rear_z}"/>
      <truckdyn:body_b link="powertrain" xyz="${mount_rear_x} ${act_rear_y} ${mount_rear_z}"/>
    </truckdyn:actuator>
  </xacro:if>
</robot>

<?xml version="1.0"?>
<!-- The powertrain on its three engine mounts (thesis §3.3, Papers A and B): the same
     subsystem as the tractor-semitrailer's (subsystems/powertrain.xacro with the data of
     subsystems/data.xacro), hung from a chassis link whose motion a scene prescribes (a
     `body_motion` input: the tractor frame recorded by a ride run). The chassis link's frame
     is the tractor frame's, so the mount points are where they are on the truck.
     Argument: mount_model:=berg|kv (default berg; kv = the Kelvin-Voigt equivalents,
     docs/engine.md). -->
<robot name="engine_on_mounts"
       xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <xacro:arg name="mount_model" default="berg"/>
  <xacro:include filename="subsystems/data.xacro"/>
  <xacro:include filename="subsystems/powertrain.xacro"/>
  <link name="chassis"/>
  <xacro:powertrain parent="chassis" mount_model="$(arg mount_model)"/>
</robot>

<?xml version="1.0"?>
<!-- A 120 kg block with products of inertia on three Kelvin-Voigt mounts, one of them on
     inclined frames, centre of mass off the link origin: tests/linearize.rs builds its 6x6 K,
     C and M by hand and compares the modes. No gravity and no preload in the scene, so the
     design pose is the equilibrium and there is no geometric stiffness. -->
<robot name="block_three_mounts" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="ground"/>
  <link name="block">
    <inertial>
      <origin xyz="0.1 -0.05 0.2"/>
      <mass value="120"/>
      <inertia ixx="8" ixy="0.6" ixz="-0.4" iyy="14" iyz="0.3" izz="11"/>
    </inertial>
  </link>
  <joint name="free" type="floating"><parent link="ground"/><child link="block"/><origin xyz="0 0 1"/></joint>
  <truckdyn:mount name="front" params_x="kv_soft.toml" params_y="kv_mid.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="0.5 0 1"/>
    <truckdyn:body_b link="block" xyz="0.5 0 0"/>
  </truckdyn:mount>
  <truckdyn:mount name="rear_left" params_x="kv_mid.toml" params_y="kv_soft.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="-0.4 0.3 0.9" rpy="0.6 0 0"/>
    <truckdyn:body_b link="block" xyz="-0.4 0.3 -0.1" rpy="0.6 0 0"/>
  </truckdyn:mount>
  <truckdyn:mount name="rear_right" params_x="kv_mid.toml" params_y="kv_soft.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="-0.4 -0.3 0.9" rpy="-0.6 0.2 0"/>
    <truckdyn:body_b link="block" xyz="-0.4 -0.3 -0.1" rpy="-0.6 0.2 0"/>
  </truckdyn:mount>
</robot>

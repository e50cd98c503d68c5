<?xml version="1.0"?>
<!-- A decoupled layout: three identical mounts (kx, ky, kz = soft, mid, stiff) in the plane of
     the centre of mass, their centroid at it, sum of x y over the mounts zero; the inertia
     diagonal in the same axes. The stiffness matrix is then diagonal in the centre-of-mass
     coordinates: six pure modes (tests/linearize.rs). -->
<robot name="decoupled" xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <link name="ground"/>
  <link name="block">
    <inertial>
      <mass value="200"/>
      <inertia ixx="9" ixy="0" ixz="0" iyy="21" iyz="0" izz="26"/>
    </inertial>
  </link>
  <joint name="free" type="floating"><parent link="ground"/><child link="block"/><origin xyz="0 0 1"/></joint>
  <truckdyn:mount name="front" params_x="kv_soft.toml" params_y="kv_mid.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="0.6 0 1"/>
    <truckdyn:body_b link="block" xyz="0.6 0 0"/>
  </truckdyn:mount>
  <truckdyn:mount name="rear_left" params_x="kv_soft.toml" params_y="kv_mid.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="-0.3 0.35 1"/>
    <truckdyn:body_b link="block" xyz="-0.3 0.35 0"/>
  </truckdyn:mount>
  <truckdyn:mount name="rear_right" params_x="kv_soft.toml" params_y="kv_mid.toml" params_z="kv_stiff.toml">
    <truckdyn:body_a link="ground" xyz="-0.3 -0.35 1"/>
    <truckdyn:body_b link="block" xyz="-0.3 -0.35 0"/>
  </truckdyn:mount>
</robot>

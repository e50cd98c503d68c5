<?xml version="1.0"?>
<!-- Steering system: the steering wheel and column (one link on a revolute joint
     `steering_wheel` on the frame, positive turning left as the driver sees it), the torsion bar
     and the gear with its hydraulic assist (one truckdyn:steering_gear from the column joint to
     the gear's output joint: the IFS's rack, or the pitman arm of the rigid axle's steering
     box), and, with `hands` true, the driver's grip holding the wheel at its centre (a
     rotational bushing to the frame: bump and load-case runs). Handling scenes drive the
     `steering_wheel` joint with a servo (angle input) or a joint torque (torque input) and set
     hands:=false; so do the ride scenes, whose lane-keeping driver's servo has the grip's
     stiffness and damping. Data: data.xacro, docs/handling.md. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:truckdyn="https://github.com/truckdyn/truckdyn/urdf">
  <!-- output: the gear's output joint; ratio: its coordinate per pinion radian (m/rad for a
       rack, rad/rad for a pitman shaft), signed so that a positive wheel angle steers left. -->
  <xacro:macro name="steering_column" params="parent output ratio hands">
    <xacro:property name="xyz" value="${x_steering_column} ${y_steering_column} ${z_steering_column}"/>
    <xacro:property name="rpy" value="0 ${-steering_column_tilt} 0"/>
    <link name="steering_column">
      <inertial>
        <origin xyz="0 0 0.5"/>
        <mass value="${m_steering_column}"/>
        <inertia ixx="0.7" ixy="0" ixz="0" iyy="0.7" iyz="0" izz="${i_steering_column}"/>
      </inertial>
      <visual><origin xyz="0 0 0.5"/><geometry><cylinder radius="0.02" length="1.0"/></geometry></visual>
      <visual><origin xyz="0 0 1.0"/><geometry><cylinder radius="0.25" length="0.03"/></geometry></visual>
    </link>
    <joint name="steering_wheel" type="continuous">
      <parent link="${parent}"/><child link="steering_column"/>
      <origin xyz="${xyz}" rpy="${rpy}"/><axis xyz="0 0 1"/>
    </joint>
    <truckdyn:steering_gear name="steering_gear" input="steering_wheel" output="${output}"
        ratio="${ratio}" torsion_stiffness="${torsion_bar_k}" torsion_damping="${torsion_bar_c}"
        assist="${steering_assist}"/>
    <xacro:if value="${hands}">
      <truckdyn:bushing name="driver_hands" stiffness="0 0 0 0 0 ${hands_k}" damping="0 0 0 0 0 ${hands_c}">
        <truckdyn:body_a link="${parent}" xyz="${xyz}" rpy="${rpy}"/>
        <truckdyn:body_b link="steering_column" xyz="0 0 0"/>
      </truckdyn:bushing>
    </xacro:if>
  </xacro:macro>
</robot>

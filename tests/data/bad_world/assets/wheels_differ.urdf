<?xml version="1.0"?>
<!-- protean's default patrol robot: a differential-drive box with two driven wheels
     and a passive rear caster. Frame of base_link: x forward, y left, z up, origin at
     the chassis box centre. Masses and inertias are those of uniform solids. -->
<robot name="patrol_bot">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <!-- box 0.30 x 0.24 x 0.10 m: I = m/12 (b^2 + c^2) -->
      <inertia ixx="0.011267" ixy="0" ixz="0" iyy="0.016667" iyz="0" izz="0.0246"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.24 0.10"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.24 0.10"/></geometry>
    </visual>
  </link>

  <!-- Driven wheels: radius 0.05 m, width 0.025 m, 0.2 kg; axle 0.06 m ahead of the
       chassis centre and 0.02 m below it, so the chassis clears the ground by 0.02 m. -->
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <mass value="0.2"/>
      <!-- cylinder about its own z: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + h^2) / 12 -->
      <inertia ixx="0.00013542" ixy="0" ixz="0" iyy="0.00013542" iyz="0" izz="0.00025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.025"/></geometry>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0.06 0.1425 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.5" velocity="20.0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00013542" ixy="0" ixz="0" iyy="0.00013542" iyz="0" izz="0.00025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.025"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.025"/></geometry>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0.06 -0.1425 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.5" velocity="20.0"/>
  </joint>

  <!-- Passive caster: a low-friction ball under the rear of the chassis. -->
  <link name="caster">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- solid sphere: I = 2/5 m r^2 -->
      <inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.11 0 -0.05" rpy="0 0 0"/>
  </joint>
</robot>

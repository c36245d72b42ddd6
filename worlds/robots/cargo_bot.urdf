<?xml version="1.0"?>
<!-- cargo_bot: a larger, heavier differential-drive base (4.0 kg, 0.49 m wide, 0.60 m
     long), written by us in ROS conventions with another common wheel convention than
     burger_bot's: the wheel frames are turned with rpy="1.5708 0 0" and spin about -z
     (axis 0 0 -1), so both axles point along the chassis +y axis.
       * root `base_footprint` (massless, on the ground), `base_link` 0.12 m above it
         by a fixed joint, a massless `laser_link` frame at the front;
       * chassis box 0.60 x 0.40 x 0.15 m, 3.2 kg; wheels r = 0.08 m, 0.04 m wide,
         0.35 kg, 0.10 m ahead of the chassis centre, track 0.45 m; a 0.03 m rear caster
         ball, 0.1 kg, on a fixed joint.
     Masses and inertias are those of uniform solids. Motors: 2 N m, 10 rad/s (0.8 m/s). -->
<robot name="cargo_bot">
  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.2"/>
      <!-- box 0.60 x 0.40 x 0.15 m: I = m/12 (b^2 + c^2) -->
      <inertia ixx="0.048667" ixy="0" ixz="0" iyy="0.102" iyz="0" izz="0.138667"/>
    </inertial>
    <collision>
      <geometry><box size="0.60 0.40 0.15"/></geometry>
    </collision>
    <visual>
      <geometry><box size="0.60 0.40 0.15"/></geometry>
    </visual>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel_link"/>
    <origin xyz="0.10 0.225 -0.04" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="2.0" velocity="10.0"/>
  </joint>
  <link name="left_wheel_link">
    <inertial>
      <mass value="0.35"/>
      <!-- cylinder about its z: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + h^2) / 12 -->
      <inertia ixx="0.00060667" ixy="0" ixz="0" iyy="0.00060667" iyz="0" izz="0.00112"/>
    </inertial>
    <collision>
      <geometry><cylinder length="0.04" radius="0.08"/></geometry>
    </collision>
    <visual>
      <geometry><cylinder length="0.04" radius="0.08"/></geometry>
    </visual>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel_link"/>
    <origin xyz="0.10 -0.225 -0.04" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="2.0" velocity="10.0"/>
  </joint>
  <link name="right_wheel_link">
    <inertial>
      <mass value="0.35"/>
      <inertia ixx="0.00060667" ixy="0" ixz="0" iyy="0.00060667" iyz="0" izz="0.00112"/>
    </inertial>
    <collision>
      <geometry><cylinder length="0.04" radius="0.08"/></geometry>
    </collision>
    <visual>
      <geometry><cylinder length="0.04" radius="0.08"/></geometry>
    </visual>
  </link>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.24 0 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="caster_link">
    <inertial>
      <mass value="0.1"/>
      <!-- solid sphere: I = 2/5 m r^2 -->
      <inertia ixx="0.000036" ixy="0" ixz="0" iyy="0.000036" iyz="0" izz="0.000036"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0.25 0 0.10" rpy="0 0 0"/>
  </joint>
  <link name="laser_link"/>
</robot>

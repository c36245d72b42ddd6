<?xml version="1.0"?>
<!-- A bad robot for the malformed-input corpus: burger_bot with four wheels on axles along y. -->
<!-- burger_bot: a small two-wheeled robot with the published dimensions and masses of a
     TurtleBot3 Burger (wheels r = 0.033 m, 0.018 m wide, 0.0285 kg, track 0.16 m; base
     0.826 kg; a 0.114 kg laser on top), written by us in ROS conventions (REP 103, 105,
     120) so that it loads the way ROS robots ship:
       * the root is a massless `base_footprint` on the ground, `base_link` hangs from it
         by a fixed joint; `imu_link` is a massless frame; `base_scan` a light link;
       * wheel joints turn the wheel frame with rpy="-1.5708 0 0" and spin about its z
         axis (axis 0 0 1), the TurtleBot3 convention;
       * the caster is a small box skid under the rear, on a fixed joint.
     Masses and inertias are those of uniform solids of the collision shapes. The motor
     limits (about a Dynamixel XL430's: 1 N m, 6.5 rad/s = 0.21 m/s) are given here;
     the robot's own description gives none. -->
<robot name="burger_bot">
  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.010" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <mass value="0.826"/>
      <!-- box 0.140 x 0.140 x 0.143 m: I = m/12 (b^2 + c^2) -->
      <inertia ixx="0.0027567" ixy="0" ixz="0" iyy="0.0027567" iyz="0" izz="0.0026982"/>
    </inertial>
    <collision>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <geometry><box size="0.140 0.140 0.143"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.032 0 0.070" rpy="0 0 0"/>
      <geometry><box size="0.140 0.140 0.143"/></geometry>
    </visual>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.080 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.0" velocity="6.5"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0285"/>
      <!-- cylinder about its z: I_zz = m r^2 / 2, I_xx = I_yy = m (3 r^2 + h^2) / 12 -->
      <inertia ixx="8.529e-6" ixy="0" ixz="0" iyy="8.529e-6" iyz="0" izz="1.5518e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.018" radius="0.033"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.018" radius="0.033"/></geometry>
    </visual>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.080 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1.0" velocity="6.5"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0285"/>
      <inertia ixx="8.529e-6" ixy="0" ixz="0" iyy="8.529e-6" iyz="0" izz="1.5518e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.018" radius="0.033"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.018" radius="0.033"/></geometry>
    </visual>
  </link>

  <joint name="caster_back_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_link"/>
    <origin xyz="-0.081 0 -0.004" rpy="-1.5708 0 0"/>
  </joint>
  <link name="caster_back_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.004e-7" ixy="0" ixz="0" iyy="5.417e-7" iyz="0" izz="4.0875e-7"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.030 0.009 0.020"/></geometry>
    </collision>
  </link>

  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="-0.032 0 0.068" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>

  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="-0.032 0 0.172" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.114"/>
      <inertia ixx="9.564e-5" ixy="0" ixz="0" iyy="9.564e-5" iyz="0" izz="1.724e-4"/>
    </inertial>
    <collision>
      <origin xyz="0.015 0 -0.0065" rpy="0 0 0"/>
      <geometry><cylinder length="0.0315" radius="0.055"/></geometry>
    </collision>
  </link>

  <joint name="rear_left_joint" type="continuous">
    <parent link="base_link"/><child link="rear_left_link"/>
    <origin xyz="-0.09 0.080 0.023" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="rear_left_link">
    <inertial><mass value="0.0285"/><inertia ixx="8.529e-6" ixy="0" ixz="0" iyy="8.529e-6" iyz="0" izz="1.5518e-5"/></inertial>
    <collision><geometry><cylinder length="0.018" radius="0.033"/></geometry></collision>
  </link>
  <joint name="rear_right_joint" type="continuous">
    <parent link="base_link"/><child link="rear_right_link"/>
    <origin xyz="-0.09 -0.080 0.023" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="rear_right_link">
    <inertial><mass value="0.0285"/><inertia ixx="8.529e-6" ixy="0" ixz="0" iyy="8.529e-6" iyz="0" izz="1.5518e-5"/></inertial>
    <collision><geometry><cylinder length="0.018" radius="0.033"/></geometry></collision>
  </link>
</robot>

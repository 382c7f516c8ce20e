<?xml version="1.0"?>
<!-- A user's car, larger than the shipped one (tests/sim/models_test.cc "AnotherCarsOutlineAndLimits"):
     0.5 m wheelbase, 0.36 m track, 0.08 m x 0.06 m wheels that stick out of the 0.7 x 0.4 m shell
     sideways (0.18 + 0.03 = 0.21 m > 0.2 m), 12 rad/s wheel speed limit (0.96 m/s).
     Shell box inertia, m = 6 kg: m/12 (y^2 + z^2), m/12 (x^2 + z^2), m/12 (x^2 + y^2). -->
<robot name="long_car">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.25" rpy="0 0 0"/><mass value="6"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.265" iyz="0" izz="0.325"/></inertial>
    <visual><origin xyz="0 0 0.25" rpy="0 0 0"/><geometry><box size="0.70 0.40 0.20"/></geometry></visual>
    <collision><origin xyz="0 0 0.25" rpy="0 0 0"/><geometry><box size="0.70 0.40 0.20"/></geometry></collision>
  </link>
  <link name="steer_fl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <link name="steer_fr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="steer_fl" type="revolute">
    <parent link="base_link"/><child link="steer_fl_link"/>
    <origin xyz="0.25 0.18 0.08" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="5.0" velocity="2.0"/>
  </joint>
  <joint name="steer_fr" type="revolute">
    <parent link="base_link"/><child link="steer_fr_link"/>
    <origin xyz="0.25 -0.18 0.08" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="5.0" velocity="2.0"/>
  </joint>
  <!-- Wheels: m = 0.3 kg, Iaxle = m r^2 / 2 = 0.00096, Iradial = m (3 r^2 + w^2) / 12 = 0.00057. -->
  <link name="wheel_fl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.00057" ixy="0" ixz="0" iyy="0.00096" iyz="0" izz="0.00057"/></inertial>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.08" length="0.06"/></geometry></collision>
  </link>
  <link name="wheel_fr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.00057" ixy="0" ixz="0" iyy="0.00096" iyz="0" izz="0.00057"/></inertial>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.08" length="0.06"/></geometry></collision>
  </link>
  <link name="wheel_rl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.00057" ixy="0" ixz="0" iyy="0.00096" iyz="0" izz="0.00057"/></inertial>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.08" length="0.06"/></geometry></collision>
  </link>
  <link name="wheel_rr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.00057" ixy="0" ixz="0" iyy="0.00096" iyz="0" izz="0.00057"/></inertial>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.08" length="0.06"/></geometry></collision>
  </link>
  <joint name="wheel_fl" type="continuous">
    <parent link="steer_fl_link"/><child link="wheel_fl_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="0" velocity="100"/>
  </joint>
  <joint name="wheel_fr" type="continuous">
    <parent link="steer_fr_link"/><child link="wheel_fr_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="0" velocity="100"/>
  </joint>
  <joint name="wheel_rl" type="continuous">
    <parent link="base_link"/><child link="wheel_rl_link"/>
    <origin xyz="-0.25 0.18 0.08" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="2.0" velocity="12"/>
  </joint>
  <joint name="wheel_rr" type="continuous">
    <parent link="base_link"/><child link="wheel_rr_link"/>
    <origin xyz="-0.25 -0.18 0.08" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="2.0" velocity="12"/>
  </joint>
  <link name="lidar_link"/>
  <joint name="lidar_joint" type="fixed">
    <parent link="base_link"/><child link="lidar_link"/><origin xyz="0 0 0.3" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/><child link="imu_link"/><origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
</robot>

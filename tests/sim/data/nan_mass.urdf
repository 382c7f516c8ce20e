<?xml version="1.0"?>
<!-- SwarmNav Ackermann car: the source of truth for the vehicle (models/cars/README.md).
     REP-103 frames: x forward, y left, z up. base_link lies on the ground under the geometric centre
     of the chassis, midway between the axles. Dimensions follow the paper's real cars (0.3 m x 0.2 m).
     `swarmnav urdf2mjcf models/cars/ackermann_car.urdf -o models/cars/ackermann_car.xml` generates the
     MuJoCo model; the link and joint names below are the ones the generator looks for. -->
<robot name="swarmnav_ackermann_car">
  <!-- Chassis shell: 0.30 x 0.20 x 0.10 m, from 0.085 m to 0.185 m above the ground (above the wheels).
       Box inertia, m = 1.5 kg: Ixx = m/12 (0.2^2 + 0.1^2), Iyy = m/12 (0.3^2 + 0.1^2), Izz = m/12 (0.3^2 + 0.2^2). -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <mass value="nan"/>
      <inertia ixx="0.00625" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.01625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><box size="0.30 0.20 0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><box size="0.30 0.20 0.10"/></geometry>
    </collision>
  </link>

  <!-- Steering knuckles: revolute about z, +-0.5 rad, slew rate 3 rad/s, servo torque 1 N m. -->
  <link name="steer_fl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <link name="steer_fr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <joint name="steer_fl" type="revolute">
    <parent link="base_link"/><child link="steer_fl_link"/>
    <origin xyz="0.10 0.085 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1.0" velocity="3.0"/>
  </joint>
  <joint name="steer_fr" type="revolute">
    <parent link="base_link"/><child link="steer_fr_link"/>
    <origin xyz="0.10 -0.085 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="1.0" velocity="3.0"/>
  </joint>

  <!-- Wheels: radius 0.04 m, width 0.03 m, 0.05 kg (cylinder along y: rpy = pi/2 about x).
       Iaxle = m r^2 / 2 = 4e-5; Iradial = m (3 r^2 + w^2) / 12 = 2.375e-5. Wheelbase 0.20 m, track 0.17 m. -->
  <link name="wheel_fl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2.375e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.375e-5"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <link name="wheel_fr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2.375e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.375e-5"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <link name="wheel_rl_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2.375e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.375e-5"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <link name="wheel_rr_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2.375e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.375e-5"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <!-- Front wheels spin freely on the knuckles; the rear wheels are driven (effort = motor torque limit
       [N m], velocity = wheel speed limit [rad/s]; 0.6 m/s / 0.04 m = 15 rad/s fits under 20 rad/s). -->
  <joint name="wheel_fl" type="continuous">
    <parent link="steer_fl_link"/><child link="wheel_fl_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit effort="0" velocity="100"/>
  </joint>
  <joint name="wheel_fr" type="continuous">
    <parent link="steer_fr_link"/><child link="wheel_fr_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit effort="0" velocity="100"/>
  </joint>
  <joint name="wheel_rl" type="continuous">
    <parent link="base_link"/><child link="wheel_rl_link"/>
    <origin xyz="-0.10 0.085 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit effort="0.2" velocity="20"/>
  </joint>
  <joint name="wheel_rr" type="continuous">
    <parent link="base_link"/><child link="wheel_rr_link"/>
    <origin xyz="-0.10 -0.085 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit effort="0.2" velocity="20"/>
  </joint>

  <!-- Sensor frames. The LiDAR scan plane is 0.15 m above the ground: above the wheel tops (0.08 m) and
       through the 0.085-0.185 m chassis shells of the other cars. -->
  <link name="lidar_link"/>
  <joint name="lidar_joint" type="fixed">
    <parent link="base_link"/><child link="lidar_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/><child link="imu_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
  </joint>
</robot>

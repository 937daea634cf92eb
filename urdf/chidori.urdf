<?xml version="1.0"?>
<!-- CHIDORI-like life-sized biped: 1.3 m tall, 67 kg. Two 6-DoF legs (hip yaw, roll, pitch; knee;
     ankle pitch, roll), fixed upper body and arms, 6-axis F/T sensor frames l_ankle_ft/r_ankle_ft
     between ankle and foot, sole frames l_sole/r_sole at the centre of the rubber sole bottom
     (0.22 x 0.13 m), two RGBD cameras on the waist with REP 103 optical frames.
     Zero joint angles: legs straight, soles 0.78 m below base_link. Joint signs: hip/ankle pitch
     positive moves the foot backward, knee positive flexes, hip roll positive moves the foot to +y.
     Documented in docs/simulation.md. -->
<robot name="chidori">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="blue"><color rgba="0.2 0.3 0.7 1"/></material>
  <material name="rubber"><color rgba="0.05 0.05 0.05 1"/></material>
  <!-- Root frame (REP 105 base_link), massless: it coincides with the waist origin. -->
  <link name="base_link">
  </link>
  <joint name="waist_joint" type="fixed">
    <parent link="base_link"/>
    <child link="waist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="waist">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12.4"/>
      <inertia ixx="0.113253333" ixy="0" ixz="0" iyy="0.0702666667" iyz="0" izz="0.143013333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.22 0.3 0.14"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.22 0.3 0.14"/></geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <parent link="waist"/>
    <child link="torso"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <!-- Torso with the protection frames. -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.363333333" ixy="0" ixz="0" iyy="0.274833333" iyz="0" izz="0.296833333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.25 0.34 0.32"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.25 0.34 0.32"/></geometry>
    </collision>
  </link>
  <joint name="neck_joint" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.34" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00533333333" ixy="0" ixz="0" iyy="0.00533333333" iyz="0" izz="0.00853333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.08"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.08"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_joint" type="fixed">
    <parent link="torso"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0.21 0.3" rpy="0 0 0"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0176666667" ixy="0" ixz="0" iyy="0.0176666667" iyz="0" izz="0.00266666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.28"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.28"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow_joint" type="fixed">
    <parent link="l_upper_arm"/>
    <child link="l_lower_arm"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
  </joint>
  <link name="l_lower_arm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0078125" ixy="0" ixz="0" iyy="0.0078125" iyz="0" izz="0.001225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.24"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.24"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_joint" type="fixed">
    <parent link="torso"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.21 0.3" rpy="0 0 0"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0176666667" ixy="0" ixz="0" iyy="0.0176666667" iyz="0" izz="0.00266666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.28"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.28"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow_joint" type="fixed">
    <parent link="r_upper_arm"/>
    <child link="r_lower_arm"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
  </joint>
  <link name="r_lower_arm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0078125" ixy="0" ixz="0" iyy="0.0078125" iyz="0" izz="0.001225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.24"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.24"/></geometry>
    </collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="waist"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- IMU (gyro + accelerometer) frame. -->
  <link name="imu_link">
  </link>
  <joint name="camera_down_joint" type="fixed">
    <parent link="waist"/>
    <child link="camera_down_link"/>
    <origin xyz="0.13 0 0" rpy="0 1.1 0"/>
  </joint>
  <!-- camera_down: x forward, z up (REP 103 body convention). -->
  <link name="camera_down_link">
  </link>
  <joint name="camera_down_optical_joint" type="fixed">
    <parent link="camera_down_link"/>
    <child link="camera_down_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079633 0 -1.57079633"/>
  </joint>
  <!-- z along the optical axis, x right, y down (REP 103 optical). -->
  <link name="camera_down_optical_frame">
  </link>
  <joint name="camera_front_joint" type="fixed">
    <parent link="waist"/>
    <child link="camera_front_link"/>
    <origin xyz="0.13 0 0.05" rpy="0 0.6 0"/>
  </joint>
  <!-- camera_front: x forward, z up (REP 103 body convention). -->
  <link name="camera_front_link">
  </link>
  <joint name="camera_front_optical_joint" type="fixed">
    <parent link="camera_front_link"/>
    <child link="camera_front_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079633 0 -1.57079633"/>
  </joint>
  <!-- z along the optical axis, x right, y down (REP 103 optical). -->
  <link name="camera_front_optical_frame">
  </link>
  <!-- left leg -->
  <joint name="l_hip_yaw_joint" type="revolute">
    <parent link="waist"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="150" velocity="6"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000741666667" ixy="0" ixz="0" iyy="0.00104166667" iyz="0" izz="0.00136666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_roll_joint" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.75" effort="300" velocity="6"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021875" ixy="0" ixz="0" iyy="0.0021875" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch_joint" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="300" velocity="6"/>
  </joint>
  <link name="l_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0382875" ixy="0" ixz="0" iyy="0.0382875" iyz="0" izz="0.009075"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.11 0.11 0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.11 0.11 0.26"/></geometry>
    </collision>
  </link>
  <joint name="l_knee_joint" type="revolute">
    <parent link="l_thigh_link"/>
    <child link="l_shank_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.5" effort="400" velocity="6"/>
  </joint>
  <link name="l_shank_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.26"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch_joint" type="revolute">
    <parent link="l_shank_link"/>
    <child link="l_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1" effort="300" velocity="6"/>
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000466666667" ixy="0" ixz="0" iyy="0.000466666667" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.07"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll_joint" type="revolute">
    <parent link="l_ankle_pitch_link"/>
    <child link="l_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="200" velocity="6"/>
  </joint>
  <link name="l_ankle_roll_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_ft_joint" type="fixed">
    <parent link="l_ankle_roll_link"/>
    <child link="l_ankle_ft"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <!-- 6-axis force/torque sensor frame; readings are the wrench the foot exerts on the leg. -->
  <link name="l_ankle_ft">
  </link>
  <joint name="l_foot_joint" type="fixed">
    <parent link="l_ankle_ft"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- Foot plate with the rubber sole (below the F/T sensor). -->
  <link name="l_foot">
    <inertial>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00178" ixy="0" ixz="0" iyy="0.00493" iyz="0" izz="0.00653"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0.02 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- Centre of the sole's bottom surface, z up. -->
  <link name="l_sole">
  </link>
  <!-- right leg -->
  <joint name="r_hip_yaw_joint" type="revolute">
    <parent link="waist"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="150" velocity="6"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000741666667" ixy="0" ixz="0" iyy="0.00104166667" iyz="0" izz="0.00136666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_roll_joint" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.75" upper="0.35" effort="300" velocity="6"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0021875" ixy="0" ixz="0" iyy="0.0021875" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch_joint" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="300" velocity="6"/>
  </joint>
  <link name="r_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.0382875" ixy="0" ixz="0" iyy="0.0382875" iyz="0" izz="0.009075"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.11 0.11 0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.11 0.11 0.26"/></geometry>
    </collision>
  </link>
  <joint name="r_knee_joint" type="revolute">
    <parent link="r_thigh_link"/>
    <child link="r_shank_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.5" effort="400" velocity="6"/>
  </joint>
  <link name="r_shank_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.26"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch_joint" type="revolute">
    <parent link="r_shank_link"/>
    <child link="r_ankle_pitch_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1" effort="300" velocity="6"/>
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000466666667" ixy="0" ixz="0" iyy="0.000466666667" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.07"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll_joint" type="revolute">
    <parent link="r_ankle_pitch_link"/>
    <child link="r_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="200" velocity="6"/>
  </joint>
  <link name="r_ankle_roll_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_ft_joint" type="fixed">
    <parent link="r_ankle_roll_link"/>
    <child link="r_ankle_ft"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>
  <!-- 6-axis force/torque sensor frame; readings are the wrench the foot exerts on the leg. -->
  <link name="r_ankle_ft">
  </link>
  <joint name="r_foot_joint" type="fixed">
    <parent link="r_ankle_ft"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- Foot plate with the rubber sole (below the F/T sensor). -->
  <link name="r_foot">
    <inertial>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00178" ixy="0" ixz="0" iyy="0.00493" iyz="0" izz="0.00653"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.22 0.13 0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_sole"/>
    <origin xyz="0.02 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- Centre of the sole's bottom surface, z up. -->
  <link name="r_sole">
  </link>
</robot>

# The simulated CHIDORI's hardware that the URDF (urdf/chidori.urdf) does not say: sole contact,
# compliance, force sensors, camera mounts, start posture. Read by chidori_sim (sim::loadRobotConfig).
# Every key is optional; the value shown is the default. Units in brackets.

root_link: base_link            # URDF root (REP 105 base_link, at the waist)
waist_link: waist               # link whose height/tilt decide a fall
imu_frame: imu_link             # IMU (gyro + accelerometer) frame, on the waist

sole:
  length: 0.22                  # rubber sole along its x axis [m]
  width: 0.13                   # rubber sole along its y axis [m]
  grid_x: 3                     # contact points along x, corners included [-]
  grid_y: 3                     # contact points along y [-]; 3 x 3 = 9 points per sole
  point_radius: 0.004           # radius of each contact sphere [m]
  rubber_stiffness: 3.0e5       # whole-sole rubber stiffness, in series with every foothold [N/m]
  rubber_damping: 4.0e3         # whole-sole rubber damping [N s/m]

# Lumped compliance of leg joints and drive train: a vertical spring-damper below each F/T sensor,
# invisible to the joint encoders. With the rubber it makes k_robot = 1/(1/3.0e5 + 1/3.834e4)
# = 3.40e4 N/m, so that metal frame / board / sponge of true stiffness 1.36e5 / 2.41e4 / 1.375e4 N/m
# measure Table III's 2.72e4 / 1.41e4 / 9.79e3 N/m.
leg_compliance:
  enabled: true
  stiffness: 3.834e4            # [N/m]
  damping: 1.5e3                # [N s/m]

# 6-axis F/T sensors: the wrench the foot (below `joint`) exerts on the leg, in `frame`, about its
# origin, offset-calibrated (the foot's own weight removed). Standing gives +Fz.
force_sensors:
  - {name: lfsensor, joint: l_foot_joint, frame: l_ankle_ft, sole_frame: l_sole}
  - {name: rfsensor, joint: r_foot_joint, frame: r_ankle_ft, sole_frame: r_sole}

# RGBD cameras at URDF optical frames (REP 103). Resolution, rate and noise: config/chidori_sim.yaml.
cameras:
  - {name: camera_down, frame: camera_down_optical_frame}
  - {name: camera_front, frame: camera_front_optical_frame}

# Joint angles at start [rad]; joints not listed start at 0. Knees bent, soles flat.
initial_posture:
  l_hip_pitch_joint: -0.3
  l_knee_joint: 0.6
  l_ankle_pitch_joint: -0.3
  r_hip_pitch_joint: -0.3
  r_knee_joint: 0.6
  r_ankle_pitch_joint: -0.3

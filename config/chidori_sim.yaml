# ODE simulation parameters of chidori_sim (sim::loadSimConfig). Every key is optional; the value
# shown is the default. Units in brackets. The world itself comes from config/worlds/*.yaml.

time_step: 0.001                # physics step [s] (1 kHz); contact ERP/CFM are recomputed from it
solver: quickstep               # quickstep (iterative, O(rows x iterations)) or world (dWorldStep, direct)
iterations: 20                  # quickstep iterations [-]; standing accuracy and walking (with landing feedback) hold from 15 (docs/simulation.md)
over_relaxation: 1.3            # quickstep SOR factor w (dWorldSetQuickStepW) [-]; more makes standing F/T worse
contact_surface_layer: 0.0      # penetration left uncorrected [m]; the soft contacts need none
contact_reduction: true         # a sole flat on one face is carried by its grid corners only (same force and CoP)
gravity: 9.80665                # [m/s^2]
joint_erp: 0.2                  # error reduction of the robot's joints [-]
joint_cfm: 1.0e-9               # constraint force mixing of the robot's joints (rigid) [-]
servo_gain: 300.0               # position servo: commanded joint velocity = gain * error [1/s]
ball_joints: true               # hip yaw+roll+pitch (perpendicular axes through one point) as one ODE ball
                                # joint with a 3-axis motor (both hips: 12 constraint rows and 2 bodies fewer)
stiction_time: 0.02             # a touching sole point is pulled back to where it touched down within this
                                # time [s] (rubber does not creep; quickstep's unconverged friction would,
                                # ~1 mm per step at 20 iterations); 0 = off
stiction_slip: 0.005            # a sole point farther than this from its touch-down point has slipped and
                                # is re-anchored where it is [m]
universal_joints: true          # the ankles' pitch+roll (axes meet at right angles) as one ODE universal
                                # joint each (and the hips' roll+pitch when ball_joints is off)
start_clearance: 0.0005         # soles start this far above the floor [m]
fall_waist_height: 0.45         # fallen when the waist is lower than this above the floor [m]
fall_tilt: 0.7854               # fallen when the waist tilts more than this [rad]
gyro_noise: 0.001               # IMU angular velocity noise, standard deviation [rad/s]
accel_noise: 0.01               # IMU acceleration noise, standard deviation [m/s^2]
force_noise: 0.0                # F/T force noise, standard deviation [N]
seed: 1                         # seed of every noise source; same scenario + seed = same run
cameras_enabled: true           # render the RGBD cameras at their rates
camera_latency: 0.08            # [s] frame captured at t appears at t + latency, rendered on a worker thread
                                # meanwhile (capped one step under the period); 0: rendered inside the step

# Per camera (by name, see config/chidori_robot.yaml): resolution, field of view, rate, noise.
cameras:
  camera_down:
    width: 320                  # [px]
    height: 256                 # [px]
    horizontal_fov: 1.0472      # [rad] (60 deg, like an Astra)
    rate: 10.0                  # frames per simulated second [Hz]
    min_range: 0.2              # nearer returns are NaN [m]
    max_range: 8.0              # farther returns are NaN [m]
    depth_noise: 0.0015         # depth noise std at 1 m, grows with z^2 [m]
    rgb_noise: 0.02             # colour noise std [0, 1]
  camera_front:
    width: 320
    height: 256
    horizontal_fov: 1.0472
    rate: 10.0
    min_range: 0.2
    max_range: 8.0
    depth_noise: 0.0015
    rgb_noise: 0.02

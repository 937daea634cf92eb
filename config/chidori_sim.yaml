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
body_contacts: true             # whole-body contact: every link's URDF collision primitives touch the world's
                                # objects (the soles keep their point grid); false: only the soles touch anything
self_collision: true            # ... and the two legs touch each other
body_contact_stiffness: 1.0e5   # a link's cover, in series with the material's stiffness, per primitive pair [N/m]
body_contact_damping: 1.0e3     # [N s/m]
body_contact_friction: 0.5      # a link cover's friction coefficient (the lower of it and the material's) [-]
foot_clearance: 0.01            # the foot plate's collision box starts this far above the sole plane, clear of
                                # the sole points under load; it ignores what its own sole points touch [m]
start_clearance: 0.0005         # soles start this far above the floor [m]
fall_waist_height: 0.45         # fallen when the waist is lower than this above the floor [m]
fall_tilt: 0.7854               # fallen when the waist tilts more than this [rad]
gyro_noise: 0.001               # IMU angular velocity noise, standard deviation [rad/s]
accel_noise: 0.01               # IMU acceleration noise, standard deviation [m/s^2]
gyro_bias: 0.002                # standard deviation of each run's constant gyro offset, per axis [rad/s]
accel_bias: 0.02                # standard deviation of each run's constant accelerometer offset, per axis [m/s^2]
force_noise: 0.15               # F/T force noise, standard deviation per axis [N]; an ATI Axia80 (SI-500-20,
                                # Fz range 900 N) calls unloaded jumps beyond 0.05 % of full scale abnormal: 0.45 N
                                # as a bound on the noise's peaks, a third of it as its standard deviation
torque_noise: 0.0033            # F/T torque noise, standard deviation per axis [N m] (a third of 0.05 % of 20 N m)
force_bias: 0.5                 # standard deviation of each F/T sensor's constant force offset per axis, per run
                                # (what is left of the offset calibration; assumed: about the 0.45 N unloaded-noise
                                # bound above) [N]; drawn from a stream of its own (the run's other noise unchanged)
torque_bias: 0.02               # the same for the torques [N m] (0.1 % of the 20 N m range, assumed)
force_dropout_sensor: ""        # fault injection: this F/T sensor (lfsensor, rfsensor; "" = none) stops streaming
force_dropout_start: 0.0        # ... from this simulated time [s]
force_dropout_duration: 0.0     # ... for this long (its reading holds and the driver publishes nothing) [s]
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
    depth_noise: 0.0015         # depth noise std at 1 m, grows with z^2 [m] (Orbbec Astra, the paper's camera:
                                # +-1-3 mm at 1 m)
    depth_max_incidence: 1.3963 # no depth where the ray meets the surface more obliquely than this (80 deg; the
                                # projected pattern smears beyond recognition); 0 = off [rad]
    depth_baseline: 0.075       # structured-light projector this far along +x of the optical frame (a Kinect v1's
                                # 7.5 cm, Khoshelham & Elberink 2012; the Astra is built alike): no depth in its
                                # shadow beside a nearer edge; 0 = off [m]
    depth_edge_jump: 0.05       # no depth on both pixels of a jump beyond this fraction of the nearer depth (an
                                # object's outline, where the correlation window straddles two depths; the 5 % is
                                # assumed); 0 = off [-]
    rgb_noise: 0.02             # colour noise std [0, 1]
  camera_front:
    width: 320
    height: 256
    horizontal_fov: 1.0472
    rate: 10.0
    min_range: 0.2
    max_range: 8.0
    depth_noise: 0.0015
    depth_max_incidence: 1.3963
    depth_baseline: 0.075
    depth_edge_jump: 0.05
    rgb_noise: 0.02

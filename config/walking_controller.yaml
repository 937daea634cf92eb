# Walking and stance controller of the chidori_sim driver (core library `control`). Units in brackets.
# Every key is optional (the default is the value shown); unknown keys are an error.

# Controller tick [s]. The driver runs the preview controller at its own 1 kHz tick, so no
# interpolation is needed (preview horizon 1600 samples, a few microseconds per tick). 0.005 is the
# library default for offline use.
control_period: 0.001

# Position of the robot's centre of gravity in the waist frame [m]; the waist is placed so that this
# point follows the COG trajectory. urdf/chidori.urdf with straight legs: 0.02 m below the waist origin.
cog_in_waist: [0.0, 0.0, -0.02]

# ZMP preview control on the cart-table model (Kajita et al. 2003); Q, R and horizon as hrpsys-base.
preview:
  cog_height: 0.70        # z_c, COG height above the ground [m]; with urdf/chidori.urdf (straight-leg waist
                          # height 0.78 m) 0.70 keeps 0.10 m steps up and down and turning inside the legs'
                          # reach and joint limits (test_control_walking_ik); long steps lower it (gait
                          # reach_drop_*). 0.66 everywhere bends the knee on a 0.10 m block too far (falls)
  gravity: 9.80665        # g [m/s^2]
  preview_time: 1.6       # preview horizon [s]
  zmp_weight: 1.0         # Q, weight of the ZMP tracking error [-]
  input_weight: 1.0e-6    # R, weight of the jerk increment [-]

# Footstep timing and swing (per-goal overrides: ExecuteFootsteps step_time, double_support_ratio,
# swing_height).
gait:
  step_time: 1.0                    # one step = double support + single support [s]
  double_support_ratio: 0.2         # fraction of step_time in double support; the ZMP moves linearly [-]
  swing_height: 0.05                # swing apex above the higher of the two footholds [m]
  swing_horizontal_delay: 0.15      # fraction of the swing at each end that moves only vertically [-]
  start_hold_time: 1.2              # ZMP held between the feet before the first shift [s]: the controller
                                    # starts at rest and needs to see a change ~1.2 s ahead to avoid a jerk
  initial_double_support_time: 0.8  # ZMP from between the feet onto the first support foot [s]
  final_double_support_time: 0.8    # ZMP from the last support foot back to between the feet [s]
  settle_time: 1.6                  # final hold while the COG settles (the walk ends after it) [s]
  # Timing adaptation: a large step gets more time than step_time (each footstep's own step_time
  # too), so that its swing sole travels at most max_swing_speed and turns at most max_swing_yaw_rate
  # on average over the swing. 0 switches either off. Before the CoP stabiliser and the gyro heading,
  # the planner's 20 flat-ground plans of the goal grid fell in 3 goals at 0.75 m/s and 0.8 rad/s;
  # with them, 0.75 m/s walks the planned walks of planned_walks_check (seeds 1-3, every landing
  # within 14.1 mm) and 10 strides of 0.30 m at 0.255 m/s (walking_bench; see docs/control.md).
  max_swing_speed: 0.75             # [m/s]: 1.0 s per 0.30 m stride (0.60 m sole travel): 0.30 m/s
  max_swing_yaw_rate: 0.6           # [rad/s]: 1.45 s for a 40 deg zigzag swing (alternating 20 deg turns)
  # Reach: where the soles (a double support's two, a single support's support sole and swing
  # target) are further apart horizontally than reach_drop_start, the COG is lowered by
  # reach_drop_gain per metre beyond it. At a constant 0.70 m the envelope's corner (0.30 m ahead,
  # 0.28 m beside: 0.41 m apart) is out of the swing leg's reach at touch-down (leg IK fails, fall at
  # step 2); 0.66 m reaches it.
  reach_drop_start: 0.36            # [m]: a 0.30 m stride at the nominal 0.20 m separation keeps 0.70 m
  reach_drop_gain: 0.8              # [-]: 0.04 m lower at 0.41 m apart
  # How far a footstep may be from the other foot is the step envelope's (config/chidori_footsteps.yaml
  # limits, the planner's too), checked by the controller host before the robot moves.

# Quasi-static stance mode (foothold ascertainment): COG and swing sole move toward their targets at
# bounded speed (StanceCommand's bounds override these when > 0).
stance:
  max_linear_velocity: 0.05     # default COG and sole speed bound [m/s]
  max_angular_velocity: 0.25    # default sole rotation speed bound [rad/s]
  position_tolerance: 1.0e-4    # "converged" when within this of the targets [m]
  orientation_tolerance: 1.0e-3 # and this [rad]
  max_cog_distance: 0.5         # reject a COG target farther (horizontally) from the support [m]
  max_sole_distance: 0.6        # reject a swing sole target farther from the support sole [m]

# Measured ZMP and support polygon from the feet's force/torque sensors.
balance:
  contact_force_threshold: 50.0  # a foot is in contact above this normal force [N] (hrpsys Stabilizer)

# Feed-forward of the legs' own compliance: each sole is commanded further down its z axis by
# leg_compliance times its planned load (robot_weight split by the support phase and, in double
# support, by where the reference ZMP / the COG lies between the soles), so a loaded leg keeps its
# length. Without it CHIDORI rolls toward the loaded foot as it shifts its weight (the sag under the
# full weight is ~2 cm) and falls sideways before the first swing. The measured force is not used:
# extending a leg by its own measured load is a loop of gain one (the robot hops).
# urdf/chidori.urdf with config/chidori_robot.yaml: 1 / (1/k_rubber + 1/k_leg) = 1 / 3.4e4 N/m.
compliance:
  # leg_compliance (sole sag per newton [m/N]) and robot_weight (M g [N]) are the robot's own: the
  # controller host sets them from the robot description (config/chidori_robot.yaml: rubber and leg
  # stiffness in series, 2.94e-5 m/N; urdf/chidori.urdf: 67 kg).
  filter_time: 0.02         # time constant of the low-pass on the planned load [s]
  # A loaded sole tilts on its rubber (rotational stiffness ~840 N m/rad, barely above m g z_c =
  # 460 N m/rad, so the body rocks slowly and far on it: every ZMP offset becomes a lean twice as
  # large). Ankle stabiliser: each loaded sole is turned by gain * lean + damping * lean rate of the
  # waist (IMU orientation and gyro), which stiffens and damps that rocking. Tuned with
  # test_walking_flat (quickstep 50 iterations, before the landing feedback): 0/0 falls in the 4th step, 1.0/0.05 lands within
  # ~6 mm, 1.0/0.1 ~15 mm, 1.5/0.2 and more damping rock and fall.
  # Retuned on the state estimate with sole stiction (the envelope's extreme steps at 1.0 s per step,
  # 12 steps each): 1.0 / 0.05 falls after 6-9 steps of 0.25 m; 1.5 / 0.1 walks 0.30 m strides but
  # slips stepping down 0.10 m; 1.5 / 0.075 does both (0.30 m: 13.9 mm, 0.10 m block: 10.5 mm);
  # 1.25 / 0.075, 2.0 / 0.05 and 1.5 / 0.1 with a 0.03 s filter fall at 0.30 m.
  sole_tilt_gain: 1.5       # ankle turn per radian of waist lean [-]; 0 switches it off
  sole_tilt_damping: 0.075  # ankle turn per rad/s of waist lean rate (gyro) [s]
  tilt_filter_time: 0.01    # low-pass on the commanded ankle turn [s]

# Landing feedback: the swing leg's IK starts from the real waist (measured stance sole and stance
# joints; its x, y and yaw against the plan), so the swing sole reaches its world target although
# the loaded stance leg gives a little (servo give, rubber). A swing leg's correction follows the
# live one with ramp_time, a support leg's returns to none with decay_time: no reference jumps.
landing_feedback:
  enabled: true
  ramp_time: 0.05           # [s]
  decay_time: 0.3           # [s]
  max_offset: 0.05          # a larger live correction (a slip, a fall) is ignored [m]

# DCM feedback on the centre of pressure while one sole bears the robot (walking only; the stance
# mode's balancer has its own ZMP control): the measured COM's DCM error against the plan moves the
# desired CoP, p_d = p_ref + dcm_gain (xi - xi_ref), and the sole turns at cop_gain times its CoP
# error until its CoP is there. Needed on soft footholds: the Fig. 9 metal frame under the whole
# sole tilts at ~130 N m/rad in roll, below m g z_c = 460, and the robot fell off it in single
# support with the lean stabiliser alone. Chosen with the planned walks (scripts/soak --planned):
# dcm_gain 1.5 and 2 walk Fig. 6 and Fig. 9 end to end (4-15 mm), 0 falls on the metal frame.
cop_stabilizer:
  dcm_gain: 2.0             # K of p_d = p_ref + K (xi - xi_ref) [-]; 0: off, else > 1
  cop_gain: 30.0            # sole tilt rate per metre of CoP error [rad/(s m)]
  return_time: 1.0          # a loaded sole's tilt returns to none with this time constant [s]
  release_time: 0.1         # the same once the sole bears no load (before it swings) [s]
  max_tilt: 0.25            # [rad]
  cop_margin: 0.015         # the desired CoP stays this far inside the sole's edges [m]
  velocity_filter_time: 0.02  # low-pass on the measured COM velocity [s]

# Leg inverse kinematics (analytic start, damped least-squares refinement).
ik:
  position_tolerance: 1.0e-6     # accepted position residual [m]; beyond it a pose is "unreachable"
  orientation_tolerance: 1.0e-6  # accepted orientation residual [rad]
  max_iterations: 100            # refinement iterations [-]

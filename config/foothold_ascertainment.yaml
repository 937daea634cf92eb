# Foothold ascertainment (paper section III): the 7-stage motion generator of node
# `foothold_ascertainment` and the robot-side balancer the controller host runs (core library
# `control`, docs/ascertainment.md). Units in brackets; every key is optional (the default is the
# value shown); unknown keys and values that break a rule (Eq. 4 included) are errors.

# Balance method of paper section III-B: position_and_force (3: reference position with reference
# force update, the paper's choice), position_only (1) or force_only (2). A goal may override it.
method: position_and_force

# The seven stages (Fig. 3) and their timing (Fig. 4).
motion:
  cog_speed: 0.05           # COG speed bound in stages 1 and 7 [m/s]
  swing_speed: 0.05         # swing sole speed bound in the air (stages 2 and 7) [m/s]
  lift_height: 0.05         # swing sole clearance above the higher of its start and the target [m]
  approach_height: 0.01     # stepping on starts this far above the target's surface [m]
  settle_time: 0.5          # pause after the COG shift, the lift and the return [s]
  step_on_time: 5.0         # stage 3, from approach_height to stepping_amount below the surface [s] (paper: 5)
  wait_time: 5.0            # F_z and P_z converge [s] (paper: 5)
  check_time: 5.0           # the check window: F_z^m and P_z^m are its means [s] (paper: 5)
  step_off_time: 5.0        # stepping off; f_ref goes linearly to 0 over it, without K [s] (paper: 5)
  stepping_amount: 0.012    # reference position: the sole is commanded this far below the surface [m]; also
                            # the stepping-amount guard's reference
  force_only_extra: 0.02    # force_only: the sole may be commanded this much further down [m]
  envelope_tolerance: 0.01  # slack of the reach check against config/chidori_footsteps.yaml's envelope [m]

# Robot-side balancer (ForceBalancer in the controller host), hrpsys-base ReferenceForceUpdater defaults.
balancer:
  gain: 0.02                  # K of Eq. 2 per update [-]
  update_rate: 50.0           # Eq. 2 updates per second [Hz]
  blend_time: 0.5             # f_ref is blended in over this after stepping on starts [s]
  max_force: 100.0            # f_ref^max (Eq. 3); stepping on stops when F_z reaches it [N]
  contact_threshold: 20.0     # F_z^th of Eq. 5: contact above it [N]; below ~15 N the touch-down chatters
  force_only_reference: 150.0 # f_ref of the force_only method [N]
  stepping_tolerance: 0.002   # stepping on aborts when the actual amount departs from the reference by more [m]
  force_filter_time: 0.05     # the stop and collapse checks use F_z low-passed with this time constant [s]
  collapse_ratio: 0.5         # the foothold gave way when F_z falls below this share of its peak [-]
  collapse_min_peak: 40.0     # ... once the peak exceeded this [N]
  sensor_timeout: 0.02        # no fresh F/T sample of the pressing foot for this long aborts [s]
  abort_time: 0.5             # on an abort f_ref goes linearly to 0 (COG back) over this [s]
  mass: 67.0                  # M of Eq. 1 and 3 [kg]; the controller host uses its robot description's
  gravity: 9.80665            # g [m/s^2]

# Reference ZMP limit (Eq. 3-4), per stepping direction, measured from the support sole's origin
# along the line to the target: Eq. 4 requires  |f_ref^max x_s^max / (M g)| - rear_margin < limit < front_margin.
# CHIDORI's sole is 0.22 x 0.13 m (0.11 m / 0.065 m from its centre to the edges).
zmp_limit:
  forward:  {front_margin: 0.09,  rear_margin: 0.09,  limit: 0.04, max_stride: 0.30}   # [m]
  backward: {front_margin: 0.09,  rear_margin: 0.09,  limit: 0.04, max_stride: 0.15}   # [m]
  sideways: {front_margin: 0.045, rear_margin: 0.045, limit: 0.03, max_stride: 0.32}   # [m]

# Eq. 5 estimator (safety library; F_th is balancer.contact_threshold).
estimator:
  max_force_std: 8.0          # largest standard deviation of F_z in the check window [N]; a sole pressing only its
                              # front row on the stiff metal frame chatters at ~26 Hz with 5.3 N around its mean
  max_force_drift: 5.0        # largest |slope of F_z| x window length [N]
  max_position_drift: 0.0005  # largest |slope of P_z| x window length [m]
  crossing_force_band: 15.0   # half width of the F_z band fitted at the F_th crossings [N], < F_th (a wider band
                              # averages the touch-down chatter: metal frame spread 2.6 % -> 1.3 % over 8 seeds)
  min_delta_position: 0.0001  # dP_z at or below this is no displacement [m]

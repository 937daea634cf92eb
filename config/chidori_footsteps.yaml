# CHIDORI's footstep model: sole size, kinematic step limits and the successor set of the footstep
# planner. Read by the planner core (loadFootstepModel) and by the footstep_planner node (parameter
# ~robot_model_file); its `limits` are the one step envelope, which the controller host checks every
# footstep against too (robot::loadStepEnvelope; chidori_sim's ~footstep_model). Step offsets are the swing foot's pose in the stance foot's frame, mirrored
# per leg: dx forward, lateral = centre separation away from the stance foot, turn = outward yaw.

sole:
  length: 0.22        # contact rectangle along the sole's x [m]
  width: 0.13         # across [m]

nominal_separation: 0.20   # foot centre separation of a standing stance; the goal stance uses it [m]

limits:
  max_forward: 0.30        # [m]
  max_backward: 0.15       # [m]
  min_lateral: 0.16        # centre separation; > 0 means the feet never cross [m]
  max_lateral: 0.32        # [m]
  max_turn_out_deg: 20     # [deg]
  max_turn_in_deg: 20      # [deg]
  max_step_up: 0.10        # [m]
  max_step_down: 0.10      # [m]
  min_sole_gap: 0.01       # the two sole rectangles keep at least this distance [m]
  # Combined limit: a step up or down by more than height_change_threshold strides at most
  # max_stride_with_height forward or back. Walked in simulation: 0.10 m up and down with 0.25 m
  # strides (test_walking_block; a 0.22 m sole needs about 0.24 m to get onto a block at all); a
  # 0.29 m stride onto a 0.04 m step leaves the rear leg out of reach (leg IK fails, the robot falls).
  max_stride_with_height: 0.25   # [m]
  height_change_threshold: 0.02  # [m]

# The successor set is the grid dx x lateral x turn_deg; combinations outside the limits above
# (e.g. an inward turn that would make the soles touch) are dropped when the file is read.
# 9 x 4 x 5 = 180 nominal steps; fewer plan faster, more give smoother plans.
successors:
  dx: [-0.15, -0.05, 0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]   # [m]
  lateral: [0.16, 0.20, 0.24, 0.28]                              # [m]
  turn_deg: [-20, -10, 0, 10, 20]                                # [deg]

# Swing clearance: a step is walked only if its swing sole clears the terrain along the straight
# path from its start to its target (the swept sole) by `clearance` with an apex at most `max_apex`
# above the higher of the two footholds; each planned footstep carries the apex it needs
# (Footstep.swing_height), at least `min_apex`.
swing:
  max_apex: 0.15      # highest swing apex the walking controller can do [m]
  min_apex: 0.05      # apex when nothing is in the way: the walking controller's default swing_height [m]
  clearance: 0.03     # margin above the terrain along the swing corridor [m]

# Flat floor: the robot starts at the origin and walks 2 m straight ahead.
# Schema: docs/scenario_format.md. Units SI, angles in radians, poses in the `map` frame.
name: flat
description: "Flat rigid floor; goal 2 m straight ahead of the start."
frame_id: map

floor:
  material: floor
  height: 0.0
  size: [6.0, 4.0]      # x from -2 to 4 m, y from -2 to 2 m
  center: [1.0, 0.0]

# True stiffness (whole sole) is chosen so that the robot's own measurement, a series value
# 1/k_meas = 1/k_true + 1/k_robot with k_robot ~ 3.4e4 N/m (sole rubber + leg servos), lands on
# the paper's Table III (whole contact):
#   metal_frame: k_true = 1/(1/2.72e4 - 1/3.4e4) = 1.36e5   -> k_meas = 1/(1/1.36e5 + 1/3.4e4) = 2.72e4 N/m
#   board:       k_true = 1/(1/1.41e4 - 1/3.4e4) = 2.41e4   -> k_meas = 1.41e4 N/m
#   sponge:      k_true = 1/(1/9.79e3 - 1/3.4e4) = 1.375e4  -> k_meas = 9.79e3 N/m
#   floor, debris: k_true = 1.0e7 (rigid)                   -> k_meas = 3.39e4 N/m (the robot's own)
# label_id, stiffness and appearance of a material are the same in every shipped world.
materials:
  floor:
    label_id: 0
    stiffness: 1.0e7
    damping: 2.0e4
    friction: 0.8
    appearance: {color: [0.78, 0.78, 0.75], texture: checker, texture_scale: 0.3, texture_contrast: 0.08}

objects: []

robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 2.0, y: 0.0, yaw: 0.0}

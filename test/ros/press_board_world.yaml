# rostest world of foothold_ascertainment (test/ros/foothold_ascertainment.test): the board of
# config/worlds/table3_bench.yaml as one block under the right sole's target, 0.28 m ahead.
# Schema: docs/scenario_format.md. Units SI, angles in radians, poses in the `map` frame.
#
# Layout (x forward, y left): the robot starts at (0, 0) facing +x with its feet at y = +-0.1; the
# block's rear edge is 2 cm ahead of the right foot's toes. Expected (whole contact): k = 1.41e4 N/m.
name: press_board
description: "rostest of foothold_ascertainment: one board block under the right sole's target (0.28, -0.1)."
frame_id: map

floor:
  material: floor
  height: 0.0
  size: [3.0, 3.0]      # x from -1.2 to 1.8 m, y from -1.5 to 1.5 m
  center: [0.3, 0.0]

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
  metal_frame:
    label_id: 1
    stiffness: 1.36e5
    damping: 3.0e3
    friction: 0.5
    appearance: {color: [0.55, 0.56, 0.58], texture: stripes, texture_scale: 0.025, texture_contrast: 0.4}
  board:
    label_id: 2
    stiffness: 2.41e4
    damping: 1.5e3
    friction: 0.6
    appearance: {color: [0.62, 0.45, 0.28], texture: noise, texture_scale: 0.01, texture_contrast: 0.15}
  sponge:
    label_id: 3
    stiffness: 1.375e4
    damping: 8.0e2
    friction: 1.0
    appearance: {color: [0.95, 0.82, 0.12], texture: dots, texture_scale: 0.008, texture_contrast: 0.25}

objects:
  - name: board_block
    shape: box
    size: [0.30, 0.26, 0.03]
    pose: {position: [0.28, -0.1, 0.015], rpy: [0.0, 0.0, 0.0]}
    material: board
    fixed: true

robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}

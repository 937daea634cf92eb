# rostest world of chidori_sim's body_contacts topic (test/ros/chidori_sim.test): the flat floor and
# a fixed box whose rear face is 1 cm into the standing robot's left shin at mid-shin height.
# Schema: docs/scenario_format.md. Units SI, angles in radians, poses in the `map` frame.
name: shin_box
description: "rostest of body_contacts: a box against the left shin of the standing robot."
frame_id: map

floor:
  material: floor
  height: 0.0
  size: [6.0, 4.0]
  center: [1.0, 0.0]

materials:
  floor:
    label_id: 0
    stiffness: 1.0e7
    damping: 2.0e4
    friction: 0.8
    appearance: {color: [0.78, 0.78, 0.75], texture: checker, texture_scale: 0.3, texture_contrast: 0.08}

# The left shank's front face is at x = 0.076 m at mid-shin (z = 0.244 m, y = 0.1 m) in the start posture.
objects:
  - name: shin_box
    shape: box
    size: [0.10, 0.10, 0.10]
    pose: {position: [0.116, 0.1, 0.244], rpy: [0.0, 0.0, 0.0]}
    material: floor
    fixed: true

robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}

# Paper Fig. 6: two footholds across an unsteppable debris band.
# Schema: docs/scenario_format.md. Units SI, angles in radians, poses in the `map` frame.
#
# Layout (x forward, y left), start (0, 0) and goal (2.5, 0):
#   - debris band x in [0.95, 1.55] m across the whole floor width (y in [-1.5, 1.5]): ~90 small
#     boxes (6-10 cm footprint, tops 10-30 cm above the floor, tilted up to 29 deg, one per 10 cm
#     cell; laid out once with a fixed pseudo-random seed and written out below) leave no patch of
#     floor where a ~0.22 m x 0.13 m sole fits, and their tops are too small and too steep to stand on.
#     Pieces within 7 cm of a foothold are at most 15 cm tall, and none comes closer than 3 cm.
#   - the band can be crossed only over one of two footholds, each spanning its whole depth (0.6 m:
#     2-3 steps of at most ~0.30 m), each flush with the band's edges so that the last floor step and
#     the first foothold step are <= 0.30 m apart:
#       yellow `sponge`,      0.60 x 0.80 m, y in [-0.60, 0.20]: on the straight line start-goal
#                             (feet at y = +-0.1 fit), the easier crossing, high safety cost;
#       gray   `metal_frame`, 0.60 x 0.42 m, y in [ 0.44, 0.86]: a detour of ~0.65 m sideways, low cost.
#     The debris strip between them (y in [0.20, 0.44]) is 0.24 m wide: a stance with one foot on
#     each foothold would need the feet >= 0.33 m apart.
#   - without safety cost (w_s = 0) a planner takes yellow (~10-12 steps); with safety cost it takes
#     gray (~12-13 steps), as in Fig. 6 (12 steps both).
name: fig6
description: "Paper Fig. 6: cross a debris band on the yellow sponge (straight, unsafe) or the gray metal frame (detour, safe)."
frame_id: map

floor:
  material: floor
  height: 0.0
  size: [4.5, 3.0]      # x from -1.0 to 3.5 m, y from -1.5 to 1.5 m; off the floor there is nothing
  center: [1.25, 0.0]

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
  sponge:
    label_id: 3
    stiffness: 1.375e4
    damping: 8.0e2
    friction: 1.0
    appearance: {color: [0.95, 0.82, 0.12], texture: dots, texture_scale: 0.008, texture_contrast: 0.25}
  debris:
    label_id: 4
    stiffness: 1.0e7
    damping: 2.0e4
    friction: 0.6
    appearance: {color: [0.45, 0.33, 0.28], texture: noise, texture_scale: 0.05, texture_contrast: 0.45}

objects:
  # Footholds: fixed boxes a few cm tall, centre z = half their height.
  - {name: yellow_foothold, size: [0.60, 0.80, 0.05], material: sponge,
     pose: {position: [1.25, -0.20, 0.025], rpy: [0.0, 0.0, 0.0]}}
  - {name: gray_foothold, size: [0.60, 0.42, 0.04], material: metal_frame,
     pose: {position: [1.25, 0.65, 0.02], rpy: [0.0, 0.0, 0.0]}}
  # Debris band (fixed; the lowest corner of each piece is 1 cm below the floor surface).
  - {name: debris_000, size: [0.062, 0.077, 0.226], material: debris,
     pose: {position: [1.019, -1.434, 0.109], rpy: [-0.232, 0.028, -1.600]}}
  - {name: debris_001, size: [0.061, 0.091, 0.130], material: debris,
     pose: {position: [1.014, -1.368, 0.069], rpy: [0.224, -0.264, 2.755]}}
  - {name: debris_002, size: [0.063, 0.092, 0.278], material: debris,
     pose: {position: [1.014, -1.259, 0.138], rpy: [-0.215, 0.086, -2.616]}}
  - {name: debris_003, size: [0.061, 0.067, 0.184], material: debris,
     pose: {position: [1.018, -1.142, 0.087], rpy: [-0.182, 0.008, 1.666]}}
  - {name: debris_004, size: [0.074, 0.063, 0.252], material: debris,
     pose: {position: [1.000, -1.067, 0.122], rpy: [0.199, 0.061, -0.226]}}
  - {name: debris_005, size: [0.065, 0.088, 0.129], material: debris,
     pose: {position: [1.011, -0.961, 0.065], rpy: [-0.250, -0.051, 0.269]}}
  - {name: debris_006, size: [0.065, 0.064, 0.293], material: debris,
     pose: {position: [1.007, -0.841, 0.142], rpy: [-0.159, 0.088, 1.572]}}
  - {name: debris_007, size: [0.080, 0.065, 0.204], material: debris,
     pose: {position: [1.007, -0.765, 0.102], rpy: [-0.247, -0.149, 3.016]}}
  - {name: debris_008, size: [0.076, 0.086, 0.107], material: debris,
     pose: {position: [1.017, 0.343, 0.049], rpy: [-0.065, 0.085, 2.832]}}
  - {name: debris_009, size: [0.063, 0.061, 0.102], material: debris,
     pose: {position: [1.007, 0.956, 0.048], rpy: [-0.088, 0.172, 1.404]}}
  - {name: debris_010, size: [0.092, 0.072, 0.191], material: debris,
     pose: {position: [1.015, 1.058, 0.093], rpy: [-0.081, 0.121, 1.842]}}
  - {name: debris_011, size: [0.082, 0.064, 0.175], material: debris,
     pose: {position: [1.009, 1.147, 0.087], rpy: [0.294, 0.095, 2.816]}}
  - {name: debris_012, size: [0.063, 0.065, 0.208], material: debris,
     pose: {position: [1.010, 1.268, 0.102], rpy: [0.301, 0.112, 3.077]}}
  - {name: debris_013, size: [0.070, 0.068, 0.121], material: debris,
     pose: {position: [1.012, 1.355, 0.060], rpy: [-0.296, -0.074, -3.027]}}
  - {name: debris_014, size: [0.084, 0.061, 0.199], material: debris,
     pose: {position: [1.000, 1.447, 0.096], rpy: [0.164, -0.088, 1.612]}}
  - {name: debris_015, size: [0.067, 0.074, 0.128], material: debris,
     pose: {position: [1.091, -1.433, 0.060], rpy: [-0.007, 0.199, -0.019]}}
  - {name: debris_016, size: [0.092, 0.082, 0.242], material: debris,
     pose: {position: [1.114, -1.331, 0.124], rpy: [-0.299, 0.198, -3.024]}}
  - {name: debris_017, size: [0.100, 0.092, 0.225], material: debris,
     pose: {position: [1.113, -1.233, 0.117], rpy: [0.454, -0.140, -0.265]}}
  - {name: debris_018, size: [0.078, 0.072, 0.147], material: debris,
     pose: {position: [1.085, -1.153, 0.073], rpy: [0.374, -0.048, 0.348]}}
  - {name: debris_019, size: [0.099, 0.074, 0.189], material: debris,
     pose: {position: [1.118, -1.049, 0.094], rpy: [-0.108, 0.148, 2.958]}}
  - {name: debris_020, size: [0.078, 0.077, 0.276], material: debris,
     pose: {position: [1.087, -0.940, 0.136], rpy: [0.120, -0.173, 0.603]}}
  - {name: debris_021, size: [0.092, 0.077, 0.260], material: debris,
     pose: {position: [1.084, -0.847, 0.128], rpy: [-0.016, 0.403, -1.461]}}
  - {name: debris_022, size: [0.085, 0.069, 0.122], material: debris,
     pose: {position: [1.112, -0.734, 0.062], rpy: [-0.141, -0.192, 1.417]}}
  - {name: debris_023, size: [0.064, 0.097, 0.113], material: debris,
     pose: {position: [1.097, 0.337, 0.062], rpy: [0.206, 0.342, 1.514]}}
  - {name: debris_024, size: [0.099, 0.072, 0.116], material: debris,
     pose: {position: [1.114, 0.967, 0.058], rpy: [0.257, 0.052, -2.217]}}
  - {name: debris_025, size: [0.094, 0.076, 0.299], material: debris,
     pose: {position: [1.096, 1.065, 0.146], rpy: [-0.013, -0.170, -0.347]}}
  - {name: debris_026, size: [0.086, 0.066, 0.233], material: debris,
     pose: {position: [1.090, 1.145, 0.117], rpy: [-0.299, 0.184, 1.587]}}
  - {name: debris_027, size: [0.081, 0.092, 0.192], material: debris,
     pose: {position: [1.118, 1.269, 0.102], rpy: [0.256, 0.326, -1.787]}}
  - {name: debris_028, size: [0.085, 0.085, 0.212], material: debris,
     pose: {position: [1.082, 1.365, 0.107], rpy: [-0.392, 0.089, -0.811]}}
  - {name: debris_029, size: [0.084, 0.091, 0.118], material: debris,
     pose: {position: [1.115, 1.448, 0.060], rpy: [0.189, 0.078, -1.493]}}
  - {name: debris_030, size: [0.089, 0.077, 0.174], material: debris,
     pose: {position: [1.202, -1.435, 0.084], rpy: [-0.143, -0.049, -1.154]}}
  - {name: debris_031, size: [0.092, 0.078, 0.272], material: debris,
     pose: {position: [1.181, -1.369, 0.132], rpy: [0.000, -0.178, -1.064]}}
  - {name: debris_032, size: [0.084, 0.087, 0.267], material: debris,
     pose: {position: [1.181, -1.240, 0.132], rpy: [0.158, 0.090, 0.213]}}
  - {name: debris_033, size: [0.083, 0.089, 0.145], material: debris,
     pose: {position: [1.209, -1.156, 0.070], rpy: [-0.013, 0.206, -3.035]}}
  - {name: debris_034, size: [0.066, 0.076, 0.131], material: debris,
     pose: {position: [1.216, -1.031, 0.064], rpy: [-0.054, 0.281, 2.295]}}
  - {name: debris_035, size: [0.064, 0.089, 0.299], material: debris,
     pose: {position: [1.209, -0.959, 0.143], rpy: [0.011, -0.227, -2.369]}}
  - {name: debris_036, size: [0.073, 0.094, 0.297], material: debris,
     pose: {position: [1.199, -0.860, 0.145], rpy: [0.059, 0.163, 0.882]}}
  - {name: debris_037, size: [0.069, 0.064, 0.147], material: debris,
     pose: {position: [1.213, -0.753, 0.070], rpy: [-0.224, -0.029, 2.005]}}
  - {name: debris_038, size: [0.093, 0.078, 0.144], material: debris,
     pose: {position: [1.213, 0.342, 0.068], rpy: [-0.020, -0.129, -3.086]}}
  - {name: debris_039, size: [0.080, 0.074, 0.122], material: debris,
     pose: {position: [1.191, 0.956, 0.057], rpy: [0.121, 0.042, 2.590]}}
  - {name: debris_040, size: [0.071, 0.098, 0.261], material: debris,
     pose: {position: [1.210, 1.066, 0.127], rpy: [-0.030, -0.281, -2.869]}}
  - {name: debris_041, size: [0.097, 0.077, 0.256], material: debris,
     pose: {position: [1.203, 1.141, 0.130], rpy: [0.260, -0.190, -2.210]}}
  - {name: debris_042, size: [0.061, 0.078, 0.183], material: debris,
     pose: {position: [1.210, 1.259, 0.091], rpy: [0.156, 0.412, -0.086]}}
  - {name: debris_043, size: [0.080, 0.064, 0.171], material: debris,
     pose: {position: [1.193, 1.348, 0.084], rpy: [0.168, -0.148, -2.236]}}
  - {name: debris_044, size: [0.099, 0.076, 0.141], material: debris,
     pose: {position: [1.183, 1.436, 0.075], rpy: [-0.279, 0.166, -0.019]}}
  - {name: debris_045, size: [0.079, 0.087, 0.130], material: debris,
     pose: {position: [1.305, -1.434, 0.065], rpy: [0.223, 0.047, -2.855]}}
  - {name: debris_046, size: [0.098, 0.083, 0.266], material: debris,
     pose: {position: [1.298, -1.341, 0.138], rpy: [-0.274, 0.359, -0.206]}}
  - {name: debris_047, size: [0.061, 0.077, 0.183], material: debris,
     pose: {position: [1.319, -1.255, 0.089], rpy: [-0.091, 0.179, 1.772]}}
  - {name: debris_048, size: [0.094, 0.098, 0.148], material: debris,
     pose: {position: [1.301, -1.136, 0.080], rpy: [0.099, 0.357, 0.234]}}
  - {name: debris_049, size: [0.069, 0.062, 0.296], material: debris,
     pose: {position: [1.284, -1.041, 0.141], rpy: [-0.433, -0.160, -2.582]}}
  - {name: debris_050, size: [0.070, 0.093, 0.161], material: debris,
     pose: {position: [1.308, -0.964, 0.083], rpy: [-0.367, 0.026, 0.099]}}
  - {name: debris_051, size: [0.064, 0.076, 0.213], material: debris,
     pose: {position: [1.281, -0.856, 0.107], rpy: [-0.369, 0.292, -1.355]}}
  - {name: debris_052, size: [0.085, 0.068, 0.120], material: debris,
     pose: {position: [1.299, -0.732, 0.062], rpy: [-0.148, -0.233, -1.977]}}
  - {name: debris_053, size: [0.063, 0.068, 0.142], material: debris,
     pose: {position: [1.300, 0.339, 0.066], rpy: [0.030, 0.174, 2.321]}}
  - {name: debris_054, size: [0.063, 0.075, 0.126], material: debris,
     pose: {position: [1.314, 0.938, 0.062], rpy: [-0.303, 0.034, -1.704]}}
  - {name: debris_055, size: [0.066, 0.073, 0.169], material: debris,
     pose: {position: [1.280, 1.035, 0.083], rpy: [0.103, 0.233, 1.183]}}
  - {name: debris_056, size: [0.090, 0.084, 0.159], material: debris,
     pose: {position: [1.287, 1.161, 0.079], rpy: [-0.019, -0.268, 2.696]}}
  - {name: debris_057, size: [0.100, 0.076, 0.264], material: debris,
     pose: {position: [1.300, 1.231, 0.135], rpy: [-0.395, -0.268, 0.197]}}
  - {name: debris_058, size: [0.089, 0.062, 0.176], material: debris,
     pose: {position: [1.285, 1.356, 0.087], rpy: [-0.003, -0.322, -3.030]}}
  - {name: debris_059, size: [0.097, 0.067, 0.215], material: debris,
     pose: {position: [1.303, 1.431, 0.108], rpy: [0.138, -0.170, -2.895]}}
  - {name: debris_060, size: [0.074, 0.084, 0.147], material: debris,
     pose: {position: [1.382, -1.434, 0.078], rpy: [0.170, 0.366, 3.058]}}
  - {name: debris_061, size: [0.094, 0.071, 0.277], material: debris,
     pose: {position: [1.393, -1.353, 0.137], rpy: [-0.121, 0.143, -0.218]}}
  - {name: debris_062, size: [0.094, 0.093, 0.219], material: debris,
     pose: {position: [1.418, -1.235, 0.117], rpy: [-0.275, -0.363, 1.535]}}
  - {name: debris_063, size: [0.089, 0.075, 0.174], material: debris,
     pose: {position: [1.388, -1.163, 0.088], rpy: [-0.259, 0.116, -0.233]}}
  - {name: debris_064, size: [0.099, 0.064, 0.233], material: debris,
     pose: {position: [1.406, -1.047, 0.112], rpy: [-0.243, 0.034, 2.647]}}
  - {name: debris_065, size: [0.081, 0.087, 0.214], material: debris,
     pose: {position: [1.396, -0.947, 0.108], rpy: [-0.111, -0.391, 1.209]}}
  - {name: debris_066, size: [0.079, 0.065, 0.191], material: debris,
     pose: {position: [1.408, -0.870, 0.091], rpy: [-0.389, 0.007, -2.893]}}
  - {name: debris_067, size: [0.075, 0.076, 0.130], material: debris,
     pose: {position: [1.394, -0.744, 0.063], rpy: [0.063, 0.169, -0.239]}}
  - {name: debris_068, size: [0.091, 0.068, 0.121], material: debris,
     pose: {position: [1.406, 0.337, 0.062], rpy: [0.219, 0.147, 2.744]}}
  - {name: debris_069, size: [0.073, 0.071, 0.130], material: debris,
     pose: {position: [1.386, 0.954, 0.069], rpy: [0.273, -0.254, -1.189]}}
  - {name: debris_070, size: [0.069, 0.084, 0.280], material: debris,
     pose: {position: [1.380, 1.050, 0.139], rpy: [0.173, -0.308, 2.222]}}
  - {name: debris_071, size: [0.097, 0.077, 0.206], material: debris,
     pose: {position: [1.408, 1.169, 0.106], rpy: [-0.324, -0.134, -2.532]}}
  - {name: debris_072, size: [0.091, 0.095, 0.169], material: debris,
     pose: {position: [1.382, 1.247, 0.092], rpy: [-0.396, 0.146, 1.741]}}
  - {name: debris_073, size: [0.071, 0.063, 0.221], material: debris,
     pose: {position: [1.390, 1.359, 0.105], rpy: [-0.428, -0.034, 1.587]}}
  - {name: debris_074, size: [0.062, 0.073, 0.195], material: debris,
     pose: {position: [1.381, 1.436, 0.095], rpy: [-0.091, -0.236, -1.523]}}
  - {name: debris_075, size: [0.062, 0.087, 0.107], material: debris,
     pose: {position: [1.489, -1.431, 0.047], rpy: [0.047, -0.040, -2.913]}}
  - {name: debris_076, size: [0.084, 0.067, 0.123], material: debris,
     pose: {position: [1.480, -1.356, 0.066], rpy: [0.378, -0.172, 0.003]}}
  - {name: debris_077, size: [0.064, 0.064, 0.190], material: debris,
     pose: {position: [1.482, -1.260, 0.094], rpy: [0.245, 0.180, -1.487]}}
  - {name: debris_078, size: [0.072, 0.065, 0.138], material: debris,
     pose: {position: [1.493, -1.162, 0.067], rpy: [0.181, 0.095, -1.896]}}
  - {name: debris_079, size: [0.072, 0.095, 0.149], material: debris,
     pose: {position: [1.483, -1.065, 0.073], rpy: [0.168, 0.053, 0.384]}}
  - {name: debris_080, size: [0.079, 0.075, 0.143], material: debris,
     pose: {position: [1.491, -0.931, 0.071], rpy: [-0.080, 0.202, 1.496]}}
  - {name: debris_081, size: [0.079, 0.093, 0.257], material: debris,
     pose: {position: [1.490, -0.862, 0.124], rpy: [-0.020, -0.172, -1.598]}}
  - {name: debris_082, size: [0.085, 0.063, 0.125], material: debris,
     pose: {position: [1.489, -0.754, 0.060], rpy: [0.300, -0.039, 2.729]}}
  - {name: debris_083, size: [0.076, 0.069, 0.113], material: debris,
     pose: {position: [1.486, 0.352, 0.060], rpy: [-0.184, -0.300, 1.744]}}
  - {name: debris_084, size: [0.087, 0.062, 0.130], material: debris,
     pose: {position: [1.490, 0.957, 0.066], rpy: [-0.112, -0.220, 1.175]}}
  - {name: debris_085, size: [0.066, 0.071, 0.199], material: debris,
     pose: {position: [1.499, 1.032, 0.095], rpy: [-0.095, 0.115, 1.707]}}
  - {name: debris_086, size: [0.098, 0.072, 0.256], material: debris,
     pose: {position: [1.486, 1.140, 0.125], rpy: [0.132, -0.067, -2.943]}}
  - {name: debris_087, size: [0.062, 0.075, 0.246], material: debris,
     pose: {position: [1.491, 1.238, 0.120], rpy: [0.091, 0.207, -1.300]}}
  - {name: debris_088, size: [0.062, 0.068, 0.247], material: debris,
     pose: {position: [1.498, 1.349, 0.120], rpy: [-0.102, 0.305, 1.586]}}
  - {name: debris_089, size: [0.065, 0.084, 0.109], material: debris,
     pose: {position: [1.487, 1.441, 0.047], rpy: [-0.001, 0.081, 1.701]}}

robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 2.5, y: 0.0, yaw: 0.0}

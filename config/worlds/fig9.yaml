# Paper Fig. 9: the integration scene. Sponge first (largest, most direct), then the metal frame.
# Schema: docs/scenario_format.md. Units SI, angles in radians, poses in the `map` frame.
#
# Layout (x forward, y left), start (0, 0) and goal (3.0, 0):
#   - debris band x in [1.20, 1.85] m across the whole floor width (y in [-1.6, 1.6]): ~90 small
#     boxes (6-10 cm footprint, tops 10-30 cm above the floor, tilted up to 29 deg, one per 10 cm
#     cell; laid out once with a fixed pseudo-random seed and written out below) leave no patch of
#     floor where a ~0.22 m x 0.13 m sole fits. Pieces within 7 cm of a foothold are at most 15 cm
#     tall, and none comes closer than 3 cm. A board plank leans in the debris at ~34 deg
#     (another material of a scattered scene, too steep to stand on and out of reach).
#   - crossings, each spanning the band's whole depth (0.65 m: 2-3 steps of at most ~0.30 m):
#       yellow `sponge`,      0.65 x 0.90 m, y in [-0.40, 0.50]: the largest foothold and on the
#                             straight line start-goal (feet at y = +-0.1 fit);
#       gray   `metal_frame`, 0.65 x 0.42 m, y in [-1.05, -0.63]: ~0.84 m to the right, smaller.
#     The debris strip between them (y in [-0.63, -0.40]) is 0.23 m wide: a stance with one foot on
#     each foothold would need the feet >= 0.36 m apart.
#   - the paper's sequence: the first plan uses the (unknown) sponge and is cut before it; after the
#     check (soft, high cost) the replan uses the (unknown) metal frame, cut before it; after its
#     check (hard, low cost) the robot crosses on the metal frame and reaches the goal.
name: fig9
description: "Paper Fig. 9: debris band with a large yellow sponge (direct) and a smaller metal frame (detour); both unknown at start."
frame_id: map

floor:
  material: floor
  height: 0.0
  size: [5.0, 3.2]      # x from -1.0 to 4.0 m, y from -1.6 to 1.6 m; off the floor there is nothing
  center: [1.5, 0.0]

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
  debris:
    label_id: 4
    stiffness: 1.0e7
    damping: 2.0e4
    friction: 0.6
    appearance: {color: [0.45, 0.33, 0.28], texture: noise, texture_scale: 0.05, texture_contrast: 0.45}

objects:
  # Footholds: fixed boxes a few cm tall, centre z = half their height.
  - {name: yellow_foothold, size: [0.65, 0.90, 0.06], material: sponge,
     pose: {position: [1.525, 0.05, 0.03], rpy: [0.0, 0.0, 0.0]}}
  - {name: gray_foothold, size: [0.65, 0.42, 0.04], material: metal_frame,
     pose: {position: [1.525, -0.84, 0.02], rpy: [0.0, 0.0, 0.0]}}
  # Leaning planks (pitch 0.6 rad; lower edge on the floor: z = 0.15 sin(0.6) + 0.01 cos(0.6)).
  - {name: leaning_plank_0, size: [0.30, 0.25, 0.02], material: board,
     pose: {position: [1.525, 1.00, 0.093], rpy: [0.0, 0.6, 0.3]}}
  # Debris band (fixed; the lowest corner of each piece is 1 cm below the floor surface).
  - {name: debris_000, size: [0.072, 0.092, 0.181], material: debris,
     pose: {position: [1.261, -1.533, 0.086], rpy: [-0.079, 0.056, 2.706]}}
  - {name: debris_001, size: [0.062, 0.066, 0.138], material: debris,
     pose: {position: [1.252, -1.454, 0.065], rpy: [-0.077, 0.153, 3.112]}}
  - {name: debris_002, size: [0.069, 0.068, 0.228], material: debris,
     pose: {position: [1.264, -1.341, 0.113], rpy: [-0.155, 0.222, 3.135]}}
  - {name: debris_003, size: [0.062, 0.083, 0.180], material: debris,
     pose: {position: [1.262, -1.256, 0.091], rpy: [0.207, -0.237, 1.021]}}
  - {name: debris_004, size: [0.083, 0.071, 0.115], material: debris,
     pose: {position: [1.256, -1.164, 0.052], rpy: [0.102, 0.033, -1.463]}}
  - {name: debris_005, size: [0.097, 0.098, 0.129], material: debris,
     pose: {position: [1.261, -0.531, 0.059], rpy: [-0.090, -0.019, 0.053]}}
  - {name: debris_006, size: [0.096, 0.079, 0.101], material: debris,
     pose: {position: [1.253, 0.656, 0.050], rpy: [0.235, -0.038, -3.096]}}
  - {name: debris_007, size: [0.063, 0.065, 0.122], material: debris,
     pose: {position: [1.253, 0.754, 0.057], rpy: [0.026, 0.191, 2.952]}}
  - {name: debris_008, size: [0.072, 0.088, 0.114], material: debris,
     pose: {position: [1.249, 0.860, 0.054], rpy: [0.150, 0.037, 2.926]}}
  - {name: debris_009, size: [0.064, 0.075, 0.145], material: debris,
     pose: {position: [1.245, 0.956, 0.065], rpy: [0.004, 0.078, 2.987]}}
  - {name: debris_010, size: [0.067, 0.087, 0.129], material: debris,
     pose: {position: [1.252, 1.032, 0.063], rpy: [0.086, -0.168, -0.186]}}
  - {name: debris_011, size: [0.063, 0.062, 0.145], material: debris,
     pose: {position: [1.256, 1.165, 0.068], rpy: [-0.010, 0.213, -1.888]}}
  - {name: debris_012, size: [0.066, 0.070, 0.133], material: debris,
     pose: {position: [1.259, 1.234, 0.062], rpy: [-0.136, -0.035, -1.718]}}
  - {name: debris_013, size: [0.089, 0.073, 0.199], material: debris,
     pose: {position: [1.266, 1.334, 0.100], rpy: [0.078, 0.230, -1.003]}}
  - {name: debris_014, size: [0.081, 0.084, 0.175], material: debris,
     pose: {position: [1.248, 1.438, 0.085], rpy: [0.187, -0.023, 0.070]}}
  - {name: debris_015, size: [0.063, 0.089, 0.169], material: debris,
     pose: {position: [1.254, 1.539, 0.077], rpy: [0.006, 0.095, -2.916]}}
  - {name: debris_016, size: [0.061, 0.065, 0.268], material: debris,
     pose: {position: [1.319, -1.560, 0.128], rpy: [0.190, 0.001, 1.560]}}
  - {name: debris_017, size: [0.067, 0.084, 0.262], material: debris,
     pose: {position: [1.347, -1.460, 0.124], rpy: [0.084, 0.483, 1.682]}}
  - {name: debris_018, size: [0.060, 0.100, 0.121], material: debris,
     pose: {position: [1.347, -1.358, 0.062], rpy: [0.106, 0.444, 0.287]}}
  - {name: debris_019, size: [0.062, 0.091, 0.238], material: debris,
     pose: {position: [1.343, -1.255, 0.117], rpy: [0.120, 0.278, -0.747]}}
  - {name: debris_020, size: [0.063, 0.060, 0.124], material: debris,
     pose: {position: [1.329, -1.132, 0.057], rpy: [0.148, -0.046, -1.890]}}
  - {name: debris_021, size: [0.071, 0.064, 0.122], material: debris,
     pose: {position: [1.353, -0.548, 0.060], rpy: [0.050, -0.285, 3.116]}}
  - {name: debris_022, size: [0.079, 0.063, 0.273], material: debris,
     pose: {position: [1.321, 0.662, 0.131], rpy: [0.206, 0.021, 1.393]}}
  - {name: debris_023, size: [0.089, 0.071, 0.126], material: debris,
     pose: {position: [1.354, 0.745, 0.069], rpy: [-0.227, 0.302, -0.204]}}
  - {name: debris_024, size: [0.074, 0.066, 0.130], material: debris,
     pose: {position: [1.326, 1.246, 0.063], rpy: [-0.091, -0.163, -0.276]}}
  - {name: debris_025, size: [0.063, 0.066, 0.244], material: debris,
     pose: {position: [1.341, 1.336, 0.115], rpy: [0.019, 0.431, -0.405]}}
  - {name: debris_026, size: [0.088, 0.070, 0.153], material: debris,
     pose: {position: [1.323, 1.465, 0.083], rpy: [-0.329, -0.281, 2.431]}}
  - {name: debris_027, size: [0.083, 0.091, 0.181], material: debris,
     pose: {position: [1.332, 1.541, 0.093], rpy: [0.240, -0.114, -1.582]}}
  - {name: debris_028, size: [0.073, 0.064, 0.295], material: debris,
     pose: {position: [1.417, -1.537, 0.142], rpy: [0.312, 0.064, 1.527]}}
  - {name: debris_029, size: [0.081, 0.084, 0.222], material: debris,
     pose: {position: [1.415, -1.435, 0.111], rpy: [0.194, 0.107, -1.234]}}
  - {name: debris_030, size: [0.099, 0.085, 0.221], material: debris,
     pose: {position: [1.437, -1.337, 0.109], rpy: [0.040, -0.167, 1.137]}}
  - {name: debris_031, size: [0.088, 0.062, 0.248], material: debris,
     pose: {position: [1.451, -1.261, 0.122], rpy: [-0.255, -0.122, 1.494]}}
  - {name: debris_032, size: [0.078, 0.088, 0.123], material: debris,
     pose: {position: [1.442, -1.156, 0.064], rpy: [-0.178, -0.164, -1.833]}}
  - {name: debris_033, size: [0.090, 0.076, 0.122], material: debris,
     pose: {position: [1.451, -0.537, 0.062], rpy: [0.255, -0.072, -0.139]}}
  - {name: debris_034, size: [0.087, 0.062, 0.133], material: debris,
     pose: {position: [1.420, 0.635, 0.069], rpy: [0.139, 0.246, 0.872]}}
  - {name: debris_035, size: [0.081, 0.085, 0.109], material: debris,
     pose: {position: [1.451, 0.735, 0.055], rpy: [-0.069, 0.244, -0.958]}}
  - {name: debris_036, size: [0.082, 0.089, 0.126], material: debris,
     pose: {position: [1.422, 1.239, 0.067], rpy: [0.172, 0.244, -1.521]}}
  - {name: debris_037, size: [0.098, 0.087, 0.163], material: debris,
     pose: {position: [1.418, 1.350, 0.087], rpy: [0.286, 0.150, 0.229]}}
  - {name: debris_038, size: [0.080, 0.087, 0.281], material: debris,
     pose: {position: [1.427, 1.464, 0.139], rpy: [-0.441, 0.110, -2.287]}}
  - {name: debris_039, size: [0.087, 0.080, 0.164], material: debris,
     pose: {position: [1.434, 1.531, 0.081], rpy: [0.218, 0.049, -0.242]}}
  - {name: debris_040, size: [0.072, 0.083, 0.201], material: debris,
     pose: {position: [1.510, -1.535, 0.100], rpy: [-0.232, -0.094, -1.181]}}
  - {name: debris_041, size: [0.093, 0.079, 0.224], material: debris,
     pose: {position: [1.511, -1.440, 0.112], rpy: [0.021, -0.378, 0.455]}}
  - {name: debris_042, size: [0.083, 0.081, 0.183], material: debris,
     pose: {position: [1.541, -1.348, 0.091], rpy: [0.336, 0.035, 2.558]}}
  - {name: debris_043, size: [0.090, 0.085, 0.140], material: debris,
     pose: {position: [1.518, -1.250, 0.069], rpy: [0.026, 0.200, 0.102]}}
  - {name: debris_044, size: [0.094, 0.072, 0.128], material: debris,
     pose: {position: [1.520, -1.156, 0.061], rpy: [-0.164, -0.041, 1.038]}}
  - {name: debris_045, size: [0.082, 0.083, 0.104], material: debris,
     pose: {position: [1.514, -0.535, 0.052], rpy: [-0.225, -0.042, 1.136]}}
  - {name: debris_046, size: [0.074, 0.069, 0.277], material: debris,
     pose: {position: [1.516, 0.669, 0.136], rpy: [0.273, -0.114, -1.404]}}
  - {name: debris_047, size: [0.084, 0.074, 0.129], material: debris,
     pose: {position: [1.544, 0.740, 0.067], rpy: [-0.262, -0.140, -2.260]}}
  - {name: debris_048, size: [0.066, 0.085, 0.106], material: debris,
     pose: {position: [1.511, 1.268, 0.049], rpy: [-0.089, -0.061, -1.976]}}
  - {name: debris_049, size: [0.089, 0.097, 0.266], material: debris,
     pose: {position: [1.518, 1.336, 0.133], rpy: [0.079, 0.285, -2.448]}}
  - {name: debris_050, size: [0.080, 0.061, 0.214], material: debris,
     pose: {position: [1.534, 1.451, 0.104], rpy: [0.181, -0.095, -1.259]}}
  - {name: debris_051, size: [0.070, 0.069, 0.099], material: debris,
     pose: {position: [1.534, 1.537, 0.045], rpy: [0.081, -0.111, -1.162]}}
  - {name: debris_052, size: [0.081, 0.073, 0.208], material: debris,
     pose: {position: [1.631, -1.535, 0.098], rpy: [-0.112, -0.020, 1.221]}}
  - {name: debris_053, size: [0.095, 0.082, 0.184], material: debris,
     pose: {position: [1.611, -1.468, 0.098], rpy: [-0.146, -0.424, 1.134]}}
  - {name: debris_054, size: [0.060, 0.097, 0.141], material: debris,
     pose: {position: [1.632, -1.363, 0.068], rpy: [-0.057, -0.200, -2.399]}}
  - {name: debris_055, size: [0.064, 0.079, 0.262], material: debris,
     pose: {position: [1.611, -1.263, 0.130], rpy: [0.189, -0.188, -0.740]}}
  - {name: debris_056, size: [0.070, 0.061, 0.132], material: debris,
     pose: {position: [1.622, -1.155, 0.067], rpy: [0.170, 0.234, -1.194]}}
  - {name: debris_057, size: [0.093, 0.077, 0.114], material: debris,
     pose: {position: [1.635, -0.541, 0.061], rpy: [0.126, 0.249, 0.471]}}
  - {name: debris_058, size: [0.063, 0.073, 0.131], material: debris,
     pose: {position: [1.602, 0.635, 0.065], rpy: [-0.092, -0.404, 0.552]}}
  - {name: debris_059, size: [0.081, 0.078, 0.140], material: debris,
     pose: {position: [1.633, 0.763, 0.068], rpy: [0.163, 0.070, 1.073]}}
  - {name: debris_060, size: [0.077, 0.074, 0.114], material: debris,
     pose: {position: [1.612, 1.257, 0.055], rpy: [0.138, -0.101, 2.385]}}
  - {name: debris_061, size: [0.088, 0.063, 0.121], material: debris,
     pose: {position: [1.602, 1.355, 0.063], rpy: [-0.371, -0.130, -2.614]}}
  - {name: debris_062, size: [0.070, 0.074, 0.284], material: debris,
     pose: {position: [1.608, 1.451, 0.139], rpy: [-0.178, 0.113, 2.036]}}
  - {name: debris_063, size: [0.070, 0.079, 0.272], material: debris,
     pose: {position: [1.624, 1.552, 0.132], rpy: [-0.135, -0.051, -1.530]}}
  - {name: debris_064, size: [0.063, 0.069, 0.231], material: debris,
     pose: {position: [1.702, -1.530, 0.112], rpy: [0.056, -0.279, 0.110]}}
  - {name: debris_065, size: [0.080, 0.087, 0.139], material: debris,
     pose: {position: [1.718, -1.446, 0.074], rpy: [0.431, 0.068, -0.613]}}
  - {name: debris_066, size: [0.095, 0.070, 0.260], material: debris,
     pose: {position: [1.704, -1.350, 0.126], rpy: [-0.446, -0.097, 1.950]}}
  - {name: debris_067, size: [0.073, 0.092, 0.272], material: debris,
     pose: {position: [1.717, -1.243, 0.130], rpy: [-0.002, -0.393, 1.515]}}
  - {name: debris_068, size: [0.065, 0.068, 0.123], material: debris,
     pose: {position: [1.696, -1.132, 0.063], rpy: [0.276, 0.201, -2.016]}}
  - {name: debris_069, size: [0.086, 0.079, 0.131], material: debris,
     pose: {position: [1.705, -0.537, 0.065], rpy: [-0.131, 0.139, 2.894]}}
  - {name: debris_070, size: [0.076, 0.064, 0.104], material: debris,
     pose: {position: [1.700, 0.660, 0.053], rpy: [0.212, 0.157, 2.835]}}
  - {name: debris_071, size: [0.071, 0.062, 0.138], material: debris,
     pose: {position: [1.703, 0.733, 0.068], rpy: [0.121, -0.205, 1.856]}}
  - {name: debris_072, size: [0.096, 0.071, 0.120], material: debris,
     pose: {position: [1.694, 1.268, 0.060], rpy: [-0.404, -0.031, -2.357]}}
  - {name: debris_073, size: [0.067, 0.085, 0.278], material: debris,
     pose: {position: [1.697, 1.352, 0.138], rpy: [0.136, 0.237, 2.336]}}
  - {name: debris_074, size: [0.097, 0.099, 0.214], material: debris,
     pose: {position: [1.717, 1.456, 0.111], rpy: [-0.116, -0.317, 2.259]}}
  - {name: debris_075, size: [0.066, 0.085, 0.127], material: debris,
     pose: {position: [1.708, 1.535, 0.068], rpy: [-0.370, 0.136, -1.370]}}
  - {name: debris_076, size: [0.079, 0.076, 0.218], material: debris,
     pose: {position: [1.785, -1.530, 0.106], rpy: [-0.049, -0.173, -1.610]}}
  - {name: debris_077, size: [0.068, 0.086, 0.241], material: debris,
     pose: {position: [1.792, -1.452, 0.122], rpy: [0.408, 0.206, 2.655]}}
  - {name: debris_078, size: [0.095, 0.084, 0.187], material: debris,
     pose: {position: [1.786, -1.332, 0.092], rpy: [-0.062, -0.168, 1.752]}}
  - {name: debris_079, size: [0.071, 0.071, 0.261], material: debris,
     pose: {position: [1.785, -1.261, 0.127], rpy: [0.347, -0.073, 0.300]}}
  - {name: debris_080, size: [0.096, 0.066, 0.125], material: debris,
     pose: {position: [1.787, -1.166, 0.064], rpy: [0.272, -0.120, 1.654]}}
  - {name: debris_081, size: [0.074, 0.071, 0.151], material: debris,
     pose: {position: [1.784, -0.537, 0.067], rpy: [0.018, 0.036, 3.085]}}
  - {name: debris_082, size: [0.071, 0.097, 0.111], material: debris,
     pose: {position: [1.786, 0.657, 0.053], rpy: [0.166, 0.008, 0.073]}}
  - {name: debris_083, size: [0.063, 0.064, 0.109], material: debris,
     pose: {position: [1.799, 0.734, 0.052], rpy: [0.194, 0.087, -2.639]}}
  - {name: debris_084, size: [0.062, 0.061, 0.130], material: debris,
     pose: {position: [1.793, 0.866, 0.062], rpy: [0.124, -0.137, 0.869]}}
  - {name: debris_085, size: [0.089, 0.071, 0.133], material: debris,
     pose: {position: [1.790, 0.955, 0.064], rpy: [-0.115, -0.103, 1.401]}}
  - {name: debris_086, size: [0.081, 0.065, 0.129], material: debris,
     pose: {position: [1.793, 1.049, 0.060], rpy: [-0.098, 0.066, 0.496]}}
  - {name: debris_087, size: [0.073, 0.079, 0.122], material: debris,
     pose: {position: [1.790, 1.131, 0.059], rpy: [0.008, 0.273, -1.373]}}
  - {name: debris_088, size: [0.075, 0.086, 0.136], material: debris,
     pose: {position: [1.793, 1.254, 0.060], rpy: [0.034, 0.016, -0.235]}}
  - {name: debris_089, size: [0.082, 0.061, 0.209], material: debris,
     pose: {position: [1.785, 1.365, 0.101], rpy: [0.324, 0.069, -2.931]}}
  - {name: debris_090, size: [0.061, 0.066, 0.122], material: debris,
     pose: {position: [1.790, 1.440, 0.058], rpy: [0.051, 0.240, 1.665]}}
  - {name: debris_091, size: [0.074, 0.099, 0.113], material: debris,
     pose: {position: [1.785, 1.530, 0.055], rpy: [-0.068, -0.153, 0.043]}}


robot:
  start: {x: 0.0, y: 0.0, yaw: 0.0}
goal: {x: 3.0, y: 0.0, yaw: 0.0}

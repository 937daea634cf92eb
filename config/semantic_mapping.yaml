# semantic_mapping: the semantic OctoMap fed by the material_segmentation nodes' labelled clouds; its
# 2.5D terrain is published as a labelled cloud in map_frame (~terrain_cloud), one point per cell,
# label = class index, or the number of classes where the material is not known well enough;
# footstep_planner plans on it with cloud_topic naming it and cloud_replaces_map (docs/perception.md).
# Every key is read from the node's private namespace; the value shown is the default. Units in brackets.

map_frame: map                  # fixed frame of the map and of the published terrain cloud
cloud_topics: [/camera_down_segmentation/cloud, /camera_front_segmentation/cloud]  # labelled clouds (camera frames)
class_names: [floor, metal_frame, board, sponge, debris, robot, unknown]  # the clouds' label indices (models/material_fcn8s.yaml)
resolution: 0.02                # voxel edge = terrain cell edge [m], in [0.005, 0.02]
max_range: 6.0                  # longer rays are cut and leave no endpoint [m]
clearing_angle: 0.01            # direction bin of a scan's nearest returns, ~2-3 camera pixels [rad], in [0.001, 0.1]
clearing_margin: 0.02           # a labelled voxel this much (+ (resolution / 2 + range x clearing_angle) / sin(ray inclination)) nearer than every return of its bin is seen through [m], >= resolution
label_memory: 50.0              # a voxel's label votes are scaled down past this sum [-], >= 1
region_origin: [-1.0, -2.0]     # corner (min x, min y) of the published terrain region [m]
region_size: [6.0, 4.0]         # extent of the region in x, y [m]
min_z: -0.2                     # voxels below are not terrain [m]
max_z: 1.0                      # voxels above are not terrain [m]
publish_rate: 2.0               # terrain cloud publications per second [Hz]
tf_timeout: 0.2                 # wait for the camera's pose at a cloud's stamp [s]
max_gap: 0.2                    # unobserved runs of a row or column up to this long between observed cells are filled (shadows of low footholds with the outline pixels an RGBD camera loses at their far edge, skipped far rows) [m], in [0, 1]; 0 = off
max_gap_step: 0.1               # ... when their two ends differ by at most this in height [m]
min_label_confidence: 0.5       # a cell whose label has a smaller share of its voxel's votes is published without a material [0, 1]
# The ground under a loaded sole is support the cameras cannot see (the robot's body hides it): each
# publication marks it for every sole whose F/T sensor reads at least stance_force (no material).
stance_sole_frames: [l_sole, r_sole]      # sole frames (tf); [] marks nothing
stance_wrench_topics: [lfsensor, rfsensor]  # their F/T sensors (WrenchStamped, F_z > 0 when loaded), one per frame
stance_force: 50.0              # a sole carries the robot from this F_z on [N] (hrpsys Stabilizer's contact threshold)
sole_size: [0.22, 0.13]         # sole footprint length, width [m] (config/chidori_footsteps.yaml)

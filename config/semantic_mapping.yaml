# semantic_mapping: the semantic OctoMap fed by the material_segmentation nodes' labelled clouds; its
# 2.5D terrain is published as a labelled cloud in map_frame (~terrain_cloud), one point per cell,
# which footstep_planner fuses when its cloud_topic names it (see docs/perception.md).
# Every key is read from the node's private namespace; the value shown is the default. Units in brackets.

map_frame: map                  # fixed frame of the map and of the published terrain cloud
cloud_topics: [/camera_down_segmentation/cloud, /camera_front_segmentation/cloud]  # labelled clouds (camera frames)
class_names: [floor, metal_frame, board, sponge, debris, robot, unknown]  # the clouds' label indices (models/material_fcn8s.yaml)
resolution: 0.02                # voxel edge = terrain cell edge [m], in [0.005, 0.02]
max_range: 6.0                  # longer rays are cut and leave no endpoint [m]
ray_decimation: 4               # one free-space ray per block of n^3 endpoint voxels (1, 2, 4 or 8)
label_memory: 50.0              # a voxel's label votes are scaled down past this sum [-], >= 1
region_origin: [-1.0, -2.0]     # corner (min x, min y) of the published terrain region [m]
region_size: [6.0, 4.0]         # extent of the region in x, y [m]
min_z: -0.2                     # voxels below are not terrain [m]
max_z: 1.0                      # voxels above are not terrain [m]
publish_rate: 2.0               # terrain cloud publications per second [Hz]
tf_timeout: 0.2                 # wait for the camera's pose at a cloud's stamp [s]

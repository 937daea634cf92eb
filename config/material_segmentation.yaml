# material_segmentation: per-pixel materials of one RGBD camera (see docs/perception.md).
# Every key is read from the node's private namespace; the value shown is the default. Units in brackets.
# model_path and model_description are set by launch/material_segmentation.launch (package paths).

threads: 1                      # OpenCV DNN threads for the network [-], >= 1
rgb_topic: rgb/image_raw        # rgb8 or bgr8 image, synchronized with the depth image
depth_topic: depth/image_raw    # 32FC1 [m] or 16UC1 [mm] depth registered to the rgb image
camera_info_topic: rgb/camera_info  # intrinsics of the rgb image (the cloud needs them)
safety_cost_table_topic: /safety_cost_db/table  # the database's latched MaterialCostArray
sync_queue_size: 5              # message_filters ApproximateTime queue [messages], >= 1
unknown_cost: -1.0              # cost image value of a material the table does not know (< 0 or NaN; never 0)
min_confidence: 0.5             # pixels whose label probability is lower do not become points [0, 1]
min_depth: 0.2                  # nearer depth returns do not become points [m]
max_depth: 4.0                  # farther depth returns do not become points [m]
robot_margin_px: 3              # pixels around the robot's own body also stay out of the cloud [px], >= 0
robot_close_px: 8               # gaps up to 2x this wide inside the robot's outline count as robot [px], >= 0
cloud_stride: 1                 # every n-th row and column becomes a point [-], >= 1
cloud_leaf_size: 0.0            # > 0: PCL UniformSampling keeps one point per leaf of this size [m]
overlay_alpha: 0.5              # weight of the label colours in the overlay image [0, 1]

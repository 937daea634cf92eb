# ROS parameters of node foothold_ascertainment (launch/foothold_ascertainment.launch); the motion and
# balancer parameters are in config/foothold_ascertainment.yaml (~config). Units in brackets; the
# value shown is the default.
odom_frame: odom                  # the fixed frame the motion runs in (the driver's odometry)
left_sole_frame: l_sole           # sole frames in tf (centre of the sole's bottom face)
right_sole_frame: r_sole
left_wrench_topic: lfsensor       # geometry_msgs/WrenchStamped of each foot's F/T sensor, in its sensor frame (1 kHz)
right_wrench_topic: rfsensor
record_service: safety_cost_db/record_trial   # RecordTrial service of the safety-cost database
update_rate: 100.0                # motion generator updates per second of ROS time [Hz], in [10, 2000]
record_rate: 200.0                # F/T samples recorded (and published on ~time_series) per second of ROS time [Hz],
                                  # in [50, 10000]; each needs a tf lookup of the sole
feedback_rate: 10.0               # action feedback per second of ROS time [Hz], in [10, 1000]
wrench_timeout: 1.0               # a foot's F/T stream older than this (ROS time) is stale: a goal is refused [s]; during
                                  # the motion the controller host aborts on a dropout (balancer sensor_timeout)
record_timeout: 5.0               # wait this long for record_service [s]
loaded_force: 50.0                # both feet above this F_z for 0.5 s: standing in double support [N]

# The robot-side ascertainment balancer at one control tick (published by the controller host's driver
# while a press is in force, and at 10 Hz otherwise).
std_msgs/Header header                  # stamp: control time; frame: odom
uint8 phase                             # BalancerCommand.IDLE, PRESS, RELEASE
uint8 leg                               # Footstep.LEFT or RIGHT: the pressing leg
float64 force_z                         # F_z of the pressing sole's F/T sensor [N]
float64 position_z                      # P_z: pressing sole above the ground under the support sole [m]
float64 reference_force                 # f_ref in force (Eq. 2) [N]
geometry_msgs/Vector3 cog_offset        # the Eq. 1 COG shift in force (after Eq. 3-4) [m]
geometry_msgs/Vector3 zmp_offset        # the support foot's measured ZMP minus its sole origin [m]
bool zmp_valid                          # the support foot is in contact
bool stopped                            # stepping on stopped at the force limit; the sole holds
bool aborted                            # an abort is in force (abort says why)
safe_locomotion/Status abort            # FOOTHOLD_COLLAPSED, STEPPING_LIMIT, SENSOR_TIMEOUT, ... (OK when none)
geometry_msgs/Pose left_sole            # the controller's estimate of each sole on the ground, in odom (its legs'
geometry_msgs/Pose right_sole           # compliance modelled: tf's sole frames are the encoders' alone) [m]

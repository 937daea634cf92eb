# Streamed quasi-static stance target for the driver's stance mode (foothold ascertainment).
std_msgs/Header header                  # frame of the targets (a fixed frame, e.g. odom)
geometry_msgs/Point cog                 # COG target [m]: within max_cog_distance (horizontally) of the support and
                                        # 0.1 m (vertically) of the current COG; z is kept at the current height when 0
uint8 swing_leg                         # Footstep.LEFT or Footstep.RIGHT; NONE for double support
uint8 NONE=255
geometry_msgs/Pose swing_sole           # swing sole target pose [m]
float64 max_linear_velocity             # bound on COG and sole speed [m/s], in [0, 0.2]; 0 = driver default
float64 max_angular_velocity            # bound on sole rotation speed [rad/s], in [0, 1]; 0 = driver default
# A command that is not finite, out of these ranges, in an unknown frame, or farther than the stance
# mode's max_cog_distance / max_sole_distance from the support is ignored (logged) and the previous
# target stays.

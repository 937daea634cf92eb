# Streamed quasi-static stance target for the driver's stance mode (foothold ascertainment).
std_msgs/Header header                  # frame of the targets (a fixed frame, e.g. odom)
geometry_msgs/Point cog                 # COG target; z is kept at the current height when 0 [m]
uint8 swing_leg                         # Footstep.LEFT or Footstep.RIGHT; NONE for double support
uint8 NONE=255
geometry_msgs/Pose swing_sole           # swing sole target pose [m]
float64 max_linear_velocity             # bound on COG and sole speed [m/s]; 0 = driver default
float64 max_angular_velocity            # bound on sole rotation speed [rad/s]; 0 = driver default

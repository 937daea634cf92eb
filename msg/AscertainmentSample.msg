# One sample of a foothold ascertainment's time series (paper Fig. 4), published by
# foothold_ascertainment on ~time_series while a motion runs, for bags and scripts/plot_ascertainment.
std_msgs/Header header                  # stamp: the F/T sample's time
uint8 stage                             # AscertainFootholdFeedback stage constants (1..7)
float64 force_z                         # F_z [N]
float64 position_z                      # P_z [m]
float64 reference_force                 # f_ref [N]
geometry_msgs/Vector3 zmp_offset        # support foot's ZMP minus its sole origin [m]

# One foothold ascertainment result (Eq. 5 and 6), as measured and as stored.
uint64 id                             # database row id; 0 before it is stored
time stamp                            # wall time of the measurement
string label                          # material label of the foothold
geometry_msgs/PoseStamped foothold    # the ascertained foothold (target sole pose)
float64 delta_force                   # dF_z = F_z^m - F_z^th [N]
float64 delta_position                # dP_z = (P_z^b + P_z^e)/2 - P_z^m [m]
float64 stiffness                     # k = dF_z / dP_z (Eq. 5) [N/m]
float64 safety_cost                   # c_s (Eq. 6) of this trial alone [-]
string source                         # who measured it: "ascertainment", "manual", "import:<file>", ...

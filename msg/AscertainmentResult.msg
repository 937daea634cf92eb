# Everything the foothold ascertainment motion measured, with the Eq. 5 intermediate values.
safe_locomotion/AscertainmentTrial trial  # the stiffness and cost that were (or would be) recorded
float64 contact_threshold                 # F_z^th [N]
float64 force_converged                   # F_z^m, mean over the check window [N]
float64 position_begin                    # P_z^b, relative sole height when F_z rose above F_th [m]
float64 position_end                      # P_z^e, relative sole height when F_z fell below F_th [m]
float64 position_converged                # P_z^m, mean over the check window [m]
float64 max_reference_force               # largest f_ref reached (Eq. 2) [N]
float64 max_zmp_offset                    # largest ZMP shift from the support-sole origin [m]
float64[] stage_durations                 # duration of stages 1..7 [s]
bool recorded                             # true when the trial was stored in the database

# What the safety-cost database knows about one material label.
string label                  # material label (the classifier's class name), e.g. "sponge"
bool known                    # false: never measured (unknown); distinct from a known cost of 0
float64 safety_cost           # c_s (Eq. 6) from the combined stiffness, or a manual override [-]
float64 stiffness             # combined subjective stiffness: median of the trials' k [N/m]; 0 when none
float64 stiffness_spread      # robust spread of the trials' k: 1.4826 * median absolute deviation [N/m]
uint32 trial_count            # number of ascertainment trials combined
bool manual                   # true when safety_cost was set by hand (it then overrides the trials)
time first_update             # wall time of the first trial or setting
time last_update              # wall time of the latest trial or setting

# One move of the foothold ascertainment motion for the robot-side balancer (the controller host's
# ForceBalancer and stance mode), applied at header.stamp on the robot's clock. The motion generator
# (node foothold_ascertainment) sends each move ahead of time, so its own rate or latency does not
# shift the press (docs/ascertainment.md). A newer command supersedes queued ones at or after its time.
std_msgs/Header header                  # stamp: when the move begins (0 or past: now); frame: of stance's targets
bool has_stance                         # apply `stance`
safe_locomotion/StanceCommand stance    # the stance target of the move (its own header is ignored)
bool has_balancer                       # apply phase/method/...
uint8 IDLE=0                            # no COG offset (the balancer's abort cleared)
uint8 PRESS=1                           # stepping on, wait, check: Eq. 1-2 act, the guards watch
uint8 RELEASE=2                         # stepping off without K: f_ref linearly to 0 over release_time
uint8 phase
uint8 POSITION_AND_FORCE=0              # section III-B method 3 (the paper's)
uint8 POSITION_ONLY=1                   # method 1: reference position command
uint8 FORCE_ONLY=2                      # method 2: reference force command
uint8 method
float64 reference_force                 # FORCE_ONLY's f_ref [N]; 0 = the balancer's force_only_reference
float64 release_time                    # RELEASE: f_ref to 0 over this [s], in [0, 60]
# PRESS only: the balancer's parameters for this press (the generator's configuration, validated by
# the host, Eq. 4 included; refused as a whole when invalid). Arrays: forward, backward, sideways.
bool has_parameters
float64 gain                            # K of Eq. 2 per update [-]
float64 update_rate                     # Eq. 2 updates per second [Hz]
float64 max_force                       # f_ref^max (Eq. 3); stepping on stops there [N]
float64 contact_threshold               # F_th [N]
float64 stepping_amount                 # reference stepping amount of the guard [m]
float64 stepping_tolerance              # [m]
float64[3] zmp_limit                    # x_Z^lim (Eq. 4) [m]
float64[3] front_margin                 # x_f^mgn [m]
float64[3] rear_margin                  # x_r^mgn [m]
float64[3] max_stride                   # x_s^max (Eq. 3) [m]

# One foothold of a biped: where a sole is (or will be) placed, and what it stands on.
# The frame is the header of the enclosing message (FootstepArray, service request).

uint8 LEFT=0
uint8 RIGHT=1

uint8 leg                          # LEFT or RIGHT
geometry_msgs/Pose pose            # sole frame (l_sole / r_sole): centre of the sole's bottom face, x forward, z up [m]
geometry_msgs/Vector3 dimensions   # sole size: x length, y width, z thickness [m]
string material                    # material label under the sole ("" when not labelled)
float64 safety_cost                # c_s (Eq. 6) the planner used for this foothold [-]; the configured unknown cost when unknown
bool known                         # true when the material's safety cost came from the database; false: never ascertained
float64 swing_height               # apex of the swing sole above the higher of its start and target [m], in (0, 0.25]; 0 = the walking controller's default
float64 step_time                  # duration of this step, single plus double support [s], in (0, 10]; 0 = the request's or controller's default

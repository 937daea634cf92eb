# Outcome of a service call or action: a machine-readable code and a human-readable message.
# Every response and action result of safe_locomotion carries one.

# --- general ---
uint8 OK=0                        # the request was carried out
uint8 INVALID_ARGUMENT=1          # NaN/Inf, empty label, negative stiffness, malformed message
uint8 UNKNOWN_FRAME=2             # tf cannot transform the given frame
uint8 NOT_FOUND=3                 # the named item (label, file, trial) does not exist
uint8 STORAGE_ERROR=4             # the database or a file could not be read or written
uint8 CONFIRMATION_REQUIRED=5     # a destructive request lacked its confirmation field
uint8 BUSY=6                      # another long operation is running
uint8 PREEMPTED=7                 # an action was cancelled by its client
uint8 INTERNAL_ERROR=8            # a bug: please report it with the message
uint8 TIMEOUT=9                   # a time limit elapsed before any usable result
# --- footstep planning ---
uint8 EMPTY_MAP=20                # the terrain map holds no cell yet
uint8 START_OFF_MAP=21            # a start foot lies outside the map
uint8 START_UNSUPPORTED=22        # a start foot is not supported by the terrain
uint8 GOAL_OFF_MAP=23             # the goal lies outside the map
uint8 GOAL_IN_OBSTACLE=24         # no foothold pair at the goal is steppable
uint8 NO_PATH=25                  # the search space is exhausted: the goal is unreachable
uint8 PARTIAL_PLAN=26             # a limit was hit: the best partial plan is returned
# --- foothold ascertainment and stiffness (Eq. 5) ---
uint8 NO_CONTACT=40               # F_z never rose above the contact threshold F_th
uint8 NOT_CONVERGED=41            # F_z or P_z did not settle within the check window
uint8 NONPOSITIVE_DISPLACEMENT=42 # the stepping amount dP_z was <= 0: no stiffness can be computed
uint8 STEPPING_LIMIT=43           # stepping on stopped: actual stepping amount departed from the reference
uint8 BALANCE_LIMIT=44            # the ZMP would leave the support sole (Eq. 3-4 limit)
uint8 FOOTHOLD_COLLAPSED=45       # the foothold gave way (or slid) under the pressing sole
uint8 SENSOR_TIMEOUT=46           # the F/T stream of the pressing foot stopped
# --- walking / simulation ---
uint8 FALL_DETECTED=60            # the robot fell (waist height or tilt out of bounds)
uint8 UNREACHABLE_STEP=61         # a footstep is outside the leg's kinematic range
uint8 ROBOT_NOT_READY=62          # the robot/simulator is not running or not standing

uint8 code
string message

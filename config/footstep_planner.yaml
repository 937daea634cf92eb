# Parameters of the footstep planner (core library and the footstep_planner node's private
# namespace). Every key is optional; the values below are the defaults.

# --- cost (paper Eq. 9: g = g_parent + 1 + w_s * s) and heuristic (Eq. 10) ---
safety_weight: 1.0          # w_s [-], >= 0; 0 plans on step count only
heuristic: dijkstra         # dijkstra (admissible: optimal plans) | paper (Eq. 10 literally) | step (Eq. 10 without the safety sum) | none
heuristic_weight: 1.0       # epsilon >= 1 of weighted A*; the plan costs at most epsilon x optimal (dijkstra mode)
stale_heuristic_weight: 1.05  # epsilon (at least) while the heuristic is kept across a cost rise or a map change that made nothing cheaper (its values may lie below the new cost-to-go); in [1, 2], 1 keeps plans optimal
stale_expansion_budget: 5000  # expansions a search on a kept heuristic may take before the heuristic is rebuilt on the current terrain and the search starts again; a rise on the last plan's own footholds past the stale bound rebuilds it at once; 0 = always keep
max_safety_cost: 10.0       # c_max: footholds whose safety cost exceeds it are never used [-]
heuristic_resolution: 0.1   # cell of the heuristic's backward Dijkstra grid [m], in [0.02, 1]
lattice_resolution: 0.02    # cell of the lattice-level backward Dijkstra (exact step bound) [m]; 0 = off, else in [0.02, 1]

# --- footholds (sole query) ---
support_tolerance: 0.015    # a cell supports the sole when within this of the sole plane [m]
min_supported_fraction: 1.0 # share of the sole area that must be supported (0, 1]; the whole sole: on a soft foothold the CoP needs all of it
max_tilt: 0.26              # largest sole plane tilt [rad]
max_roughness: 0.02         # largest height deviation under the sole [m]
obstacle_margin: 0.02       # a foothold keeps this far from anything higher than it (block edges, debris), for landing errors [m], in [0, 0.2]
min_label_confidence: 0.5   # cells with less label confidence count as unknown [0, 1]
unknown_fraction: 0.2       # a foothold is unknown when this share of its supporting cells is unknown (0, 1]
unknown_cost: 0.0           # safety cost assumed for unknown footholds [-]; the paper's default safety cost is 0
avoid_free_objects: false   # true: never step on free (movable) objects (scenario maps know them)

# --- lattice ---
heading_count: 36           # discrete sole headings; 36 (10 deg) makes the +-20 deg turns exact

# --- goal: both feet within tolerance of the goal stance (the last foot within tolerance, the
# closing step exactly on the other goal foot) ---
goal_position_tolerance: 0.05  # [m]
goal_yaw_tolerance: 0.1        # [rad]; just over half a 10 deg heading bin: both final feet at the lattice headings nearest the goal heading

# --- limits per request (a request's 0 means these) ---
time_limit: 1.0             # [s]; bounds the whole request, the heuristic included (half of it at most for its lattice search)
max_expansions: 200000
max_steps: 100

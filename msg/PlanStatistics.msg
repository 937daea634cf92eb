# How a footstep plan was found.
uint32 expansions           # A* nodes expanded
uint32 generated            # successor nodes generated
float64 path_cost           # g of the goal node (Eq. 9) [-]
float64 suboptimality_bound # cost is at most this factor above optimal (1 = optimal) [-]
string heuristic            # heuristic mode used ("paper", "dijkstra", ...)
float64 time_total          # wall time of the request [s]
float64 time_terrain        # of which terrain/sole queries [s]
float64 time_safety         # of which safety-cost lookups [s]
float64 time_search         # of which open/closed-list work [s]

# The whole safety-cost table. Published latched by safety_cost_db on every change.
std_msgs/Header header                    # stamp: time of the change
safe_locomotion/MaterialCost[] materials  # one entry per material in the database, sorted by label
float64 weight                            # w of Eq. 6 used for the costs [-]
float64 stiffness_offset                  # k_off of Eq. 6 used for the costs [N/m]

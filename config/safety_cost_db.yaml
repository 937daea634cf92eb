# Parameters of the safety_cost_db node (all private: ~name). Units in brackets.

# SQLite database file. Default (when unset): $ROS_HOME/safe_locomotion/safety_costs.db, whose
# directory is created; a path given here must be in an existing directory.
# database_path: /path/to/safety_costs.db

# Eq. 6, c_s = max(0, -w ln(k / k_off)); defaults are the paper's Table II.
weight: 5.0              # w [-], > 0
stiffness_offset: 4.5e4  # k_off [N/m], > 0: stiffness at and above which a foothold costs nothing

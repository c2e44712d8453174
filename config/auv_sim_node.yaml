# Private parameters of auv_sim_node (doc/simulator.md); the vehicle's own
# are in config/auv_sim.yaml, the file ~vehicle names. Every one is
# optional; any other private parameter stops the node at start.
# launch/sim.launch (and so mission.launch and fleet.launch) loads this
# file, then sets the paths and the arguments it is given.
# Paths: absolute; "the package's" means ros::package::getPath("nmr_deliberation").

# Mission file: waypoints and transects (the decision node reads the same
# one). Default: the package's config/missions/two_transects.yaml.
# mission: /path/to/mission.yaml

# Scenario file: the faults and events injected, config/scenarios/*.yaml.
# Default: "" (none).
# scenario: /path/to/scenario.yaml

# Vehicle file: kinematics, localisation, energy (config/auv_sim.yaml).
# Default: the package's config/auv_sim.yaml.
# vehicle: /path/to/auv_sim.yaml

# Simulated seconds per wall second: the pace of /clock when this node
# publishes it; unused when it follows another's. Unit: s/s. Default: 1.0.
# Must be > 0.
time_scale: 1.0

# Simulated time one iteration of the loop advances (and the period of
# /clock). Unit: s. Default: 0.05. Must be > 0 and at most 1.
step: 0.05

# Simulated time between two publications of skill_layer/resources and
# skill_layer/data. Unit: s. Default: 0.2. Must be > 0.
publish_period: 0.2

# true: this node owns simulated time and publishes /clock; false: it
# publishes none and steps to follow the /clock of another node (needs
# /use_sim_time). One clock per ROS graph (doc/fleet.md). Default: true.
publish_clock: true

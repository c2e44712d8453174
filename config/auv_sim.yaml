# Parameters of the simulated AUV (auv_sim_node, param ~vehicle). Every key
# is required; an unknown key, a missing one or a non-positive speed stops
# the node at start with the file, line and field.

# Kinematics
cruise_speed: 1.5            # m/s, horizontal speed of move_to, go_home, go_boat
transect_speed: 1.0          # m/s, horizontal speed while filming a transect
dive_rate: 0.5               # m/s, descent speed of dive
surface_rate: 0.5            # m/s, ascent speed of surface, go_home, go_boat
float_rate: 0.2              # m/s, passive ascent without propulsion (shut down, motors failed)
survey_depth: 5.0            # m, depth reached by dive
surface_depth: 0.1           # m, at or above this depth (and not moving) the vehicle is at the surface
place_tolerance: 1.0         # m, horizontal radius within which `place` names a waypoint

# Localisation
usbl_min_depth: 0.5          # m, the USBL needs the vehicle deeper than this
usbl_range: 200.0            # m, the USBL reaches this far from the boat waypoint (3-D)
gps_precision: 1.0           # m, localization_precision while the GPS is captured
usbl_precision: 3.0          # m, localization_precision while the USBL is captured
precision_growth: 0.3        # m/s, growth of localization_precision without any fix
initial_precision: 50.0      # m, localization_precision before the first fix
localization_threshold: 10.0 # m, `localization` is precise below this, imprecise at or above

# Energy (battery in percent of full charge)
battery_initial: 100.0       # %, charge at start (a scenario's initial.battery overrides it)
drain_per_metre: 0.05        # %/m, per metre travelled (3-D) while moving
drain_per_second: 0.02       # %/s, while not moving (hotel load)
camera_drain_per_second: 0.01  # %/s, extra while the camera is on

# Skills
camera_switch_time: 1.0      # s, duration of camera_on and camera_off

# Scenario for the simulated AUV (auv_sim_node, param ~scenario).
# Format: `description:` (text), `initial:` {battery: %, place: WAYPOINT,
# vertical_mode: surface|underwater} (optional), and `faults:` a list of
# {at: SIM_SECONDS, fault: NAME, ...} or
# {when_skill_starts: "SKILL_TERM", after: SECONDS, fault: NAME, ...}.
# Faults: usbl_loss [duration], gps_failure [duration],
# localization_drift rate [duration], sensor_failure sensor, water_ingress,
# battery_drop to, skill_failure skill, camera_failure, motor_failure,
# silence duration, status_loss duration. See doc/simulator.md.
description: >
  The GPS never works; the vehicle starts at the surface at home, so neither
  the GPS nor the USBL is ever captured.
initial:
  place: home
  vertical_mode: surface
faults:
  - {at: 0, fault: gps_failure}

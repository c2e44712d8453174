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
  The run of the paper (section V-A). The USBL is lost 5 s after the second
  transect starts; the localisation precision then grows past the threshold
  mid-transect, so the transect is cancelled and the vehicle goes home.
faults:
  - when_skill_starts: "do_transect(t2_start,t2_end)"
    after: 5
    fault: usbl_loss

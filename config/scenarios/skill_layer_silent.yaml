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
  The skill layer goes silent for 60 s, 10 s into the first transect: no
  resource, datum or status is published meanwhile (the clock goes on).
faults:
  - when_skill_starts: "do_transect(t1_start,t1_end)"
    after: 10
    fault: silence
    duration: 60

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
  The paper's run (paper_run.yaml) with the first 4 s of statuses of three
  skills lost: the RUNNING of the move to the first transect, of the dive
  and of the first transect, and the periodic reports that follow, never
  reach the decision node. Resources and data go on. The node must neither
  drop these triggers nor interrupt the skills: the skill sequence is the
  paper's, with no other execution.
faults:
  - when_skill_starts: "move_to(home,t1_start)"
    after: 0
    fault: status_loss
    duration: 4
  - when_skill_starts: "dive"
    after: 0
    fault: status_loss
    duration: 4
  - when_skill_starts: "do_transect(t1_start,t1_end)"
    after: 0
    fault: status_loss
    duration: 4
  - when_skill_starts: "do_transect(t2_start,t2_end)"
    after: 5
    fault: usbl_loss

# A small skill-layer contract for nmr_check's agreement test
# (test/unit/tools/check_cli_test.py): its space is small enough for
# --brute-force to evaluate every case.
name: small

resources:
  sensor:
    states: [ok, failure]
    meaning: a safety sensor
  mode:
    states: [surface, underwater]
    meaning: where the vehicle is in the water column

data:
  battery:
    unit: percent
    min: 0
    max: 100
    meaning: charge

skills:
  dive:
    parameters: []
    meaning: descend
  surface:
    parameters: []
    meaning: ascend
  shut_down:
    parameters: []
    meaning: stop

skill_statuses: [success, failure]

decision_failure_causes:
  - unsolvable
  - inconsistent_observations

literals:
  - form: resource(R, S)
    produced_by: observation
    cases: one_per_first_argument
    args: [resource, state]
    meaning: resource R's latest state is S
  - form: data(D, V)
    produced_by: observation
    cases: one_per_first_argument
    args: [datum, number]
    meaning: datum D's latest value
  - form: failed(A)
    produced_by: observation
    args: [skill]
    meaning: skill A has failed at least once
  - form: waypoint(W)
    produced_by: mission
    args: [waypoint]
    meaning: a waypoint of the mission
  - form: next_action(A)
    produced_by: cycle_adds
    args: [skill]
    meaning: the plan's first step
  - form: decision_failure(C)
    produced_by: cycle_adds
    args: [cause]
    meaning: the cycle could not decide
  - form: do_safe(A)
    produced_by: cycle_reads
    args: [skill]
    meaning: execute skill A now

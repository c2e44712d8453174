# The skill-layer contract of the AUV (README.md, "Skill layer contract"), as
# data: what the skill layer publishes and accepts, the literals the decision
# node's observation store turns it into, the mission facts, and what the
# decision cycle adds to W and reads from the extension.
#
# Read by src/contract/contract.cpp (nmr_contract); test/unit/contract/
# checks it against the simulated AUV and pddl/auv_domain.pddl, and
# nmr_lint and nmr_check read it. Every key is required unless marked
# optional; an unknown key is an error naming the file and line.
name: auv

# Topic names are relative to the nodes' namespace (doc/fleet.md): in
# namespace /auv1, skill_layer/resources is /auv1/skill_layer/resources.

# Finite-state machines, published on skill_layer/resources. A resource
# with `waypoints: true` also takes each waypoint name of the mission.
resources:
  gps:
    states: [captured, not_captured]
    meaning: a GPS fix, only at the surface
  usbl:
    states: [captured, not_captured]
    meaning: an acoustic fix, underwater within range of the boat
  localization:
    states: [precise, imprecise]
    meaning: precision against the skill layer's threshold
  camera:
    states: [off, on, failure]
    meaning: the survey camera
  vertical_mode:
    states: [surface, diving, underwater, surfacing]
    meaning: where the vehicle is in the water column
  motors:
    states: [idle, running, failure]
    meaning: propulsion
  temperature_sensor:
    states: [ok, failure]
    meaning: a safety sensor
  pressure_sensor:
    states: [ok, failure]
    meaning: a safety sensor
  leak_sensor:
    states: [ok, failure]
    meaning: a safety sensor (the water-ingress detector itself)
  water_ingress:
    states: [dry, detected]
    meaning: water inside the hull
  place:
    states: [in_transit]
    waypoints: true
    meaning: the waypoint the vehicle is at, or in_transit between two

# Numbers, published on skill_layer/data. `components` (optional) names the
# numbers of a datum with several (data/4 for three); a datum without is one
# number (data/2). `min` and `max` (optional) bound every component.
data:
  position:
    components: [x, y, z]
    unit: m
    min: -100000
    max: 100000
    meaning: x east, y north, z depth (0 at the surface)
  battery:
    unit: percent
    min: 0
    max: 100
    meaning: charge, in percent of full
  localization_precision:
    unit: m
    min: 0
    max: 100000
    meaning: estimated position error

# Skills the skill layer runs on skill_layer/trigger; the PDDL domain has
# one action of the same name and parameter count per skill. Each parameter
# is a waypoint of the mission.
skills:
  move_to:
    parameters: [from, to]
    meaning: travel to `to` at the current depth
  dive:
    parameters: []
    meaning: descend to the survey depth
  surface:
    parameters: []
    meaning: ascend to the surface
  camera_on:
    parameters: []
    meaning: switch the camera on
  camera_off:
    parameters: []
    meaning: switch the camera off
  do_transect:
    parameters: [a, b]
    meaning: film along the transect from `a` to `b`
  go_home:
    parameters: []
    meaning: surface if needed, then travel home at the surface
  go_boat:
    parameters: []
    meaning: surface if needed, then travel to the boat at the surface
  shut_down:
    parameters: []
    meaning: stop motors and camera; every later skill fails
  hold:
    parameters: []
    meaning: keep station until interrupted (never succeeds by itself)

# Statuses of a triggered skill on skill_layer/status, as skill/2 writes them.
skill_statuses: [running, success, failure, interrupted]

# The causes decision_failure/1 carries.
decision_failure_causes:
  - planner_failed
  - planner_timeout
  - unsolvable
  - inconsistent_observations
  - no_verified_action
  - skill_layer_silent
  - no_skill_status

# The literal forms, by who produces them:
#   observation: the observation store, every cycle (W_obs);
#   mission:     the mission file, static facts;
#   cycle_adds:  the decision cycle, added to W for one request;
#   cycle_reads: what the cycle reads from the extension (outputs of Δ).
# `args` gives each argument's kind: resource, state (of the resource
# before it), datum, number, skill (a skill term), status, waypoint, cause,
# or any (a literal of the theory's own vocabulary). `cases` (optional) says
# which instances can hold together, for nmr_check's space of cases:
# one_per_first_argument (one state per resource, one value per datum),
# at_most_one, any_subset (the default for observations), one_per_request
# (one literal of all the cycle_adds forms together, their default), fixed
# (mission facts and outputs, their default).
literals:
  - form: resource(R, S)
    produced_by: observation
    cases: one_per_first_argument
    args: [resource, state]
    meaning: resource R's latest state is S (absent once older than max_observation_age)
  - form: was(R, S)
    produced_by: observation
    cases: any_subset
    args: [resource, state]
    meaning: R has been seen in state S at least once since the node started
  - form: data(D, V)
    produced_by: observation
    cases: one_per_first_argument
    args: [datum, number]
    meaning: datum D's latest value, a datum of one number (absent once stale)
  - form: data(D, X, Y, Z)
    produced_by: observation
    cases: one_per_first_argument
    args: [datum, number, number, number]
    meaning: the same for a datum of three numbers (position)
  - form: skill(A, Status)
    produced_by: observation
    cases: at_most_one
    args: [skill, status]
    meaning: the latest triggered skill A and its status
  - form: succeeded(A)
    produced_by: observation
    args: [skill]
    meaning: skill A has finished with success at least once
  - form: failed(A)
    produced_by: observation
    args: [skill]
    meaning: skill A has failed at least once
  - form: waypoint(W)
    produced_by: mission
    args: [waypoint]
    meaning: W is a waypoint of the mission
  - form: transect(A, B)
    produced_by: mission
    args: [waypoint, waypoint]
    meaning: a transect from A to B, in mission order
  - form: waypoint_at(W, X, Y, Z)
    produced_by: mission
    args: [waypoint, number, number, number]
    meaning: waypoint W's coordinates (m, 0.1 m)
  - form: next_action(A)
    produced_by: cycle_adds
    args: [skill]
    meaning: the plan's first step, for its verification
  - form: decision_failure(C)
    produced_by: cycle_adds
    args: [cause]
    meaning: the cycle could not decide, for cause C
  - form: do_safe(A)
    produced_by: cycle_reads
    args: [skill]
    meaning: execute skill A now
  - form: goal(X)
    produced_by: cycle_reads
    args: [any]
    meaning: X is a goal of the PDDL problem

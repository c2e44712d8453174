# Private parameters of decision_node (doc/decision_node.md).
# Every one is optional; any other private parameter stops the node at
# start. launch/decision.launch and launch/mission.launch load this file.
# Paths: absolute; "the package's" means ros::package::getPath("nmr_deliberation").

# Decision cycles per second, in ROS time (simulated time under
# /use_sim_time). Unit: Hz. Default: 1.0. Must be > 0.
rate: 1.0

# Folder of the theory's rule files: every .pl in it, loaded in file-name
# order (the order is the defaults' priority). Default: the package's
# rules/auv.
# rules_dir: /path/to/rules/auv

# Folder of the default-logic engine's own Prolog modules. Default: the
# package's rules/nmr.
# nmr_dir: /path/to/rules/nmr

# PDDL domain: its predicates decide which state literals enter the
# problem's :init; the planner reads it as {domain}. Default: the package's
# pddl/auv_domain.pddl.
# domain: /path/to/auv_domain.pddl

# Mission file (waypoints = the problem's objects, transects). Default: the
# package's config/missions/two_transects.yaml.
# mission: /path/to/mission.yaml

# The planner, as an argv split on blanks (no shell): {domain} and
# {problem} are replaced by the domain's and the cycle's problem file's
# absolute paths; a first word "ffplan" is the package's built ffplan; a
# first word without '/' is looked up on PATH. Default:
# "ffplan -o {domain} -f {problem}".
planner_command: "ffplan -o {domain} -f {problem}"

# How the planner runs: "session" starts ffplan_serve (built next to the
# package's ffplan) once and sends it one problem per cycle, parsed afresh
# each time, saving a program start per cycle; "process" starts the planner
# command anew every cycle. "session" needs planner_command to start with
# the package's ffplan; any other planner runs as "process". Default: ""
# (session for the package's ffplan when ffplan_serve is next to it,
# process otherwise). Must be "", "session" or "process".
planner_mode: ""

# Wall time the planner may run before it is killed (the cycle then falls
# back with cause planner_timeout). Unit: s. Default: 1.0. Must be > 0.
planner_timeout: 1.0

# Resources and data older than this are absent from W_obs (unknown), so
# that the defaults speak for them; none fresh at all is the fallback
# skill_layer_silent. Unit: s (ROS time). Default: 3.0. Must be > 0.
max_observation_age: 3.0

# A trigger that has no status (RUNNING or any other) this long after it
# was sent is sent once more with the same id (the skill layer takes a
# repeated id for a repeat, so a running skill goes on); one that has none
# this long after that is given up: W_obs no longer says it runs, and the
# cycle is the fallback decision_failure(no_skill_status) unless a safety
# action applies. Until then it counts as running. Unit: s (ROS time).
# Default: 3.0. Must be > 0.
status_timeout: 3.0

# Both waits of status_timeout also last at least this long in wall time:
# at time scale 20, 3 s of simulated time is 0.15 s, less than a loaded
# machine may take to run the skill layer and deliver its status, and a
# trigger whose status was merely late was sent again. Unit: s (wall).
# Default: 1.0. Must be >= 0 (0: ROS time alone counts).
status_timeout_wall: 1.0

# The skill-layer contract (config/contract/*.yaml): the resources and the
# states the node accepts. A resource it does not list is ignored (no
# resource/2, no was/2; WARN once per name); a state it does not list for a
# resource leaves that resource out of W_obs until a listed state arrives
# (WARN once per resource and state). A resource with `waypoints: true`
# also takes every waypoint of ~mission. "": every resource and state is
# accepted. Default: the package's config/contract/auv.yaml.
# contract: /path/to/contract.yaml

# File the Decision records are appended to, one JSON line per cycle; its
# folder must exist. Empty: no trace. Default: "".
trace_file: ""

# Size at which the trace file rotates: the full file is renamed to
# <trace_file>.1 (replacing an older one) and a new one begun, so that the
# trace takes at most about twice this on disk (a cycle's record is about
# 5.5 kB: 100 MB is about 5 hours at 1 Hz). 0: no limit. Unit: MB
# (10^6 bytes). Default: 100. Must be >= 0.
trace_max_size: 100.0

# Number of latest cycles over which /diagnostics reports each stage's
# mean and 99th percentile. Unit: cycles. Default: 60. Must be >= 1.
diagnostics_window: 60

# Wall time without ROS time advancing (under /use_sim_time: /clock
# stopped) after which the node reports the stall: an ERROR in the log and
# on /diagnostics every period of this length, no cycle and no trigger (the
# last trigger sent stays in force) until time advances again. Time going
# backwards (a simulator restarted) is reported at once and drops the
# readings and trigger times of the old timeline. Unit: s (wall). Default:
# 3.0. Must be > 0.
clock_timeout: 3.0

# Consecutive fallback cycles after which /diagnostics reports ERROR rather
# than WARN (a single fallback, e.g. one planner timeout, is a transient).
# Unit: cycles. Default: 5. Must be >= 1.
fallback_error_cycles: 5
# Reload the theory when a .pl file of rules_dir is written, created,
# removed or renamed: once the folder has been quiet for 0.5 s, it is
# reloaded as ~reload_rules does (checked first; a theory that fails leaves
# the one in force). Default: false.
watch_rules: false

# A new theory (~reload_rules, ~watch_rules) is evaluated by nmr_eval, in a
# child process, on the W_obs of this many latest cycles (and loaded alone
# before the first cycle) before it replaces the one in force. Unit:
# cycles. Default: 5. Must be >= 1.
reload_check_cycles: 5

# Wall time one of those evaluations may take before it is killed and the
# new theory rejected. Unit: s. Default: 10.0. Must be > 0.
reload_timeout: 10.0

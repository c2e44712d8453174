"""Reading a mission's records and writing its timeline as text.

The decision node's trace (~trace_file) holds one JSON object per cycle whose
keys are the fields of nmr_deliberation/Decision (msg/Decision.msg), with
`stamp` in seconds of simulated time, and one per change of the theory in
force ("kind": "theory_change"). mission_monitor writes the skill
statuses, one JSON object per status: stamp, id, skill, args, status, reason.
"""

import json
import os
import re
import time

# Functors of the extension's literals that the timeline always shows: the
# theory's situation assessment, safety orders and failures of the cycle.
KEY_FUNCTORS = (
    "localized", "enough_energy", "battery_critical", "safety_sensor_failure",
    "water_ingress", "motors_failed", "camera_failed", "stopped", "do_safe",
    "decision_failure",
)
# Static facts the mission file adds every cycle: never news.
MISSION_FUNCTORS = ("waypoint", "transect", "distance")


def read_jsonl(path):
    """The JSON objects of a JSON-lines file, skipping a truncated last line."""
    records = []
    with open(path) as stream:
        for number, line in enumerate(stream, 1):
            line = line.strip()
            if not line:
                continue
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError as error:
                raise ValueError("%s:%d: not JSON: %s" % (path, number, error))
    return records


def is_theory_change(record):
    """A line of the trace that records a reload or rollback of the rules,
    not a decision cycle."""
    return record.get("kind") == "theory_change"


def theory_change_text(record):
    """One line for a reload or rollback of the rules."""
    event = record.get("event", "")
    where = (" of " + record["rules_dir"]) if record.get("rules_dir") else ""
    if record.get("ok"):
        return "theory: %s%s at t=%.1f s: %s in force (was %s)" % (
            event, where, float(record.get("stamp", 0.0)),
            record.get("new_hash", ""), record.get("old_hash", ""))
    errors = record.get("errors", [])
    return "theory: %s%s at t=%.1f s refused: %s; %s stays" % (
        event, where, float(record.get("stamp", 0.0)),
        errors[0] if errors else "no reason given", record.get("old_hash", ""))


def functor(literal):
    """The predicate name of a literal, without its negation: ~at(x) -> at."""
    name = literal.lstrip("~").strip()
    return name.split("(", 1)[0]


def term(action, args):
    return "%s(%s)" % (action, ",".join(args)) if args else action


def is_datum(literal):
    return functor(literal) == "data"


def _round(values):
    """'99.48799,0.0' -> '99.5,0.0': one decimal for display."""
    out = []
    for value in values.split(","):
        try:
            out.append("%.1f" % float(value))
        except ValueError:
            out.append(value.strip())
    return ",".join(out)


def split_observations(observations):
    """(literals without data, {datum: value text}) of one cycle's W_obs."""
    facts, data = set(), {}
    for literal in observations:
        if is_datum(literal):
            inner = literal[literal.index("(") + 1:literal.rindex(")")]
            name, _, value = inner.partition(",")
            data[name.strip()] = _round(value.strip())
        elif functor(literal) not in MISSION_FUNCTORS:
            facts.add(literal)
    return facts, data


_DECIMAL = re.compile(r"[(,]\s*-?[0-9]+\.[0-9]")


def derived_literals(record):
    """The extension's literals that are neither W_obs, nor mission facts,
    nor copies of data values (a literal with a decimal argument, such as
    battery(87.25), changes every cycle: the data line shows it)."""
    observed = set(record.get("observations", []))
    return [literal for literal in record.get("extension", [])
            if literal not in observed
            and functor(literal) not in MISSION_FUNCTORS
            and functor(literal) != "goal"
            and not _DECIMAL.search(literal)]


def key_literals(record):
    return [literal for literal in derived_literals(record)
            if functor(literal) in KEY_FUNCTORS]


def diff(before, after):
    added = sorted(set(after) - set(before))
    removed = sorted(set(before) - set(after))
    return ["+" + literal for literal in added] + \
        ["-" + literal for literal in removed]


def _short(values, limit=6):
    values = list(values)
    if len(values) <= limit:
        return " ".join(values)
    return " ".join(values[:limit]) + " (+%d more)" % (len(values) - limit)


class TimelinePrinter:
    """Turns Decision records into readable lines, one block per cycle in
    which something changed; runs of unchanged cycles collapse into one."""

    def __init__(self, write):
        self.write = write
        self.previous = None
        self.quiet = []  # unchanged cycles not printed yet

    def header(self):
        self.write("cycle   time(s)  outcome           action"
                   "                          why")

    def _flush_quiet(self):
        if not self.quiet:
            return
        first, last = self.quiet[0], self.quiet[-1]
        cycles = ("cycle %d" % first["cycle"] if first is last else
                  "cycles %d-%d" % (first["cycle"], last["cycle"]))
        self.write("        ... %s (to t=%.1f s): %s %s" % (
            cycles, float(last.get("stamp", 0.0)), last.get("outcome", ""),
            term(last.get("action", ""), last.get("action_args", []))))
        self.quiet = []

    def add(self, record):
        if is_theory_change(record):
            self._flush_quiet()
            self.write("        " + theory_change_text(record))
            return
        facts, data = split_observations(record.get("observations", []))
        derived = derived_literals(record)
        goals = record.get("goals", [])
        action = term(record.get("action", ""), record.get("action_args", []))
        if self.previous is None:
            observed_change = sorted(facts)
            derived_change = []  # the theory's static facts: no news
            goals_changed = True
            decision_changed = True
        else:
            prev_facts, _ = split_observations(self.previous["observations"])
            observed_change = diff(prev_facts, facts)
            derived_change = diff(derived_literals(self.previous), derived)
            goals_changed = goals != self.previous.get("goals", [])
            same_action = action == term(self.previous.get("action", ""),
                                         self.previous.get("action_args", []))
            # Going on with the skill just triggered is no news.
            continued = (same_action and record.get("outcome") == "continue")
            decision_changed = (
                record.get("trigger_id", 0) != 0 or not same_action or
                (record.get("outcome") != self.previous.get("outcome") and
                 not continued))
        previous = self.previous
        self.previous = record
        if not (observed_change or derived_change or goals_changed or
                decision_changed):
            self.quiet.append(record)
            return
        self._flush_quiet()
        why = record.get("reason", "")
        if record.get("fallback_cause"):
            why += " [decision_failure(%s)]" % record["fallback_cause"]
        self.write("%5d  %8.1f  %-16s  %-30s  %s" % (
            record.get("cycle", 0), float(record.get("stamp", 0.0)),
            record.get("outcome", ""), action or "-", why))
        if record.get("inconsistent"):
            self.write("        INCONSISTENT observations: " +
                       record.get("conflict", ""))
        if observed_change:
            self.write("        observed: " + _short(observed_change, 8))
        if data:
            self.write("        data:     " + "  ".join(
                "%s=%s" % item for item in sorted(data.items())))
        if derived_change:
            self.write("        derived:  " + _short(derived_change, 8))
        key = key_literals(record)
        if key and (previous is None or key != key_literals(previous)):
            self.write("        key:      " + _short(key, 8))
        if goals_changed:
            self.write("        goals:    " + (_short(goals, 8) or "(none)"))
        plan = record.get("plan", [])
        if plan and (previous is None or plan != previous.get("plan", [])):
            self.write("        plan:     " + _short(plan, 5))

    def finish(self):
        self._flush_quiet()


def follow_jsonl(path, alive, poll=0.1):
    """Yields the JSON objects of a file that another process appends to,
    until alive() turns false and the file holds no more complete lines."""
    while not os.path.exists(path):
        if not alive():
            return
        time.sleep(poll)
    with open(path) as stream:
        pending = ""
        while True:
            chunk = stream.readline()
            if chunk:
                pending += chunk
                if pending.endswith("\n"):
                    line, pending = pending.strip(), ""
                    if line:
                        yield json.loads(line)
                continue
            if not alive():
                rest = (pending + stream.read()).strip()
                for line in rest.splitlines():
                    if line.strip():
                        yield json.loads(line)
                return
            time.sleep(poll)


def skill_executions(statuses, end_time=None, records=()):
    """One entry per trigger id: skill term, start, end, final status.
    Statuses are mission_monitor's records (in arrival order). A skill whose
    RUNNING status was not received (it can be lost while the connections
    are made) starts at the stamp of the decision that sent its trigger,
    when `records` (the trace) holds it."""
    sent = {}
    for record in records:
        if record.get("trigger_id", 0) and record["trigger_id"] not in sent:
            sent[record["trigger_id"]] = float(record.get("stamp", 0.0))
    executions = {}
    for status in statuses:
        started = (float(status["stamp"]) if status["status"] == "running"
                   else sent.get(status["id"], float(status["stamp"])))
        entry = executions.setdefault(status["id"], {
            "id": status["id"], "skill": status["skill"],
            "term": term(status["skill"], status.get("args", [])),
            "start": started, "end": None,
            "status": "running", "reason": ""})
        entry["status"] = status["status"]
        entry["reason"] = status.get("reason", "")
        if status["status"] != "running":
            entry["end"] = float(status["stamp"])
    ordered = sorted(executions.values(), key=lambda e: e["id"])
    for entry in ordered:
        if entry["end"] is None:
            entry["end"] = end_time if end_time is not None else entry["start"]
    return ordered


def executions_from_trace(records):
    """Skill executions as the decision node saw them, when no status file
    exists: each trigger runs until the next one or the end of the trace;
    its status is unknown."""
    triggers = [r for r in records if r.get("trigger_id", 0)]
    end = float(records[-1]["stamp"]) if records else 0.0
    ordered = []
    for index, record in enumerate(triggers):
        stop = (float(triggers[index + 1]["stamp"])
                if index + 1 < len(triggers) else end)
        ordered.append({
            "id": record["trigger_id"], "skill": record["action"],
            "term": term(record["action"], record.get("action_args", [])),
            "start": float(record["stamp"]), "end": stop,
            "status": "triggered", "reason": record.get("reason", "")})
    return ordered

#!/usr/bin/python3
"""Tests of scripts/mission_report and its modules (mission_timeline,
plot_mission) on a small run written inline: no ROS master needed."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..",
                       "scripts")
sys.path.insert(0, SCRIPTS)

import mission_timeline  # noqa: E402

MISSION_FACTS = ["waypoint(home)", "waypoint(t2_start)",
                 "transect(t2_start,t2_end)"]


def cycle(number, localization, action, args, outcome, trigger_id=0,
          cause="", planning_ms=12.0):
    observations = ["resource(localization,%s)" % localization,
                    "data(battery,%.1f)" % (90.0 - number)] + MISSION_FACTS
    derived = ["localized" if localization == "precise" else "~localized"]
    goals = (["transect_done(t2_start,t2_end)", "at(home)"]
             if localization == "precise" else ["at(home)"])
    return {
        "cycle": number, "stamp": float(10 * number),
        "observations": observations,
        "extension": observations + derived +
        ["goal(%s)" % goal for goal in goals],
        "goals": goals, "plan": ["(%s)" % action], "outcome": outcome,
        "action": action, "action_args": args, "reason": "why %d" % number,
        "fallback_cause": cause, "trigger_id": trigger_id,
        "extension_ms": 2.0, "planning_ms": planning_ms,
        "verification_ms": 1.0, "inferences": 100,
    }


RUN = [
    cycle(1, "precise", "do_transect", ["t2_start", "t2_end"], "plan", 7),
    cycle(2, "precise", "do_transect", ["t2_start", "t2_end"], "continue"),
    cycle(3, "precise", "do_transect", ["t2_start", "t2_end"], "continue"),
    cycle(4, "precise", "do_transect", ["t2_start", "t2_end"], "continue"),
    cycle(5, "imprecise", "go_home", [], "plan", 8),
    cycle(6, "imprecise", "hold", [], "fallback", 9, "planner_timeout", 0.0),
]
STATUSES = [
    {"stamp": 10.0, "id": 7, "skill": "do_transect",
     "args": ["t2_start", "t2_end"], "status": "running", "reason": ""},
    {"stamp": 50.0, "id": 7, "skill": "do_transect",
     "args": ["t2_start", "t2_end"], "status": "interrupted",
     "reason": "interrupted by trigger 8"},
    {"stamp": 50.0, "id": 8, "skill": "go_home", "args": [],
     "status": "running", "reason": ""},
    {"stamp": 60.0, "id": 8, "skill": "go_home", "args": [],
     "status": "interrupted", "reason": ""},
    {"stamp": 60.0, "id": 9, "skill": "hold", "args": [],
     "status": "running", "reason": ""},
]


def write_jsonl(path, records):
    with open(path, "w") as stream:
        for record in records:
            stream.write(json.dumps(record) + "\n")


class TimelineTest(unittest.TestCase):
    def lines(self):
        lines = []
        printer = mission_timeline.TimelinePrinter(lines.append)
        for record in RUN:
            printer.add(record)
        printer.finish()
        return lines

    def test_unchanged_cycles_fold_into_one_line(self):
        lines = self.lines()
        self.assertIn("        ... cycles 2-4 (to t=40.0 s): continue "
                      "do_transect(t2_start,t2_end)", lines)
        self.assertFalse(any(line.startswith("    2 ") for line in lines))

    def test_changes_of_observations_and_extension_are_shown(self):
        text = "\n".join(self.lines())
        self.assertIn("observed: +resource(localization,imprecise) "
                      "-resource(localization,precise)", text)
        self.assertIn("derived:  +~localized -localized", text)
        self.assertIn("key:      ~localized", text)
        self.assertIn("goals:    at(home)", text)
        # Mission facts and data values are not news.
        self.assertNotIn("waypoint(home)", text)
        self.assertNotIn("+data(", text)

    def test_fallback_shows_its_cause(self):
        last = [l for l in self.lines() if l.startswith("    6 ")][0]
        self.assertIn("fallback", last)
        self.assertIn("hold", last)
        self.assertIn("[decision_failure(planner_timeout)]", last)

    def test_executions_keep_trigger_order_and_final_status(self):
        executions = mission_timeline.skill_executions(STATUSES, 70.0)
        self.assertEqual(
            [(e["term"], e["status"], e["start"], e["end"])
             for e in executions],
            [("do_transect(t2_start,t2_end)", "interrupted", 10.0, 50.0),
             ("go_home", "interrupted", 50.0, 60.0),
             ("hold", "running", 60.0, 70.0)])

    def test_a_lost_running_status_starts_at_the_trigger(self):
        statuses = [s for s in STATUSES
                    if not (s["id"] == 8 and s["status"] == "running")]
        executions = mission_timeline.skill_executions(statuses, 70.0, RUN)
        self.assertEqual((executions[1]["term"], executions[1]["start"]),
                         ("go_home", 50.0))

    def test_executions_from_a_trace_alone(self):
        executions = mission_timeline.executions_from_trace(RUN)
        self.assertEqual([(e["term"], e["start"], e["end"])
                          for e in executions],
                         [("do_transect(t2_start,t2_end)", 10.0, 50.0),
                          ("go_home", 50.0, 60.0), ("hold", 60.0, 60.0)])

    def test_a_truncated_line_is_an_error_naming_the_line(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "trace.jsonl")
            with open(path, "w") as stream:
                stream.write(json.dumps(RUN[0]) + "\n{\"cycle\": 2,\n")
            with self.assertRaisesRegex(ValueError, "trace.jsonl:2"):
                mission_timeline.read_jsonl(path)


RELOAD = {"kind": "theory_change", "stamp": 25.0, "event": "reload",
          "ok": True, "old_hash": "aaa", "new_hash": "bbb",
          "rules_dir": "/r", "files": ["/r/a.pl"], "errors": [],
          "after_cycle": 2}
REFUSED = dict(RELOAD, ok=False, new_hash="aaa",
               errors=["/r/a.pl:3: syntax error"])


class TheoryChangeTest(unittest.TestCase):
    def test_a_reload_is_a_line_of_its_own_not_a_cycle(self):
        lines = []
        printer = mission_timeline.TimelinePrinter(lines.append)
        for record in RUN[:3] + [RELOAD, REFUSED] + RUN[3:]:
            printer.add(record)
        printer.finish()
        self.assertIn("        theory: reload of /r at t=25.0 s: bbb in "
                      "force (was aaa)", lines)
        self.assertIn("        theory: reload of /r at t=25.0 s refused: "
                      "/r/a.pl:3: syntax error; aaa stays", lines)
        # The quiet cycles before it are told first.
        at = lines.index("        theory: reload of /r at t=25.0 s: bbb in "
                         "force (was aaa)")
        self.assertTrue(lines[at - 1].startswith("        ... cycles 2-3"))

    def test_the_report_counts_cycles_only(self):
        with tempfile.TemporaryDirectory() as folder:
            write_jsonl(os.path.join(folder, "trace.jsonl"),
                        RUN[:2] + [RELOAD] + RUN[2:])
            result = subprocess.run(
                [os.path.join(SCRIPTS, "mission_report"), "--no-plots",
                 folder], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                universal_newlines=True, check=False)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("6 decision cycles", result.stdout)
            self.assertIn("theory: reload of /r", result.stdout)


class ReportTest(unittest.TestCase):
    def test_report_prints_the_summary_and_draws_both_pictures(self):
        with tempfile.TemporaryDirectory() as folder:
            write_jsonl(os.path.join(folder, "trace.jsonl"), RUN)
            write_jsonl(os.path.join(folder, "skills.jsonl"), STATUSES)
            result = subprocess.run(
                [os.path.join(SCRIPTS, "mission_report"), folder],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                universal_newlines=True, check=False)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("6 decision cycles", result.stdout)
            self.assertRegex(result.stdout,
                             r"do_transect\(t2_start,t2_end\) +interrupted")
            for name in ("skills_timeline.png", "computation_time.png"):
                path = os.path.join(folder, name)
                self.assertTrue(os.path.exists(path), name)
                with open(path, "rb") as picture:
                    self.assertEqual(picture.read(8), b"\x89PNG\r\n\x1a\n")

    def test_follow_reads_to_the_end_once_the_process_is_gone(self):
        with tempfile.TemporaryDirectory() as folder:
            write_jsonl(os.path.join(folder, "trace.jsonl"), RUN)
            finished = subprocess.Popen(["true"])
            finished.wait()
            result = subprocess.run(
                [os.path.join(SCRIPTS, "mission_report"), "--follow",
                 str(finished.pid), "--no-plots", folder],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                universal_newlines=True, check=False, timeout=30)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("[decision_failure(planner_timeout)]", result.stdout)

    def test_no_trace_is_an_error(self):
        with tempfile.TemporaryDirectory() as folder:
            result = subprocess.run(
                [os.path.join(SCRIPTS, "mission_report"), folder],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                universal_newlines=True, check=False)
            self.assertEqual(result.returncode, 1)
            self.assertIn("no decision record", result.stderr)


if __name__ == "__main__":
    unittest.main()

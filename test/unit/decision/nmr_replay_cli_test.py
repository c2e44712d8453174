#!/usr/bin/env python3
"""Runs nmr_replay on a trace of the demo and checks its reports, exit codes
and errors.

usage: nmr_replay_cli_test.py NMR_REPLAY SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

NMR_REPLAY = None
SOURCE = None
# The cycles of the trace with skill(do_transect(t2_start,t2_end),running)
# in W_obs: the ones a rule on that literal changes.
T2_RUNNING = "skill(do_transect(t2_start,t2_end),running)"


def trace():
    return os.path.join(SOURCE, "test", "data", "replay", "paper_run.jsonl")


def shipped():
    return ["--rules", os.path.join(SOURCE, "rules", "auv"), "--domain",
            os.path.join(SOURCE, "pddl", "auv_domain.pddl")]


def run(*args):
    done = subprocess.run([NMR_REPLAY, *args], capture_output=True, text=True,
                          timeout=300)
    return done.returncode, done.stdout, done.stderr


def records():
    with open(trace()) as lines:
        return [json.loads(line) for line in lines]


class NmrReplayTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="nmr_replay_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, name, lines):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as out:
            out.write("".join(line + "\n" for line in lines))
        return path

    def rules_with(self, file_name, line):
        """A copy of rules/auv with `line` appended to `file_name`."""
        rules = os.path.join(self.tmp, "rules")
        shutil.copytree(os.path.join(SOURCE, "rules", "auv"), rules)
        with open(os.path.join(rules, file_name), "a") as out:
            out.write(line + "\n")
        return rules

    def test_the_shipped_rules_decide_every_recorded_cycle_again(self):
        code, out, err = run(*shipped(), trace())
        self.assertEqual(code, 0, out + err)
        self.assertIn("14 cycles", out)
        self.assertIn("planning with 'ffplan -o {domain} -f {problem}' "
                      "(session, timeout 1.0 s)", out)
        self.assertIn("\n0 of 14 cycles differ\n", out)

    def test_the_header_says_whether_the_theory_is_the_recorded_one(self):
        # A comment in a rule file changes the hash, not the decisions.
        code, out, err = run("--json", *shipped(), trace())
        self.assertEqual(code, 0, out + err)
        shipped_hash = json.loads(out)["rules_hash"]
        lines = []
        for record in records():
            record["rules_hash"] = shipped_hash
            lines.append(json.dumps(record))
        path = self.write("same.jsonl", lines)
        code, out, err = run(*shipped(), path)
        self.assertEqual(code, 0, out + err)
        self.assertIn("decided by the theory %s\n" % shipped_hash[:12], out)
        self.assertIn("(theory %s, the same)" % shipped_hash[:12], out)
        rules = self.rules_with("30_safety.pl", "% a comment")
        code, out, err = run("--rules", rules, path)
        self.assertEqual(code, 0, out + err)
        self.assertIn(", another)", out)
        self.assertIn("\n0 of 14 cycles differ\n", out)

    def test_the_recorded_plans_decide_every_cycle_again(self):
        code, out, err = run("--keep-plans", *shipped(), trace())
        self.assertEqual(code, 0, out + err)
        self.assertIn("the recorded plans", out)
        self.assertIn("\n0 of 14 cycles differ\n", out)

    def test_without_rules_the_package_rules_stand_for_a_missing_folder(self):
        # The recorded ~rules_dir (/opt/nmr_deliberation/...) is not here.
        code, out, err = run(trace())
        self.assertEqual(code, 0, out + err)
        self.assertIn(os.path.join("rules", "auv") + " (theory", out)
        self.assertIn("\n0 of 14 cycles differ\n", out)

    def test_a_one_line_rule_change_gives_exactly_its_cycles(self):
        rules = self.rules_with(
            "30_safety.pl",
            "s_t2_stop :: skill(do_transect(t2_start, t2_end), running) "
            "-> do_safe(shut_down).")
        expected = [r["cycle"] for r in records()
                    if T2_RUNNING in r["observations"]]
        self.assertEqual(len(expected), 3)
        code, out, err = run("--json", "--rules", rules, trace())
        self.assertEqual(code, 1, out + err)
        report = json.loads(out)
        self.assertEqual(report["cycles"], 14)
        self.assertNotEqual(report["rules_hash"],
                            report["recorded_rules_hash"])
        self.assertEqual([d["cycle"] for d in report["differences"]],
                         expected)
        for diff in report["differences"]:
            self.assertEqual(diff["changes"]["action"]["replayed"],
                             "shut_down")
            self.assertEqual(diff["changes"]["outcome"]["replayed"], "safety")
            self.assertEqual(diff["changes"]["safety_action"],
                             {"recorded": "", "replayed": "shut_down"})
            self.assertNotIn("goals", diff["changes"])
            self.assertEqual(diff["replayed_reason"],
                             "do_safe(shut_down) by a W rule")
            first = diff["first_literal"]
            self.assertEqual(first["literal"], "do_safe(shut_down)")
            self.assertEqual(first["change"], "added")
            self.assertIn("W rule s_t2_stop", first["explanation"])
            self.assertIn(T2_RUNNING + "   <- observation",
                          first["explanation"])

    def test_a_dropped_goal_default_shows_the_goals_and_the_literal(self):
        # Without g_home, goal(at(home)) is gone: every cycle that had it
        # differs in its goals, the first homeward one in its action too.
        rules = os.path.join(self.tmp, "rules")
        shutil.copytree(os.path.join(SOURCE, "rules", "auv"), rules)
        goals = os.path.join(rules, "40_goals.pl")
        with open(goals) as text:
            lines = text.read().split("\n")
        kept = [line for line in lines if not line.startswith("g_home ")]
        self.assertEqual(len(kept), len(lines) - 1)
        with open(goals, "w") as out:
            out.write("\n".join(kept))
        expected = [r["cycle"] for r in records()
                    if "at(home)" in r["goals"]]
        self.assertTrue(expected)
        code, out, err = run("--json", "--rules", rules, trace())
        self.assertEqual(code, 1, out + err)
        report = json.loads(out)
        self.assertEqual([d["cycle"] for d in report["differences"]],
                         expected)
        for diff in report["differences"]:
            self.assertEqual(diff["changes"]["goals"],
                             {"recorded": "at(home), on_surface",
                              "replayed": "on_surface"})
            self.assertEqual(diff["decisive_literal"]["literal"],
                             "goal(at(home))")
        code, out, err = run("--rules", rules, trace())
        self.assertEqual(code, 1, out + err)
        self.assertIn("\n%d of 14 cycles differ\n" % len(expected), out)
        self.assertIn("  goals: at(home), on_surface -> on_surface\n", out)
        self.assertIn("  first literal that differs: goal(at(home)) "
                      "(recorded, not derived now, in the extension)\n", out)
        # The last two cycles, on consecutive lines, differ alike: one block.
        self.assertIn("\ncycles 281-282 (2 cycles, lines 13-14, t "
                      "286.55-287.55 s), each:\n", out)

    def test_a_verification_rule_shows_the_literal_of_the_step_it_rejects(self):
        rules = self.rules_with(
            "50_verification.pl",
            "v_no_t2 :: next_action(do_transect(t2_start, t2_end)) "
            "-> ~do_safe(do_transect(t2_start, t2_end)).")
        expected = [r["cycle"] for r in records()
                    if r["action"] == "do_transect"
                    and r["action_args"] == ["t2_start", "t2_end"]]
        self.assertEqual(len(expected), 3)
        code, out, err = run("--json", "--rules", rules, trace())
        self.assertEqual(code, 1, out + err)
        report = json.loads(out)
        self.assertEqual([d["cycle"] for d in report["differences"]],
                         expected)
        step = "next_action(do_transect(t2_start,t2_end))"
        for diff in report["differences"]:
            self.assertEqual(diff["changes"]["outcome"]["replayed"],
                             "fallback(no_verified_action)")
            self.assertNotIn("safety_action", diff["changes"])
            first = diff["first_literal"]
            self.assertEqual(first["literal"],
                             "~do_safe(do_transect(t2_start,t2_end))")
            self.assertEqual(first["change"], "added")
            self.assertEqual(first["extension"], "extension with " + step)
            self.assertEqual(first["explanation"],
                             "~do_safe(do_transect(t2_start,t2_end))   <- "
                             "W rule v_no_t2\n  " + step +
                             "   <- observation\n")

    def test_a_line_that_is_not_json_is_named(self):
        lines = [json.dumps(r) for r in records()]
        path = self.write("broken.jsonl", lines[:2] + ["{\"cycle\": 3,"] +
                          lines[2:])
        code, out, err = run(*shipped(), path)
        self.assertEqual(code, 3, out + err)
        self.assertIn(path + ":3: not JSON", err)
        self.assertEqual(out, "")

    def test_a_missing_or_mistyped_field_is_named(self):
        first = records()[0]
        del first["outcome"]
        path = self.write("missing.jsonl", [json.dumps(first)])
        code, _, err = run(*shipped(), path)
        self.assertEqual(code, 3)
        self.assertIn(path + ":1: field outcome: missing", err)
        first = records()[0]
        first["goals"] = "at(home)"
        path = self.write("mistyped.jsonl", [json.dumps(first)])
        code, _, err = run(*shipped(), path)
        self.assertEqual(code, 3)
        self.assertIn(path + ":1: field goals: expected a list of strings",
                      err)

    def test_a_trace_of_two_theories_is_refused(self):
        lines = [json.dumps(r) for r in records()]
        other = records()[4]
        other["rules_hash"] = "0" * 64
        lines[4] = json.dumps(other)
        path = self.write("two_theories.jsonl", lines)
        code, out, err = run(*shipped(), path)
        self.assertEqual(code, 3, out + err)
        self.assertIn(path + ":5: cycle %d was decided by the theory with "
                      "rules_hash %s, but line 1's was %s and no "
                      "theory_change line between says so: the trace holds "
                      "the cycles of two runs appended to one file" % (
                          other["cycle"], "0" * 64, records()[0]["rules_hash"]),
                      err)

    def test_a_theory_changed_in_the_run_is_followed(self):
        # The node reloaded its rules after the fourth cycle: a
        # theory_change line, then cycles with the new hash.
        old_hash = records()[0]["rules_hash"]
        lines = []
        for i, record in enumerate(records()):
            if i == 4:
                lines.append(json.dumps({
                    "kind": "theory_change", "stamp": record["stamp"],
                    "event": "reload", "ok": True, "old_hash": old_hash,
                    "new_hash": "1" * 64, "rules_dir": "/somewhere",
                    "files": [], "errors": [], "after_cycle": 44,
                    "load_ms": 2.5}))
            if i >= 4:
                record["rules_hash"] = "1" * 64
            lines.append(json.dumps(record))
        path = self.write("reloaded.jsonl", lines)
        code, out, err = run(*shipped(), path)
        self.assertEqual(code, 0, out + err)
        self.assertIn(": 14 cycles, decided by the theory %s then %s "
                      "(reloaded in the run)\n" % (old_hash[:12], "1" * 12),
                      out)
        self.assertIn("\n0 of 14 cycles differ\n", out)
        # A rejected change leaves the theory in force as it was.
        rejected = json.loads(lines[4])
        rejected["ok"] = False
        lines[4] = json.dumps(rejected)
        path = self.write("rejected.jsonl", lines)
        code, _, err = run(*shipped(), path)
        self.assertEqual(code, 3)
        self.assertIn(path + ":6: cycle ", err)
        lines[4] = json.dumps({"kind": "comment"})
        path = self.write("unknown_kind.jsonl", lines)
        code, _, err = run(*shipped(), path)
        self.assertEqual(code, 3)
        self.assertIn(path + ":5: field kind: 'comment' is no kind of trace "
                      "line", err)

    def test_an_empty_trace_and_a_missing_one_are_errors(self):
        path = self.write("empty.jsonl", [])
        code, _, err = run(*shipped(), path)
        self.assertEqual(code, 3)
        self.assertIn(path + ": the trace holds no cycle", err)
        code, _, err = run(*shipped(), os.path.join(self.tmp, "none.jsonl"))
        self.assertEqual(code, 3)
        self.assertIn("none.jsonl: cannot read the trace", err)

    def test_a_trace_without_settings_uses_the_default_planner(self):
        lines = []
        for record in records():
            del record["settings"]
            lines.append(json.dumps(record))
        path = self.write("old.jsonl", lines)
        code, out, err = run(*shipped(), path)
        self.assertEqual(code, 0, out + err)
        self.assertIn("note: the trace records no settings", out)
        self.assertIn("\n0 of 14 cycles differ\n", out)

    def test_bad_command_lines(self):
        self.assertEqual(run()[0], 2)
        self.assertEqual(run("--frobnicate", trace())[0], 2)
        self.assertEqual(run(trace(), trace())[0], 2)
        code, _, err = run("--rules", os.path.join(self.tmp, "nowhere"),
                           trace())
        self.assertEqual(code, 3)
        self.assertIn("nowhere: not a folder", err)
        code, out, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("usage: nmr_replay", out)


if __name__ == "__main__":
    NMR_REPLAY = os.path.abspath(sys.argv[1])
    SOURCE = os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1])

#!/usr/bin/env python3
"""Runs nmr_eval on the test theories and checks its output and exit codes.

usage: nmr_eval_cli_test.py NMR_EVAL SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

NMR_EVAL = None
SOURCE = None


def theory(name):
    return os.path.join(SOURCE, "test", "data", "theories", name)


def observations(name):
    return os.path.join(SOURCE, "test", "data", "observations", name)


def run(*args):
    done = subprocess.run([NMR_EVAL, *args], capture_output=True, text=True,
                          timeout=120)
    return done.returncode, done.stdout, done.stderr


class NmrEvalTest(unittest.TestCase):

    def test_text_report_has_the_sections(self):
        code, out, err = run("--obs", observations("temperature_failure.obs"),
                             theory("safety.pl"))
        self.assertEqual(code, 0, err)
        self.assertIn("Extension (the priority extension):", out)
        self.assertIn("  do_safe(surface)\n", out)
        self.assertIn("Applied defaults:\n  (none)\n", out)
        self.assertIn("Blocked defaults (blocked by LITERAL, derived by RULE):"
                      "\n  d_shut: do_safe(shut_down) (blocked by "
                      "~do_safe(shut_down), derived by w_temperature_no_shut)",
                      out)
        self.assertRegex(out, r"Cost: [1-9][0-9]* inferences, [0-9.]+ ms\n")

    def test_json_is_valid_with_the_agreed_keys(self):
        code, out, err = run("--json", "--obs",
                             observations("low_battery.obs"),
                             theory("verification.pl"))
        self.assertEqual(code, 0, err)
        checked = subprocess.run([sys.executable, "-m", "json.tool"],
                                 input=out, capture_output=True, text=True)
        self.assertEqual(checked.returncode, 0, checked.stderr)
        report = json.loads(out)
        for key in ("extensions", "multiple", "inconsistent", "inferences",
                    "time_ms"):
            self.assertIn(key, report)
        self.assertFalse(report["inconsistent"])
        self.assertFalse(report["multiple"])
        self.assertGreater(report["inferences"], 0)
        self.assertEqual(len(report["extensions"]), 1)
        extension = report["extensions"][0]
        self.assertEqual(set(extension), {"literals", "applied", "blocked"})
        self.assertIn("do_safe(go_boat)", extension["literals"])
        self.assertIn("~do_safe(do_transect(t1_start,t1_end))",
                      extension["literals"])
        labels = {b["label"] for b in extension["blocked"]}
        self.assertEqual(labels, {"d_next", "d_energy"})

    def test_all_lists_every_extension(self):
        code, out, err = run("--all", theory("localisation.pl"))
        self.assertEqual(code, 0, err)
        self.assertIn("Extension 1 of 3 (the priority extension):", out)
        self.assertIn("Extension 3 of 3:", out)
        code, out, err = run("--all", "--json", theory("localisation.pl"))
        self.assertEqual(code, 0, err)
        report = json.loads(out)
        self.assertTrue(report["multiple"])
        self.assertEqual(len(report["extensions"]), 3)
        self.assertIn("~localized", report["extensions"][0]["literals"])
        code, out, err = run(theory("localisation.pl"))
        self.assertEqual(code, 0, err)
        self.assertIn("more than one, see --all", out)
        code, out, err = run("--all", "--max", "2", theory("localisation.pl"))
        self.assertEqual(code, 0, err)
        self.assertIn("Extension 2 of 2:", out)
        self.assertIn("The enumeration stopped at 2 extensions (--max)", out)
        code, out, err = run("--all", "--max", "2", "--json",
                             theory("localisation.pl"))
        report = json.loads(out)
        self.assertTrue(report["truncated"])
        self.assertEqual(len(report["extensions"]), 2)

    def test_why_prints_the_derivation(self):
        code, out, err = run("--why", "~goal(transect_done(t1_start,t1_end))",
                             "--obs", observations("never_localized.obs"),
                             theory("transect_goal.pl"))
        self.assertEqual(code, 0, err)
        self.assertIn("Why ~goal(transect_done(t1_start,t1_end)):\n"
                      "  ~goal(transect_done(t1_start,t1_end))   <- W rule "
                      "w_no_transect\n", out)
        self.assertIn("    ~localized   <- W rule phi_loc\n", out)
        self.assertIn("      ~usbl_was_captured   <- observation\n", out)
        code, out, err = run("--json", "--why", "localized",
                             theory("localisation.pl"))
        self.assertEqual(code, 4)
        self.assertIn("localized", err)
        self.assertIsNone(json.loads(out)["why"]["derivation"])

    def test_surface_observations_of_equation_7(self):
        code, out, err = run("--json", "--obs",
                             observations("surface_home.obs"),
                             theory("localisation.pl"))
        self.assertEqual(code, 0, err)
        literals = json.loads(out)["extensions"][0]["literals"]
        for literal in ("at(home)", "~usbl_captured", "gps_captured",
                        "on_surface", "localized"):
            self.assertIn(literal, literals)

    def test_inconsistent_observations_exit_3_with_the_conflict(self):
        with tempfile.TemporaryDirectory() as folder:
            obs = os.path.join(folder, "clash.obs")
            with open(obs, "w") as f:
                f.write("localized\n~usbl_was_captured\n~gps_was_captured\n")
            code, out, err = run("--obs", obs, theory("localisation.pl"))
            self.assertEqual(code, 3, err)
            self.assertIn("Inconsistent observations: Cl(W_obs) holds both "
                          "localized and ~localized", out)
            self.assertIn("phi_loc", out)
            code, out, err = run("--json", "--obs", obs,
                                 theory("localisation.pl"))
            self.assertEqual(code, 3, err)
            report = json.loads(out)
            self.assertTrue(report["inconsistent"])
            self.assertEqual(report["extensions"], [])

    def test_load_errors_exit_2_with_file_and_line(self):
        path = theory(os.path.join("malformed", "syntax_error.pl"))
        code, out, err = run(path)
        self.assertEqual(code, 2)
        self.assertEqual(out, "")
        self.assertIn(path + ":4", err)
        self.assertIn("w_broken", err)
        path = theory(os.path.join("malformed", "not_range_restricted.pl"))
        code, out, err = run(path)
        self.assertEqual(code, 2)
        self.assertIn(path + ":3", err)
        self.assertIn("d_goto", err)
        self.assertIn("Where", err)

    def test_directive_is_rejected_and_never_run(self):
        marker = "/tmp/nmr_eval_cli_initialization_marker"
        if os.path.exists(marker):
            os.remove(marker)
        path = theory(os.path.join("malformed", "initialization.pl"))
        code, _, err = run(path)
        self.assertEqual(code, 2)
        self.assertIn(path + ":3", err)
        self.assertFalse(os.path.exists(marker))

    def test_observation_errors_exit_2_with_file_and_line(self):
        obs = observations("bad_literal.obs")
        code, out, err = run("--obs", obs, theory("safety.pl"))
        self.assertEqual(code, 2)
        self.assertIn(obs + ":3:", err)
        with tempfile.TemporaryDirectory() as folder:
            obs = os.path.join(folder, "non_ground.obs")
            with open(obs, "w") as f:
                f.write("% a variable is not an observation\n"
                        "at(home)\nat(Somewhere)\n")
            code, out, err = run("--obs", obs, theory("safety.pl"))
            self.assertEqual(code, 2)
            self.assertIn(obs + ":3:", err)
        code, out, err = run("--obs", "/nonexistent.obs", theory("safety.pl"))
        self.assertEqual(code, 2)
        self.assertIn("/nonexistent.obs", err)

    def test_usage_errors_exit_1(self):
        for args in ([], ["--bogus", theory("safety.pl")], ["--why"]):
            code, out, err = run(*args)
            self.assertEqual(code, 1, args)
            self.assertIn("usage: nmr_eval", err)
        code, out, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("Exit codes", out)

    def test_missing_rule_file_exits_2(self):
        code, _, err = run("/nonexistent/rules.pl")
        self.assertEqual(code, 2)
        self.assertIn("/nonexistent/rules.pl", err)

    def test_bad_nmr_dir_exits_4(self):
        code, _, err = run("--nmr-dir", "/nonexistent", theory("safety.pl"))
        self.assertEqual(code, 4)
        self.assertIn("/nonexistent", err)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    NMR_EVAL, SOURCE = sys.argv[1], os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1], verbosity=2)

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


def write(folder, name, data):
    """Writes bytes (or text, as UTF-8) to folder/name; returns the path."""
    path = os.path.join(folder, name)
    with open(path, "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())
    return path


DEPTH = 20000  # crashed nmr_eval with SIGSEGV before the bound on nesting
DEEP_TERMS = {
    "f": "p(" + "f(" * DEPTH + "a" + ")" * DEPTH + ")",
    "list": "p(" + "[" * DEPTH + "a" + "]" * DEPTH + ")",
    "parens": "p(" + "(" * DEPTH + "a" + ")" * DEPTH + ")",
    "prefix": "p(" + "- " * DEPTH + "a)",
}


class HostileInputTest(unittest.TestCase):
    """Input that crashed nmr_eval, ran without bound or was accepted."""

    def assert_error(self, args, code, where, *parts):
        got, _, err = run(*args)
        self.assertEqual(got, code, err[:500])
        self.assertIn(where, err[:500])
        for part in parts:
            self.assertIn(part, err[:500])
        self.assertLess(len(err), 2000, "the message repeats the input")

    def test_deeply_nested_rule_exits_2_with_its_line(self):
        with tempfile.TemporaryDirectory() as folder:
            for shape, term in DEEP_TERMS.items():
                rules = write(folder, shape + ".pl",
                              "d_ok :: true :> p.\nw_deep :: %s -> q.\n" % term)
                self.assert_error([rules], 2, rules + ":2:", "nest")

    def test_deeply_nested_observation_exits_2_with_its_line(self):
        with tempfile.TemporaryDirectory() as folder:
            rules = write(folder, "ok.pl", "w_ok :: a -> b.\n")
            for shape, term in DEEP_TERMS.items():
                obs = write(folder, shape + ".obs", "a\n" + term + "\n")
                self.assert_error(["--obs", obs, rules], 2, obs + ":2:",
                                  "nest")

    def test_long_integers_exit_2_with_their_line(self):
        with tempfile.TemporaryDirectory() as folder:
            digits = "7" * 1000000
            rules = write(folder, "big.pl",
                          "d_ok :: true :> p.\nw_big :: n(%s) -> q.\n" % digits)
            self.assert_error([rules], 2, rules + ":2:", "1,000 digits")
            ok = write(folder, "ok.pl", "w_ok :: a -> b.\n")
            obs = write(folder, "big.obs", "a\nn(%s)\n" % digits)
            self.assert_error(["--obs", obs, ok], 2, obs + ":2:",
                              "1,000 digits")

    def test_huge_power_exits_4_naming_the_rule(self):
        with tempfile.TemporaryDirectory() as folder:
            rules = write(folder, "pow.pl",
                          "w_pow :: data(b, B), X is B ^ 1000000000, "
                          "X > 0 -> big.\n")
            obs = write(folder, "b.obs", "data(b, 7)\n")
            self.assert_error(["--obs", obs, rules], 4, "rule w_pow",
                              "1,000 digits")

    def test_invalid_utf8_exits_2_with_its_line(self):
        with tempfile.TemporaryDirectory() as folder:
            # Beyond U+10FFFF, a surrogate, a stray byte, a cut sequence:
            # the first two gave "Cannot represent due to 'code_point'"
            # with no file, the others a warning with a wrong line.
            for i, bad in enumerate([b"\xf4\x90\x80\x80", b"\xed\xa0\x80",
                                     b"\xff", b"a\xc3"]):
                rules = write(folder, "bad%d.pl" % i,
                              b"d_ok :: true :> p.\n\n"
                              b"w_bad :: p -> q('" + bad + b"').\n")
                self.assert_error([rules], 2, rules + ":3:", "UTF-8")
            ok = write(folder, "ok.pl", "w_ok :: a -> b.\n")
            obs = write(folder, "bad.obs", b"a\np(\xff)\n")
            self.assert_error(["--obs", obs, ok], 2, obs + ":2:", "UTF-8")
            good = write(folder, "good.pl",
                         "w_ok :: true -> q('\u00e9t\u00e9 \u20ac').\n")
            code, out, err = run(good)
            self.assertEqual(code, 0, err)
            self.assertIn("q('\u00e9t\u00e9 \u20ac')", out)

    def test_directories_are_not_read_as_empty_files(self):
        with tempfile.TemporaryDirectory() as folder:
            ok = write(folder, "ok.pl", "w_ok :: a -> b.\n")
            self.assert_error([folder], 2, folder, "a directory")
            self.assert_error(["--obs", folder, ok], 2, folder, "a directory")

    def test_two_literals_on_one_line_exit_2(self):
        with tempfile.TemporaryDirectory() as folder:
            ok = write(folder, "ok.pl", "w_ok :: a -> b.\n")
            obs = write(folder, "two.obs", "a\np. q\n")
            self.assert_error(["--obs", obs, ok], 2, obs + ":2:",
                              "text after the literal")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    NMR_EVAL, SOURCE = sys.argv[1], os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1], verbosity=2)

#!/usr/bin/env python3
"""Runs nmr_lint and checks its output format and exit codes.

usage: lint_cli_test.py NMR_LINT SOURCE_DIR
"""
import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

NMR_LINT = None
SOURCE = None


def run(*args):
    done = subprocess.run([NMR_LINT, *args], capture_output=True, text=True,
                          timeout=120)
    return done.returncode, done.stdout, done.stderr


def contract():
    return os.path.join(SOURCE, "config", "contract", "auv.yaml")


def domain():
    return os.path.join(SOURCE, "pddl", "auv_domain.pddl")


class NmrLintTest(unittest.TestCase):

    def write(self, text, suffix=".pl"):
        handle = tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False)
        handle.write(text)
        handle.close()
        self.addCleanup(os.remove, handle.name)
        return handle.name

    def test_shipped_theory_is_clean(self):
        rules = sorted(glob.glob(os.path.join(SOURCE, "rules", "auv", "*.pl")))
        code, out, err = run("--contract", contract(), "--domain", domain(),
                             *rules)
        self.assertEqual(code, 0, out + err)
        for line in out.splitlines():
            self.assertIn(": allowed: ", line)

    def test_error_line_and_exit_code(self):
        rules = self.write("d_loc :: true :> localized.\n"
                           "g_far :: ~localised -> ~goal(at(home)).\n")
        code, out, err = run("--contract", contract(), rules)
        self.assertEqual(code, 2, err)
        self.assertEqual(
            out,
            "%s:2: error: label g_far: body literal ~localised: nothing "
            "produces ~localised/0 (no rule head, no contract literal, no "
            "mission fact) [unproducible]\n" % rules)

    def test_warnings_only_exit_one_and_json(self):
        rules = self.write("o :: resource(usbl, captured) -> usbl_fix.\n")
        code, out, err = run("--json", "--contract", contract(), rules)
        self.assertEqual(code, 1, err)
        report = json.loads(out)
        self.assertEqual(report["exit"], 1)
        self.assertEqual(report["files"], [rules])
        [finding] = report["findings"]
        self.assertEqual(finding["check"], "unread")
        self.assertEqual(finding["severity"], "warning")
        self.assertEqual(finding["line"], 1)
        self.assertEqual(finding["label"], "o")

    def test_clean_theory_exit_zero(self):
        rules = self.write("o :: resource(gps, captured) -> do_safe(hold).\n")
        code, out, err = run("--contract", contract(), rules)
        self.assertEqual((code, out), (0, ""), err)

    def test_bad_input(self):
        code, _, err = run()
        self.assertEqual(code, 3)
        self.assertIn("no rule file given", err)
        code, _, err = run("--colour", "x.pl")
        self.assertEqual(code, 3)
        rules = self.write("a :: b -> .\n")
        code, _, err = run(rules)
        self.assertEqual(code, 4)
        self.assertIn("%s:1:" % rules, err)
        bad = self.write("name: x\ncolour: red\n", suffix=".yaml")
        code, _, err = run("--contract", bad, rules)
        self.assertEqual(code, 4)
        self.assertIn("%s:2: colour: unknown key" % bad, err)


if __name__ == "__main__":
    NMR_LINT = os.path.abspath(sys.argv[1])
    SOURCE = os.path.abspath(sys.argv[2])
    unittest.main(argv=sys.argv[:1])

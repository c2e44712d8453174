#!/usr/bin/env python3
"""Runs nmr_check on the shipped AUV properties, on a copy of the theory
with one safety rule broken, on small theories and on bad input.

usage: check_cli_test.py NMR_CHECK NMR_EVAL SOURCE_DIR
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

NMR_CHECK = None
NMR_EVAL = None
SOURCE = None

# The fault-table properties the W rules of the theory entail: proved for
# the whole space, without evaluating a case.
ENTAILED = ["p_never_georeferenced", "p_no_transect_unlocalized",
            "p_imprecise", "p_no_fix_dive", "p_temp_no_shut_down",
            "p_temp_surface", "p_water", "p_camera", "p_transect_failed",
            "p_energy", "p_stopped", "p_done", "p_dive_elsewhere"]


def path(*parts):
    return os.path.join(SOURCE, *parts)


def auv_rules(folder=None):
    return sorted(glob.glob(os.path.join(folder or path("rules", "auv"),
                                         "[0-9]*.pl")))


def check(*args, rules=None, properties=None, contract=None):
    command = [NMR_CHECK, "--json",
               "--contract", contract or path("config", "contract", "auv.yaml"),
               "--properties", properties or path("rules", "auv", "properties",
                                                  "safety.pl"),
               "--mission", path("config", "missions", "two_transects.yaml"),
               *args, *(rules if rules is not None else auv_rules())]
    done = subprocess.run(command, capture_output=True, text=True, timeout=900)
    return done.returncode, done.stdout, done.stderr


def results(out):
    return {r["label"]: r for r in json.loads(out)["results"]}


class NmrCheckTest(unittest.TestCase):

    def write(self, text, suffix=".pl"):
        handle = tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False)
        handle.write(text)
        handle.close()
        self.addCleanup(os.remove, handle.name)
        return handle.name

    def test_shipped_properties_do_not_fail(self):
        code, out, err = check()
        # 0: all hold; 2: none fails, some undecided over the whole space.
        self.assertIn(code, (0, 2), err)
        by_label = results(out)
        for label in ENTAILED:
            self.assertEqual(by_label[label]["verdict"], "holds", label)
        for label, result in by_label.items():
            self.assertNotEqual(result["verdict"], "fails", label)

    def test_broken_safety_rule_gives_a_counterexample(self):
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder)
        for rule_file in auv_rules():
            shutil.copy(rule_file, folder)
        safety = os.path.join(folder, "30_safety.pl")
        with open(safety) as handle:
            text = handle.read()
        broken = text.replace(
            "s_water   :: water_ingress -> do_safe(shut_down).",
            "s_water   :: water_ingress, on_surface -> do_safe(shut_down).")
        self.assertNotEqual(broken, text)
        with open(safety, "w") as handle:
            handle.write(broken)
        cx_dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, cx_dir)
        code, out, err = check("--counterexamples", cx_dir,
                               rules=auv_rules(folder))
        self.assertEqual(code, 1, err)
        water = results(out)["p_water"]
        self.assertEqual(water["verdict"], "fails")
        first = water["counterexamples"][0]
        self.assertIn("resource(water_ingress,detected)", first["observations"])
        self.assertIn("resource(water_ingress,detected)   <- observation",
                      first["derivation"])
        # The observation file is ready to run: nmr_eval shows the case,
        # water and no shutdown.
        obs = os.path.join(cx_dir, "p_water_1.obs")
        done = subprocess.run([NMR_EVAL, "--nmr-dir", path("rules", "nmr"),
                               "--obs", obs, *auv_rules(folder)],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("  water_ingress\n", done.stdout)
        self.assertNotIn("  do_safe(shut_down)\n", done.stdout)

    def test_small_theory_is_decided_case_by_case(self):
        rules = self.write(
            "d_fix :: resource(gps, captured) :> fix.\n"
            "w_lost :: resource(usbl, captured) -> ~fix.\n"
            "s_hold :: fix -> do_safe(hold).\n")
        properties = self.write(
            "p_fix :: resource(gps, captured) -> fix.\n"
            "p_fix_alone :: resource(gps, captured), resource(usbl, not_captured)"
            " -> fix.\n")
        code, out, err = check(rules=[rules], properties=properties)
        self.assertEqual(code, 1, err)
        by_label = results(out)
        self.assertEqual(by_label["p_fix"]["verdict"], "fails")
        self.assertIn("resource(usbl,captured)",
                      by_label["p_fix"]["counterexamples"][0]["observations"])
        self.assertEqual(by_label["p_fix_alone"]["verdict"], "holds")
        self.assertGreater(by_label["p_fix_alone"]["evaluated"], 0)
        self.assertGreater(by_label["p_fix_alone"]["pruned"], 0)
        self.assertEqual(by_label["at_most_one_do_safe"]["verdict"], "holds")

    def test_all_extensions_sees_the_other_choice(self):
        # Two defaults that block each other when both resources are
        # captured: the priority order (file order) applies d_fix, the
        # other extension ~fix.
        rules = self.write(
            "d_fix :: resource(gps, captured) :> fix.\n"
            "d_nofix :: resource(usbl, captured) :> ~fix.\n")
        properties = self.write(
            "p_fix :: resource(gps, captured), resource(usbl, captured)"
            " -> fix.\n")
        code, out, err = check(rules=[rules], properties=properties)
        self.assertIn(code, (0, 1), err)
        self.assertEqual(results(out)["p_fix"]["verdict"], "holds")
        code, out, err = check("--all-extensions", rules=[rules],
                               properties=properties)
        self.assertEqual(code, 1, err)
        p_fix = results(out)["p_fix"]
        self.assertEqual(p_fix["verdict"], "fails")
        first = p_fix["counterexamples"][0]["observations"]
        self.assertIn("resource(gps,captured)", first)
        self.assertIn("resource(usbl,captured)", first)

    def test_a_property_that_is_not_a_rule(self):
        rules = self.write("s :: resource(gps, captured) -> do_safe(hold).\n")
        properties = self.write("p :: true -> ok.\nhold_always.\n")
        code, _, err = check(rules=[rules], properties=properties)
        self.assertEqual(code, 4, err)
        self.assertIn("%s:2: hold_always/0 is not a labelled rule" % properties,
                      err)
        properties = self.write("p :: true -> ok.\nd :: true :> ok.\n")
        code, _, err = check(rules=[rules], properties=properties)
        self.assertEqual(code, 4, err)
        self.assertIn("%s:2: label d: a property is a W rule" % properties, err)

    def test_contract_with_an_unknown_field(self):
        with open(path("config", "contract", "auv.yaml")) as handle:
            text = handle.read()
        contract = self.write(text.replace("  gps:\n", "  gps:\n    colour: red\n",
                                           1), suffix=".yaml")
        rules = self.write("s :: resource(gps, captured) -> do_safe(hold).\n")
        code, _, err = check(rules=[rules], contract=contract)
        self.assertEqual(code, 4, err)
        self.assertRegex(err, re.escape(contract) +
                         r":\d+: resources\.gps\.colour: unknown key")

    def test_usage(self):
        done = subprocess.run([NMR_CHECK, "x.pl"], capture_output=True,
                              text=True, timeout=60)
        self.assertEqual(done.returncode, 3)
        self.assertIn("--contract FILE is required", done.stderr)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    NMR_CHECK = os.path.abspath(sys.argv[1])
    NMR_EVAL = os.path.abspath(sys.argv[2])
    SOURCE = os.path.abspath(sys.argv[3])
    unittest.main(argv=sys.argv[:1], verbosity=2)

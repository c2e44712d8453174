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

# The bound on the cases of one property for the copy of the theory with
# a broken safety rule (and on its parts in one branch: a hundredth of
# it): enough to find the counterexample.
BROKEN_MAX_CASES = "2000"
# The properties whose head a default concludes: decided by the bounds.
BY_BOUNDS = ["p_pressure", "p_leak", "p_motors_surface", "p_motors_stop",
             "p_critical_surface"]


def path(*parts):
    return os.path.join(SOURCE, *parts)


def auv_rules(folder=None):
    return sorted(glob.glob(os.path.join(folder or path("rules", "auv"),
                                         "[0-9]*.pl")))


def check(*args, rules=None, properties=None, contract=None, mission=None):
    command = [NMR_CHECK, "--json",
               "--contract", contract or path("config", "contract", "auv.yaml"),
               "--properties", properties or path("rules", "auv", "properties",
                                                  "safety.pl"),
               "--mission", mission or path("config", "missions",
                                            "two_transects.yaml"),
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

    def replaced(self, path, old, new):
        """The text of path with the line old replaced by new (it must be
        there)."""
        with open(path) as handle:
            text = handle.read()
        changed = text.replace(old, new)
        self.assertNotEqual(changed, text)
        return changed

    def test_shipped_properties_hold(self):
        # The command at the top of the shipped property file: every
        # property and every built-in check holds, those the W rules entail
        # proved without a case.
        code, out, err = check()
        self.assertEqual(code, 0, err)
        by_label = results(out)
        self.assertEqual(len(by_label), 21)
        for label in ENTAILED:
            self.assertEqual(by_label[label]["verdict"], "holds", label)
            self.assertEqual(by_label[label]["evaluated"], 0, label)
        for label in BY_BOUNDS + ["at_most_one_do_safe", "fallback",
                                  "consistency"]:
            self.assertEqual(by_label[label]["verdict"], "holds", label)

    def test_pruned_and_brute_force_agree(self):
        """The proof, the cones, the classes, the branches of the cycle's
        literal and the reachability pruning decide as evaluating every
        case does, over small_contract.yaml, on theories where some
        properties hold and some fail, in the priority extension and in
        every extension."""
        data = path("test", "data", "check")
        theory = os.path.join(data, "safety.pl")
        broken = self.write(self.replaced(
            theory, "d_shut   :: sensor_failed :> do_safe(shut_down).",
            "d_shut   :: sensor_failed, on_surface :> do_safe(shut_down)."))
        choice = self.write(
            "d_alarm :: resource(sensor, failure) :> alarm.\n"
            "d_quiet :: resource(mode, surface) :> ~alarm.\n"
            "s_alarm :: alarm -> do_safe(surface).\n"
            "o_low   :: data(battery, B), B < 30 -> low.\n"
            "d_hold  :: low :> do_safe(hold).\n"
            "s_prec  :: do_safe(surface) -> ~do_safe(hold).\n"
            "v_next  :: next_action(A) :> do_safe(A).\n"
            "c_deep  :: resource(mode, underwater), next_action(dive) -> false.\n")
        choice_properties = self.write(
            "p_alarm :: resource(sensor, failure) -> do_safe(surface).\n"
            "p_low   :: low, ~alarm -> do_safe(hold).\n"
            "p_dive  :: next_action(dive) -> do_safe(dive).\n")
        # The order of the defaults decides: a prerequisite one default
        # concludes, a default whose prerequisite waits for a later one,
        # two that block each other, numbers in a prerequisite.
        order = self.write(
            "d_a     :: resource(sensor, failure) :> a.\n"
            "d_b     :: a :> do_safe(shut_down).\n"
            "d_first :: late :> do_safe(surface).\n"
            "d_c     :: resource(mode, surface) :> ~a.\n"
            "d_low   :: data(battery, B), B < 40 :> low.\n"
            "d_hold  :: low, ~a :> do_safe(hold).\n"
            "d_late  :: resource(sensor, failure) :> late.\n"
            "d_quiet :: resource(mode, underwater), low :> ~do_safe(shut_down).\n"
            "s_prec  :: do_safe(shut_down) -> ~do_safe(surface).\n"
            "s_prec2 :: do_safe(surface) -> ~do_safe(hold).\n"
            "v_next  :: next_action(A) :> do_safe(A).\n"
            "v_fail  :: next_action(A), failed(A) -> ~do_safe(A).\n")
        order_properties = self.write(
            "p_shut   :: resource(sensor, failure) -> do_safe(shut_down).\n"
            "p_surf   :: late -> do_safe(surface).\n"
            "p_nosurf :: resource(sensor, failure) -> ~do_safe(surface).\n"
            "p_hold   :: low, resource(mode, surface) -> do_safe(hold).\n"
            "p_hold2  :: low, ~a -> do_safe(hold).\n"
            "p_dive   :: next_action(dive), data(battery, B), B > 50"
            " -> do_safe(dive).\n")
        # A safety default whose prerequisite holds, blocked by an earlier
        # default that is no do_safe: the cycle does add its literal.
        blocked = self.write(
            "d_blk  :: resource(mode, surface) :> ~do_safe(surface).\n"
            "d_safe :: resource(sensor, failure) :> do_safe(surface).\n"
            "v_next :: next_action(A) :> do_safe(A).\n")
        blocked_properties = self.write(
            "p_never :: next_action(dive), resource(sensor, failure)"
            " -> false.\n"
            "p_dive  :: next_action(dive) -> do_safe(dive).\n")
        # Literals that exclude each other by the structure of the space:
        # two values of one slot (directly or through the literals they
        # derive), comparisons over one number; a do_safe ordered first
        # from premises the cycle's literal cannot change (a W rule over
        # an observation, a default over one a default concludes), and
        # one that needs the cycle's literal, which is not ordered first.
        exclusive_text = (
            "o_up    :: resource(mode, surface) -> up.\n"
            "o_down  :: resource(mode, underwater) -> ~up.\n"
            "o_top   :: up -> top_side.\n"
            "o_deep  :: resource(mode, underwater) -> deep.\n"
            "w_ok    :: deep -> deep_ok.\n"
            "w_nok   :: top_side -> ~deep_ok.\n"
            "o_hi    :: data(battery, B), B >= 50 -> charged.\n"
            "o_lo    :: data(battery, B), B < 50 -> ~charged.\n"
            "o_fail  :: resource(sensor, failure) -> sensor_failed.\n"
            "s_shut  :: sensor_failed, deep -> do_safe(shut_down).\n"
            "d_calm  :: true :> ~alarm.\n"
            "o_alarm :: sensor_failed, up -> alarm.\n"
            "d_surf  :: up, ~alarm, ~charged :> do_safe(surface).\n"
            "s_prec  :: do_safe(shut_down) -> ~do_safe(surface).\n"
            "d_cyc   :: next_action(dive), charged :> do_safe(surface).\n"
            "v_next  :: next_action(A) :> do_safe(A).\n"
            "v_fail  :: next_action(A), failed(A) -> ~do_safe(A).\n")
        exclusive = self.write(exclusive_text)
        # The same with thresholds that overlap: Cl(W_obs) is inconsistent
        # for a battery between 50 and 60.
        overlap = self.write(exclusive_text.replace(
            "B < 50 -> ~charged", "B < 60 -> ~charged"))
        exclusive_properties = self.write(
            "p_shut :: sensor_failed, deep -> do_safe(shut_down).\n"
            "p_surf :: up, ~charged, ~alarm -> do_safe(surface).\n"
            "p_dive :: next_action(dive) -> do_safe(dive).\n"
            "p_none :: next_action(dive), resource(sensor, failure),"
            " resource(mode, underwater) -> false.\n"
            "p_cyc  :: next_action(dive), charged -> ~do_safe(surface).\n")
        # A safety default blocked only by a rule whose premise contradicts
        # its own (or the property's body) is ordered first; blocked by one
        # that may hold with it, it is not.
        clash = self.write(
            "o_s1   :: resource(sensor, failure) -> s1.\n"
            "o_up   :: resource(mode, surface) -> up.\n"
            "o_down :: resource(mode, underwater) -> ~up.\n"
            "o_low  :: data(battery, B), B < 30 -> low.\n"
            "d_calm :: true :> ~s1.\n"
            "d_sh   :: s1 :> do_safe(shut_down).\n"
            "b_no   :: ~s1 -> ~do_safe(shut_down).\n"
            "b_yes  :: up, low -> ~do_safe(shut_down).\n"
            "v_next :: next_action(A) :> do_safe(A).\n")
        clash_properties = self.write(
            "p_reach      :: next_action(dive), resource(sensor, failure),"
            " resource(mode, surface) -> false.\n"
            "p_reach_deep :: next_action(dive), resource(sensor, failure),"
            " resource(mode, underwater) -> false.\n"
            "p_body       :: next_action(dive), s1 -> false.\n"
            "p_body_deep  :: next_action(dive), s1, ~up -> false.\n")
        # A body literal that only the cycle's literal derives (g) does not
        # hold without it: there ~g blocks the shutdown, so the cycle adds
        # its literal and both do_safe literals follow.
        unstable = self.write(
            "o_s1   :: resource(sensor, failure) -> s1.\n"
            "c_g    :: next_action(dive) -> g.\n"
            "d_ng   :: true :> ~g.\n"
            "b_ng   :: ~g -> ~do_safe(shut_down).\n"
            "d_sh   :: s1 :> do_safe(shut_down).\n"
            "v_next :: next_action(A) :> do_safe(A).\n")
        unstable_properties = self.write(
            "p_g :: next_action(dive), s1, g -> false.\n")
        properties = os.path.join(data, "safety_properties.pl")
        seen = set()
        for rules, props in ((theory, properties), (broken, properties),
                             (choice, choice_properties),
                             (order, order_properties),
                             (blocked, blocked_properties),
                             (exclusive, exclusive_properties),
                             (overlap, exclusive_properties),
                             (clash, clash_properties),
                             (unstable, unstable_properties)):
            for mode in ([], ["--all-extensions"]):
                verdicts = []
                for method in ([], ["--brute-force"]):
                    code, out, err = check(
                        *mode, *method, rules=[rules], properties=props,
                        contract=os.path.join(data, "small_contract.yaml"),
                        mission=os.path.join(data, "small_mission.yaml"))
                    self.assertIn(code, (0, 1), err)
                    verdicts.append({label: r["verdict"] for label, r
                                     in results(out).items()})
                self.assertEqual(verdicts[0], verdicts[1],
                                 "%s %s" % (rules, mode))
                seen.update(verdicts[0].values())
                if rules == theory and not mode:
                    self.assertEqual(verdicts[0], {
                        "p_shut": "holds", "p_surf": "fails",
                        "p_no_dive": "holds", "p_dive_60": "fails",
                        "p_hold": "fails", "p_failed": "holds",
                        "p_step": "fails", "p_band": "fails",
                        "at_most_one_do_safe": "holds", "fallback": "holds",
                        "consistency": "holds"})
                if rules == broken:
                    self.assertEqual(verdicts[0]["p_shut"], "fails")
                if rules == blocked and not mode:
                    self.assertEqual(verdicts[0]["p_never"], "fails")
                if rules in (exclusive, overlap) and not mode:
                    self.assertEqual(verdicts[0]["at_most_one_do_safe"],
                                     "fails")
                    self.assertEqual(verdicts[0]["consistency"],
                                     "holds" if rules == exclusive
                                     else "fails")
                if rules == clash and not mode:
                    self.assertEqual(
                        [verdicts[0][p] for p in ("p_reach", "p_reach_deep",
                                                  "p_body", "p_body_deep")],
                        ["fails", "holds", "fails", "holds"])
                if rules == unstable and not mode:
                    self.assertEqual(verdicts[0]["p_g"], "fails")
                if rules == order and not mode:
                    self.assertEqual(
                        {k: verdicts[0][k] for k in
                         ("p_shut", "p_surf", "p_nosurf", "p_hold2")},
                        {"p_shut": "holds", "p_surf": "fails",
                         "p_nosurf": "holds", "p_hold2": "holds"})
        self.assertEqual(seen, {"holds", "fails"})

    def test_all_extensions_sees_the_other_choice(self):
        rules = self.write(
            "d_alarm :: resource(sensor, failure) :> alarm.\n"
            "d_quiet :: resource(mode, surface) :> ~alarm.\n"
            "s_alarm :: alarm -> do_safe(surface).\n"
            "f_hold  :: decision_failure(C) :> do_safe(hold).\n"
            "s_prec  :: do_safe(surface) -> ~do_safe(hold).\n")
        properties = self.write(
            "p_alarm :: resource(sensor, failure) -> do_safe(surface).\n")
        data = path("test", "data", "check")
        args = dict(rules=[rules], properties=properties,
                    contract=os.path.join(data, "small_contract.yaml"),
                    mission=os.path.join(data, "small_mission.yaml"))
        code, out, err = check(**args)
        self.assertEqual(code, 0, err)
        code, out, err = check("--all-extensions", **args)
        self.assertEqual(code, 1, err)
        alarm = results(out)["p_alarm"]
        self.assertEqual(alarm["verdict"], "fails")
        self.assertIn("resource(mode,surface)",
                      alarm["counterexamples"][0]["observations"])

    def test_broken_safety_rule_gives_a_counterexample(self):
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder)
        for rule_file in auv_rules():
            shutil.copy(rule_file, folder)
        safety = os.path.join(folder, "30_safety.pl")
        broken = self.replaced(
            safety, "s_water   :: water_ingress -> do_safe(shut_down).",
            "s_water   :: water_ingress, on_surface -> do_safe(shut_down).")
        with open(safety, "w") as handle:
            handle.write(broken)
        cx_dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, cx_dir)
        # p_water alone, without the built-in checks: the other properties
        # do not read s_water's conclusion differently, and the run stays
        # short.
        properties = self.write(
            "p_water :: resource(water_ingress, detected) -> "
            "do_safe(shut_down).\n")
        code, out, err = check("--counterexamples", cx_dir, "--no-builtins",
                               "--max-cases", BROKEN_MAX_CASES,
                               rules=auv_rules(folder), properties=properties)
        self.assertEqual(code, 1, err)
        self.assertEqual(list(results(out)), ["p_water"])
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

    def test_small_theory_is_decided(self):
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
        self.assertGreater(by_label["p_fix"]["evaluated"], 0)
        # With the USBL not captured, d_fix applies in every case: the
        # bounds settle the property without evaluating one.
        self.assertEqual(by_label["p_fix_alone"]["verdict"], "holds")
        self.assertEqual(by_label["p_fix_alone"]["evaluated"], 0)
        self.assertGreater(by_label["p_fix_alone"]["pruned"], 0)
        self.assertEqual(by_label["at_most_one_do_safe"]["verdict"], "holds")

    def test_all_extensions_sees_the_order_of_files(self):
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

#!/usr/bin/python3
"""The live theory during a mission (test/rostest/live_theory.test).

While the simulated AUV runs the nominal two-transect mission, this node
  1. reloads the rules with one more rule, "home after the first transect",
     and checks that the next cycle's Decision carries the new theory's
     hash and that the vehicle goes home once the first transect is done,
     never starting the second;
  2. reloads a copy with a syntax error: refused, naming the file and line,
     and the theory in force stays; rolls back to the shipped rules and
     forward again;
  3. asks ~what_if the water ingress were detected now: the answer must be
     what nmr_eval says of the same W_obs, and the next cycle must not
     change;
  4. reads the trace: each reload is a line of its own.
"""

import json
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import roslib.packages
import rospy
import rostest

from nmr_deliberation.msg import Decision, SkillStatus
from nmr_deliberation.srv import ReloadRules, RollbackRules, WhatIf

PKG = "nmr_deliberation"
NODE = "/decision_node"
HOME_AFTER_FIRST = (
    "% Added while the mission runs: once the first transect is filmed, no\n"
    "% transect is a goal any more, so the vehicle goes home.\n"
    "x_home_after_first :: transect_done(t1_start, t1_end), transect(A, B)\n"
    "                   -> ~goal(transect_done(A, B)).\n")
BROKEN = "x_fine :: resource(gps, captured) -> p.\nx_broken :: p -> .\n"


class LiveTheoryTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.decisions = {}
        self.statuses = []
        self.source = rospy.get_param("~rules_dir")
        self.nmr_eval = roslib.packages.find_node(PKG, "nmr_eval")[0]
        self.nmr_dir = rospy.get_param("~nmr_dir")
        self.trace = rospy.get_param("~trace_file")
        self.limit = rospy.get_param("~sim_time_limit", 1500.0)
        self.work = tempfile.mkdtemp(prefix="nmr_live_theory_")
        rospy.Subscriber(NODE + "/decision", Decision, self.on_decision,
                         queue_size=100)
        rospy.Subscriber("/skill_layer/status", SkillStatus, self.on_status,
                         queue_size=100)
        for name in ("reload_rules", "rollback_rules", "what_if"):
            rospy.wait_for_service(NODE + "/" + name, timeout=60)
        self.reload = rospy.ServiceProxy(NODE + "/reload_rules", ReloadRules)
        self.rollback = rospy.ServiceProxy(NODE + "/rollback_rules",
                                           RollbackRules)
        self.what_if = rospy.ServiceProxy(NODE + "/what_if", WhatIf)

    def tearDown(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def on_decision(self, msg):
        with self.lock:
            self.decisions[msg.cycle] = msg

    def on_status(self, msg):
        with self.lock:
            self.statuses.append(msg)

    def rules_copy(self, name, extra_file, extra_text):
        folder = os.path.join(self.work, name)
        shutil.copytree(self.source, folder)
        with open(os.path.join(folder, extra_file), "w") as f:
            f.write(extra_text)
        return folder

    def latest(self):
        with self.lock:
            return self.decisions[max(self.decisions)] if self.decisions else None

    def wait_for(self, what, predicate, wall_s=120.0):
        deadline = time.monotonic() + wall_s
        while time.monotonic() < deadline and not rospy.is_shutdown():
            value = predicate()
            if value:
                return value
            time.sleep(0.02)
        self.fail("timed out waiting for " + what)

    def skill_states(self):
        with self.lock:
            return [("%s(%s)" % (s.skill, ",".join(s.args)) if s.args
                     else s.skill, s.status) for s in self.statuses]

    def test_reload_rollback_and_what_if(self):
        first = self.wait_for("a first decision", self.latest)

        # 1. A rule added while the mission runs.
        good = self.rules_copy("home_after_first", "45_home_after_first.pl",
                               HOME_AFTER_FIRST)
        reply = self.reload(rules_dir=good)
        self.assertTrue(reply.ok, reply.errors)
        self.assertEqual(reply.errors, [])
        self.assertNotEqual(reply.hash, reply.previous_hash)
        self.assertEqual(reply.previous_hash, first.rules_hash)
        self.assertEqual(len(reply.files), 7)
        self.assertGreaterEqual(reply.checked_cycles, 1)
        swapped_at = self.latest().cycle
        after = self.wait_for(
            "a cycle after the reload",
            lambda: self.decisions.get(swapped_at + 1))
        self.assertEqual(after.rules_hash, reply.hash)
        good_hash = reply.hash

        # 2. A broken copy is refused with its file and line.
        broken = self.rules_copy("broken", "46_broken.pl", BROKEN)
        refused = self.reload(rules_dir=broken)
        self.assertFalse(refused.ok)
        self.assertEqual(refused.hash, good_hash)
        self.assertTrue(refused.errors, "no error given")
        where = os.path.join(broken, "46_broken.pl") + ":2:"
        self.assertTrue(refused.errors[0].startswith(where), refused.errors)
        refused_at = self.latest().cycle
        later = self.wait_for("a cycle after the refusal",
                              lambda: self.decisions.get(refused_at + 1))
        self.assertEqual(later.rules_hash, good_hash)

        # Back to the shipped rules, and forward again.
        back = self.rollback()
        self.assertTrue(back.ok, back.error)
        self.assertEqual((back.previous_hash, back.hash),
                         (good_hash, first.rules_hash))
        forward = self.rollback()
        self.assertTrue(forward.ok, forward.error)
        self.assertEqual(forward.hash, good_hash)
        self.assertEqual(len(forward.files), 7)

        # 3. What if water came in now?
        answer = self.what_if(add=["resource(water_ingress,detected)"],
                              remove=["resource(water_ingress,dry)"],
                              rules_dir="")
        self.assertTrue(answer.ok, answer.error)
        self.assertEqual(answer.rules_hash, good_hash)
        self.assertEqual(answer.safety_action, "shut_down")
        self.assertEqual(answer.outcome, "safety")
        self.assertEqual(answer.action, "shut_down")
        self.assertIn("do_safe(shut_down)", answer.added)
        extension = self.nmr_eval_extension(good, answer.observations)
        self.assertIn("do_safe(shut_down)", extension)
        self.assertEqual(
            sorted(x[len("goal("):-1] for x in extension
                   if x.startswith("goal(")), sorted(answer.goals))
        with self.lock:
            base = self.decisions.get(answer.cycle)
        if base is not None:
            self.assertEqual(sorted(set(extension) - set(base.extension)),
                             sorted(answer.added))
            self.assertEqual(sorted(set(base.extension) - set(extension)),
                             sorted(answer.removed))
        # The same question under other rules: the shipped ones, then the
        # broken copy, which is refused as a reload would be.
        shipped = self.what_if(add=["resource(water_ingress,detected)"],
                               remove=["resource(water_ingress,dry)"],
                               rules_dir=self.source)
        self.assertTrue(shipped.ok, shipped.error)
        self.assertEqual(shipped.rules_hash, first.rules_hash)
        self.assertEqual(shipped.safety_action, "shut_down")
        refused_question = self.what_if(add=[], remove=[], rules_dir=broken)
        self.assertFalse(refused_question.ok)
        self.assertIn(where, refused_question.error)
        asked_at = self.latest().cycle
        nxt = self.wait_for("a cycle after the what-if",
                            lambda: self.decisions.get(asked_at + 1))
        self.assertNotEqual(nxt.action, "shut_down")
        self.assertNotIn("do_safe(shut_down)", nxt.extension)
        # The theory in force came back after the question.
        self.assertEqual(nxt.rules_hash, good_hash)

        # The new rule at work: home after the first transect.
        self.wait_for(
            "the end of the mission",
            lambda: any(d.outcome == "mission_complete"
                        for d in list(self.decisions.values())),
            wall_s=300.0)
        states = self.skill_states()
        self.assertIn(("do_transect(t1_start,t1_end)", SkillStatus.SUCCESS),
                      states)
        self.assertIn(("go_home", SkillStatus.SUCCESS), states)
        skills = [skill for skill, _ in states]
        for never in ("do_transect(t2_start,t2_end)", "move_to(t1_end,t2_start)",
                      "shut_down"):
            self.assertNotIn(never, skills)

        # 4. The trace holds each reload as a line of its own.
        changes = []
        with open(self.trace) as f:
            for number, line in enumerate(f, start=1):
                record = json.loads(line)
                if record.get("kind") == "theory_change":
                    changes.append(record)
                else:
                    self.assertIn("cycle", record, "line %d" % number)
        self.assertEqual([(c["event"], c["ok"]) for c in changes],
                         [("reload", True), ("reload", False),
                          ("rollback", True), ("rollback", True)])
        self.assertEqual(changes[0]["old_hash"], first.rules_hash)
        self.assertEqual(changes[0]["new_hash"], good_hash)
        self.assertEqual(changes[1]["new_hash"], good_hash)
        self.assertTrue(changes[1]["errors"][0].startswith(where))

    def nmr_eval_extension(self, rules, observations):
        obs = os.path.join(self.work, "what_if.obs")
        with open(obs, "w") as f:
            f.write("\n".join(observations) + "\n")
        files = sorted(os.path.join(rules, name) for name in os.listdir(rules)
                       if name.endswith(".pl"))
        run = subprocess.run(
            [self.nmr_eval, "--json", "--nmr-dir", self.nmr_dir, "--obs", obs]
            + files, capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stderr)
        return json.loads(run.stdout)["extensions"][0]["literals"]


if __name__ == "__main__":
    rospy.init_node("live_theory")
    rostest.rosrun(PKG, "live_theory", LiveTheoryTest)

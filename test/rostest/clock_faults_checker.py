#!/usr/bin/python3
"""The decision node when /clock stops and when it goes back
(test/rostest/clock_faults.test; doc/decision_node_faults.md, "The clock").

This node runs the simulated AUV itself (auv_sim_node, parameters from the
.test file) and
  1. pauses it (SIGSTOP) once the mission runs: ROS time stops. Within a
     few wall seconds the decision node must publish a /diagnostics ERROR
     and log an ERROR saying that ROS time has not advanced, naming the
     latest trigger as the order in force; while paused it sends no
     trigger and publishes no Decision;
  2. resumes it (SIGCONT): a WARN says that time advances again, and the
     cycles resume;
  3. stops it and starts a new one, whose time starts from 0: a
     /diagnostics ERROR and an ERROR in the log say that ROS time went
     back (by at most the old time), and the node then works in the new
     timeline: Decisions stamped in it, and a trigger that the new
     simulator runs (RUNNING with that trigger's id).
"""

import os
import signal
import subprocess
import threading
import time
import unittest

import roslib.packages
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rosgraph_msgs.msg import Log

from nmr_deliberation.msg import Decision, SkillStatus, SkillTrigger

PKG = "nmr_deliberation"
NODE = "/decision_node"


class ClockFaultsTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.decisions = []   # (wall time, Decision)
        self.triggers = []    # (wall time, SkillTrigger)
        self.statuses = []    # (wall time, SkillStatus)
        self.errors = []      # (wall time, message) of the node's ERRORs
        self.logs = []        # (wall time, level, text) of the node's log
        rospy.Subscriber(NODE + "/decision", Decision,
                         self.keep(self.decisions), queue_size=100)
        rospy.Subscriber("/skill_layer/trigger", SkillTrigger,
                         self.keep(self.triggers), queue_size=100)
        rospy.Subscriber("/skill_layer/status", SkillStatus,
                         self.keep(self.statuses), queue_size=100)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics,
                         queue_size=100)
        rospy.Subscriber("/rosout", Log, self.on_log, queue_size=1000)
        self.sim_binary = roslib.packages.find_node(PKG, "auv_sim_node")[0]
        self.sim = None

    def tearDown(self):
        if self.sim and self.sim.poll() is None:
            self.sim.send_signal(signal.SIGCONT)
            self.sim.send_signal(signal.SIGINT)
            self.sim.wait(timeout=20)

    def keep(self, into):
        def callback(msg):
            with self.lock:
                into.append((time.monotonic(), msg))
        return callback

    def on_diagnostics(self, msg):
        with self.lock:
            for status in msg.status:
                if (status.name == NODE + ": decision cycle" and
                        status.level == DiagnosticStatus.ERROR):
                    self.errors.append((time.monotonic(), status.message))

    def on_log(self, msg):
        if msg.name == NODE:
            with self.lock:
                self.logs.append((time.monotonic(), msg.level, msg.msg))

    def start_sim(self):
        log = open(os.path.join(os.environ.get("ROS_HOME", "/tmp"),
                                "clock_faults_sim.log"), "a")
        self.sim = subprocess.Popen([self.sim_binary, "__name:=auv_sim"],
                                    stdout=log, stderr=subprocess.STDOUT)

    def wait_for(self, what, condition, timeout):
        """Waits up to `timeout` s of wall time for condition() (under the
        lock) to be true; fails naming `what` otherwise."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                value = condition()
            if value:
                return value
            time.sleep(0.05)
        self.fail("no %s within %.0f s of wall time" % (what, timeout))

    def since(self, items, start):
        return [m for t, m in items if t >= start]

    def log_since(self, level, text, start):
        return [m for t, l, m in self.logs
                if t >= start and l == level and text in m]

    def test_clock_stops_then_goes_back(self):
        self.start_sim()
        # The mission runs: a trigger sent, and cycles after it.
        first = self.wait_for("trigger of the mission",
                              lambda: list(self.triggers), 60.0)[0][0]
        self.wait_for("cycles after the first trigger",
                      lambda: len(self.since(self.decisions, first)) >= 3,
                      30.0)

        # 1. Paused: /clock stops.
        self.sim.send_signal(signal.SIGSTOP)
        paused = time.monotonic()
        with self.lock:
            last_trigger = self.triggers[-1][1]
            old_stamp = self.decisions[-1][1].header.stamp.to_sec()
        stalled = self.wait_for(
            "/diagnostics ERROR for the stopped clock",
            lambda: [m for t, m in self.errors
                     if t >= paused and "has not advanced" in m], 15.0)
        self.assertIn("no decision cycle runs and nothing is sent",
                      stalled[0])
        self.assertIn("the latest trigger (%d, " % last_trigger.id,
                      stalled[0])
        self.assertIn(") stays in force", stalled[0])
        self.wait_for("ERROR in the log for the stopped clock",
                      lambda: self.log_since(Log.ERROR, "has not advanced",
                                             paused), 5.0)
        # Still paused: every check repeats the ERROR, nothing is sent.
        time.sleep(2.5)
        with self.lock:
            # A cycle already running at the pause may end after it.
            late = [m for t, m in self.decisions if t >= paused + 1.0]
            sent = [m for t, m in self.triggers if t >= paused + 1.0]
            repeated = [m for t, m in self.errors
                        if t >= paused and "has not advanced" in m]
        self.assertEqual(late, [], "Decisions while the clock stood still")
        self.assertEqual(sent, [], "triggers while the clock stood still")
        self.assertGreaterEqual(len(repeated), 2)

        # 2. Resumed.
        self.sim.send_signal(signal.SIGCONT)
        resumed = time.monotonic()
        self.wait_for("WARN that time advances again",
                      lambda: self.log_since(Log.WARN, "advances again",
                                             resumed), 15.0)
        self.wait_for("a cycle after the resume",
                      lambda: self.since(self.decisions, resumed), 15.0)

        # 3. Restarted: a new simulator, whose time starts from 0.
        with self.lock:
            old_stamp = self.decisions[-1][1].header.stamp.to_sec()
        self.sim.send_signal(signal.SIGINT)
        self.sim.wait(timeout=20)
        restarted = time.monotonic()
        self.start_sim()
        back = self.wait_for(
            "/diagnostics ERROR for the clock going back",
            lambda: [m for t, m in self.errors
                     if t >= restarted and "went back by" in m], 20.0)
        self.assertIn("the readings and trigger times of the old timeline "
                      "are dropped", back[0])
        jumped = float(back[0].split("went back by ")[1].split(" s")[0])
        # By the old time less what the new simulator ran before the check.
        self.assertGreater(jumped, 0.0)
        self.assertLessEqual(jumped, old_stamp + 1.0)
        self.wait_for("ERROR in the log for the clock going back",
                      lambda: self.log_since(Log.ERROR, "went back by",
                                             restarted), 5.0)
        # The node works on in the new timeline: its cycles are stamped in
        # it, and it sends a trigger that the new simulator runs.
        with self.lock:
            jump = [t for t, m in self.errors
                    if t >= restarted and "went back by" in m][0]
        new = self.wait_for(
            "a Decision after the jump",
            lambda: self.since(self.decisions, jump), 30.0)
        trigger = self.wait_for(
            "a trigger after the jump",
            lambda: self.since(self.triggers, jump), 30.0)[0]
        self.wait_for(
            "RUNNING from the new simulator for trigger %d" % trigger.id,
            lambda: [s for s in self.since(self.statuses, restarted)
                     if s.id == trigger.id and
                     s.status == SkillStatus.RUNNING], 30.0)


if __name__ == "__main__":
    rospy.init_node("clock_faults")
    rostest.rosrun(PKG, "clock_faults", ClockFaultsTest)

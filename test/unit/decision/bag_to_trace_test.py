#!/usr/bin/env python3
"""Writes the demo trace's cycles as Decision messages into a bag, turns the
bag back into a trace with scripts/bag_to_trace, and replays it.

usage: bag_to_trace_test.py NMR_REPLAY SOURCE_DIR DEVEL_PYTHON_DIR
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


def records():
    path = os.path.join(SOURCE, "test", "data", "replay", "paper_run.jsonl")
    with open(path) as lines:
        return [json.loads(line) for line in lines]


def to_message(record):
    import rospy
    from nmr_deliberation.msg import BlockedDefault, Decision
    msg = Decision()
    msg.header.stamp = rospy.Time.from_sec(record["stamp"])
    for key, value in record.items():
        if key in ("stamp", "settings"):
            continue
        if key == "blocked_defaults":
            value = [BlockedDefault(**b) for b in value]
        setattr(msg, key, value)
    return msg


class BagToTraceTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="nmr_bag_to_trace_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def convert(self, *args):
        done = subprocess.run(
            [sys.executable, os.path.join(SOURCE, "scripts", "bag_to_trace"),
             *args], capture_output=True, text=True, timeout=120)
        return done.returncode, done.stdout, done.stderr

    def test_a_bag_of_decisions_becomes_the_trace_and_replays(self):
        import rosbag
        import rospy
        from std_msgs.msg import String
        bag_path = os.path.join(self.tmp, "mission.bag")
        with rosbag.Bag(bag_path, "w") as bag:
            for record in records():
                bag.write("/decision_node/decision", to_message(record),
                          rospy.Time.from_sec(record["stamp"]))
            bag.write("/rosout_text", String(data="not a decision"),
                      rospy.Time.from_sec(1.0))
        code, out, err = self.convert(bag_path)
        self.assertEqual(code, 0, err)
        lines = out.splitlines()
        self.assertEqual(len(lines), len(records()))
        for line, record in zip(lines, records()):
            del record["settings"]
            self.assertEqual(json.loads(line), record)
        trace = os.path.join(self.tmp, "trace.jsonl")
        with open(trace, "w") as file:
            file.write(out)
        done = subprocess.run(
            [NMR_REPLAY, "--rules", os.path.join(SOURCE, "rules", "auv"),
             trace], capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        self.assertIn("note: the trace records no settings", done.stdout)
        self.assertIn("\n0 of 14 cycles differ\n", done.stdout)
        # nmr_replay given the bag itself says what to do.
        done = subprocess.run([NMR_REPLAY, bag_path], capture_output=True,
                              text=True, timeout=60)
        self.assertEqual(done.returncode, 3)
        self.assertIn(bag_path + ": a rosbag, not a trace: scripts/"
                      "bag_to_trace", done.stderr)
        # A topic that is not one of Decisions is named.
        code, _, err = self.convert("--topic", "/rosout_text", bag_path)
        self.assertNotEqual(code, 0)
        self.assertIn("no topic /rosout_text of type "
                      "nmr_deliberation/Decision (there are: "
                      "/decision_node/decision)", err)

    def test_a_file_that_is_no_bag_is_named(self):
        path = os.path.join(self.tmp, "trace.jsonl")
        with open(path, "w") as file:
            file.write("{}\n")
        code, _, err = self.convert(path)
        self.assertNotEqual(code, 0)
        self.assertIn(path + ": not a readable bag", err)


if __name__ == "__main__":
    NMR_REPLAY = os.path.abspath(sys.argv[1])
    SOURCE = os.path.abspath(sys.argv[2])
    sys.path.insert(0, sys.argv[3])
    unittest.main(argv=sys.argv[:1])

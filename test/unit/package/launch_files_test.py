#!/usr/bin/python3
"""The launch files, loaded as roslaunch loads them (no master needed).

  launch_files_test.py SOURCE_DIR

- Every node they start clears its private namespace first
  (clear_params), so that a parameter an earlier run left on the master,
  which the node would refuse, does not stop this run.
- Every parameter of config/decision_node.yaml (set or commented out) can
  be given as an argument of decision.launch and of mission.launch, and
  reaches the decision node; every parameter of auv_sim_node can be given
  to sim.launch.
- fleet.launch gives each vehicle its namespace, scenario and trace, and
  the clock to the first vehicle alone.
Needs the package on ROS_PACKAGE_PATH (a sourced devel or install space).
"""

import os
import re
import sys
import unittest

import roslaunch.config
import roslaunch.xmlloader

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
LAUNCH = os.path.join(ROOT, "launch")
# The arguments a file needs, when it has no default.
REQUIRED = {"vehicle_and_shore.launch": ["vehicle_address:=127.0.0.2",
                                         "shore_address:=127.0.0.3"],
            "fleet_vehicle.launch": None}  # included only
# mission.launch names two arguments after its own use of them.
MISSION_ARGS = {"rules_dir": "rules", "mission": "mission_file"}
SIM_PARAMETERS = ["mission", "scenario", "vehicle", "time_scale", "step",
                  "publish_period", "publish_clock"]


def load(name, *args):
    config = roslaunch.config.ROSLaunchConfig()
    loader = roslaunch.xmlloader.XmlLoader()
    loader.load(os.path.join(LAUNCH, name), config, verbose=False,
                argv=["launch_files_test"] + list(args))
    return config


def decision_parameters():
    """The parameter names of config/decision_node.yaml, set or
    commented out (`# name: value`)."""
    with open(os.path.join(ROOT, "config", "decision_node.yaml"),
              encoding="utf-8") as f:
        return re.findall(r"^(?:# )?([a-z_]+):", f.read(), re.MULTILINE)


class LaunchFilesTest(unittest.TestCase):
    def test_every_node_clears_its_private_parameters(self):
        launch_files = [f for f in sorted(os.listdir(LAUNCH))
                        if f.endswith(".launch")]
        self.assertIn("mission.launch", launch_files)
        for name in launch_files:
            if REQUIRED.get(name, []) is None:
                continue
            config = load(name, "monitor:=true", *REQUIRED.get(name, []))
            self.assertTrue(config.nodes, name)
            for node in config.nodes:
                private = node.namespace + node.name + "/"
                self.assertIn(private, config.clear_params,
                              "%s: node %s lacks clear_params=\"true\"" %
                              (name, private))

    def test_every_decision_parameter_is_an_argument(self):
        names = decision_parameters()
        self.assertGreaterEqual(len(names), 14, names)
        for launch, node in (("decision.launch", "/decision_node"),
                             ("mission.launch", "/decision_node")):
            for name in names:
                arg = MISSION_ARGS.get(name, name) if launch == \
                    "mission.launch" else name
                value = "7.5" if name in ("rate", "planner_timeout",
                                        "max_observation_age",
                                        "status_timeout", "status_timeout_wall",
                                        "trace_max_size", "clock_timeout",
                                        ) else "/x/y"
                if name in ("diagnostics_window", "reload_check_cycles",
                            "fallback_error_cycles"):
                    value = "7"
                if name == "reload_timeout":
                    value = "7.5"
                if name == "watch_rules":
                    value = "True"
                if name == "planner_mode":
                    value = "process"
                config = load(launch, "%s:=%s" % (arg, value))
                param = config.params.get("%s/%s" % (node, name))
                self.assertIsNotNone(param, "%s %s:=%s" % (launch, arg, value))
                self.assertEqual(str(param.value), value,
                                 "%s %s:=%s sets %s to %r" % (
                                     launch, arg, value, name, param.value))

    def test_every_simulator_parameter_is_set_by_sim_launch(self):
        config = load("sim.launch", "publish_clock:=false", "step:=0.1")
        for name in SIM_PARAMETERS:
            self.assertIn("/auv_sim/" + name, config.params, name)
        self.assertIs(config.params["/auv_sim/publish_clock"].value, False)
        self.assertEqual(config.params["/auv_sim/step"].value, 0.1)

    def test_fleet_has_one_clock_and_a_namespace_per_vehicle(self):
        config = load("fleet.launch",
                      "scenarios:=nominal water_ingress battery_low",
                      "trace_dir:=/tmp/t")
        params = config.params
        for k, scenario in enumerate(("nominal", "water_ingress",
                                      "battery_low"), start=1):
            ns = "/auv%d" % k
            self.assertTrue(params[ns + "/auv_sim/scenario"].value.endswith(
                "/config/scenarios/%s.yaml" % scenario))
            self.assertEqual(params[ns + "/auv_sim/publish_clock"].value,
                             k == 1)
            self.assertEqual(params[ns + "/decision_node/trace_file"].value,
                             "/tmp/t/auv%d.jsonl" % k)
        self.assertEqual(sorted(n.namespace for n in config.nodes),
                         ["/auv1/"] * 2 + ["/auv2/"] * 2 + ["/auv3/"] * 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

// The simulated AUV's skill node: a thin ROS bridge around
// sim::AuvSimulator. By default it owns the clock: every iteration of its
// loop (paced on wall time, `time_scale` simulated seconds per wall second)
// advances the simulation by `step` seconds and publishes /clock, so that
// the nodes that use_sim_time run as fast as the simulation does. With
// ~publish_clock false it follows the /clock of another node instead (one
// clock per ROS graph: the other vehicles of a fleet follow the first
// one's), stepping whenever the clock is a step ahead of the simulation.
//
// Private parameters (any other one is refused at start):
//   ~mission         path of the mission file (default: the package's
//                    config/missions/two_transects.yaml)
//   ~scenario        path of a scenario file; "" (default): no fault
//   ~vehicle         path of the vehicle file (default: the package's
//                    config/auv_sim.yaml)
//   ~time_scale      simulated seconds per wall second (default 1.0)
//   ~step            simulated seconds per iteration (default 0.05)
//   ~publish_period  simulated seconds between two publications of the
//                    resources and data (default 0.2)
//   ~publish_clock   true (default): publish /clock, paced by time_scale;
//                    false: follow /clock (time_scale unused; needs
//                    /use_sim_time)
// Topics, relative to the node's namespace but /clock: publishes /clock
// (rosgraph_msgs/Clock, every step, when ~publish_clock),
// skill_layer/resources and skill_layer/data (every publish_period),
// skill_layer/status (on every status change, and the latest status, the
// current execution's, again every publish_period after the resources);
// subscribes to skill_layer/trigger. During a silence fault nothing is
// published on the skill_layer topics, during a status_loss fault no
// status; when a silence ends, the latest status is published again.
#ifndef NMR_DELIBERATION_NODE_AUV_SIM_NODE_H_
#define NMR_DELIBERATION_NODE_AUV_SIM_NODE_H_

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "nmr_deliberation/DataValues.h"
#include "nmr_deliberation/ResourceStates.h"
#include "nmr_deliberation/SkillStatus.h"
#include "nmr_deliberation/SkillTrigger.h"
#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/sim/auv_simulator.h"

namespace nmr_deliberation::node {

struct AuvSimNodeOptions {
  std::string mission;
  std::string scenario;  // empty: no fault
  std::string vehicle;
  double time_scale = 1.0;      // sim s per wall s
  double step = 0.05;           // sim s
  double publish_period = 0.2;  // sim s
  bool publish_clock = true;    // false: follow /clock
};

// Validates the node's private parameters (name relative to the node, e.g.
// "time_scale") into options. `package_dir` supplies the default mission
// and vehicle files; "" leaves them required. Unknown names, wrong types
// and out-of-range values are errors naming the parameter.
Expected<AuvSimNodeOptions> AuvSimOptionsFromParameters(
    const std::map<std::string, XmlRpc::XmlRpcValue>& parameters,
    const std::string& package_dir);

// Reads the private parameters of `private_node` and validates them.
Expected<AuvSimNodeOptions> LoadAuvSimNodeOptions(
    const ros::NodeHandle& private_node);

// Loads the mission, vehicle and scenario files the options name.
Expected<sim::AuvSimulator> BuildSimulator(const AuvSimNodeOptions& options);

// Pure conversions, stamped with simulated time.
ResourceStates ToResourceStatesMsg(
    const std::vector<std::pair<std::string, std::string>>& states,
    double sim_time);
DataValues ToDataValuesMsg(const std::vector<sim::DataReading>& data,
                           double sim_time);
SkillStatus ToSkillStatusMsg(const sim::SkillStatusEvent& event);
sim::SkillCall FromSkillTriggerMsg(const SkillTrigger& msg);
rosgraph_msgs::Clock ToClockMsg(double sim_time);

class AuvSimNode {
 public:
  AuvSimNode(ros::NodeHandle& node, const AuvSimNodeOptions& options,
             sim::AuvSimulator simulator);

  // Steps, publishes and handles triggers until ROS shuts down.
  void Run();

 private:
  void OnTrigger(const SkillTrigger::ConstPtr& msg);
  void StepOnce();
  void FollowClock();
  void PublishStatus(const sim::SkillStatusEvent& event);

  AuvSimNodeOptions options_;
  sim::AuvSimulator sim_;
  ros::Publisher clock_pub_;
  ros::Publisher resources_pub_;
  ros::Publisher data_pub_;
  ros::Publisher status_pub_;
  ros::Subscriber trigger_sub_;
  double next_publish_ = 0.0;  // sim s
  bool was_silent_ = false;
  bool statuses_were_lost_ = false;
};

// The whole node after ros::init: options, simulator, loop. Returns the
// process exit code (non-zero on a configuration error).
int RunAuvSimNode();

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_AUV_SIM_NODE_H_

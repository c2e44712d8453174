// The decision node: a thin bridge between the skill layer's topics and the
// ROS-free decision::Deliberator (README.md, "The decision node").
#ifndef NMR_DELIBERATION_NODE_DECISION_NODE_H_
#define NMR_DELIBERATION_NODE_DECISION_NODE_H_

#include <map>
#include <optional>
#include <string>

#include <ros/ros.h>

#include "nmr_deliberation/DataValues.h"
#include "nmr_deliberation/Explain.h"
#include "nmr_deliberation/GetExtension.h"
#include "nmr_deliberation/ResourceStates.h"
#include "nmr_deliberation/SkillStatus.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/stage_statistics.h"
#include "nmr_deliberation/decision/trace_writer.h"

namespace nmr_deliberation::node {

class DecisionNode {
 public:
  // Subscribes, advertises and starts the cycle timer at options.rate_hz
  // (ROS time: simulated time when /use_sim_time is set). Everything runs
  // on the thread that spins, the one that created the engine.
  DecisionNode(ros::NodeHandle& node, ros::NodeHandle& private_node,
               const decision::Options& options,
               decision::Deliberator& deliberator,
               std::optional<decision::TraceWriter> trace);

 private:
  void OnTimer(const ros::TimerEvent& event);
  void RunCycle();
  void OnResources(const ResourceStates::ConstPtr& msg);
  void OnData(const DataValues::ConstPtr& msg);
  void OnStatus(const SkillStatus::ConstPtr& msg);
  bool OnGetExtension(GetExtension::Request& request,
                      GetExtension::Response& response);
  bool OnExplain(Explain::Request& request, Explain::Response& response);
  void Log(const decision::Decision& decision);
  void PublishDiagnostics(const decision::Decision& decision);
  // At most once every kExtensionsCheckPeriod of ROS time: whether the
  // theory has several extensions under the cycle's observations (WARN
  // in the log and on /diagnostics when it has).
  void CheckExtensions(const ros::Time& now);

  decision::Options options_;
  decision::Deliberator& deliberator_;
  std::optional<decision::TraceWriter> trace_;
  std::string node_name_;
  std::map<std::string, decision::StageStatistics> stages_;
  ros::Time extensions_checked_;
  bool several_extensions_ = false;
  std::string extensions_note_ = "not checked yet";

  ros::Subscriber resources_sub_;
  ros::Subscriber data_sub_;
  ros::Subscriber status_sub_;
  ros::Publisher trigger_pub_;
  ros::Publisher decision_pub_;
  ros::Publisher diagnostics_pub_;
  ros::ServiceServer get_extension_srv_;
  ros::ServiceServer explain_srv_;
  ros::Timer timer_;
};

// Reads the parameters, creates the engine, loads the theory, the mission
// and the domain, and spins until shutdown. Returns the process's exit
// code: 1, after an ERROR naming the cause, when the configuration is bad.
int RunDecisionNode();

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_DECISION_NODE_H_

// The decision node: a thin bridge between the skill layer's topics and the
// ROS-free decision::Deliberator (doc/decision_node.md).
#ifndef NMR_DELIBERATION_NODE_DECISION_NODE_H_
#define NMR_DELIBERATION_NODE_DECISION_NODE_H_

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "nmr_deliberation/DataValues.h"
#include "nmr_deliberation/Explain.h"
#include "nmr_deliberation/GetExtension.h"
#include "nmr_deliberation/ReloadRules.h"
#include "nmr_deliberation/Reset.h"
#include "nmr_deliberation/ResourceStates.h"
#include "nmr_deliberation/RollbackRules.h"
#include "nmr_deliberation/SkillStatus.h"
#include "nmr_deliberation/WhatIf.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/health.h"
#include "nmr_deliberation/decision/live_theory.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/stage_statistics.h"
#include "nmr_deliberation/decision/trace_writer.h"
#include "nmr_deliberation/reasoning/engine.h"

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
  ~DecisionNode();

  // Serves ~reload_rules, ~rollback_rules and ~what_if, and watches the
  // rules folder when options.watch_rules is set. Their callbacks run on a
  // thread of their own, which copies and checks rule folders out of
  // process (decision::LiveTheory); what needs the engine (loading a
  // checked theory, a what-if evaluation) is handed to the cycle's thread
  // and runs there between two cycles. `engine` and `live` must outlive the
  // node; `live` holds the theory in force.
  void ServeLiveTheory(ros::NodeHandle& private_node, reasoning::Engine& engine,
                       decision::LiveTheory& live);

 private:
  void OnTimer(const ros::TimerEvent& event);
  void RunCycle();
  void OnResources(const ResourceStates::ConstPtr& msg);
  void OnData(const DataValues::ConstPtr& msg);
  void OnStatus(const SkillStatus::ConstPtr& msg);
  // A skill_layer/`topic` message with a field that is not UTF-8, dropped:
  // a throttled warning naming the field.
  void WarnInvalidText(const char* topic, const Error& error);
  bool OnGetExtension(GetExtension::Request& request,
                      GetExtension::Response& response);
  bool OnExplain(Explain::Request& request, Explain::Response& response);
  bool OnReset(Reset::Request& request, Reset::Response& response);
  void Log(const decision::Decision& decision, const decision::Health& health);
  void PublishDiagnostics(const decision::Decision& decision,
                          const decision::Health& health,
                          std::uint64_t missed_periods);
  // At most once every kExtensionsCheckPeriod of ROS time: how many
  // extensions the theory has under the cycle's observations and where
  // they differ (the `extensions` value of /diagnostics; INFO in the log
  // each time the literals they differ on change).
  void CheckExtensions(const ros::Time& now);
  // Every ~clock_timeout of wall time, whether ROS time moves or not.
  void OnWatchdog(const ros::WallTimerEvent& event);
  // Checks ROS time `now` against the wall clock: logs and reports a stall
  // or a jump back, and after a jump back drops the old timeline. False
  // while ROS time stands still.
  bool CheckClock(double now);
  void PublishClockDiagnostics(const std::string& message);
  // The messages received since the last call, delivered (the planner's
  // wait, decision::Deliberator::SetObservationPoll); true if any.
  bool DeliverObservations();

  // The live theory (ServeLiveTheory).
  struct TheoryChangeResult {
    bool ok = false;
    std::string hash;           // in force after the change
    std::string previous_hash;  // in force before it
    std::vector<std::string> files;
    std::vector<std::string> errors;
    int checked_cycles = 0;
  };
  bool OnReloadRules(ReloadRules::Request& request,
                     ReloadRules::Response& response);
  bool OnRollbackRules(RollbackRules::Request& request,
                       RollbackRules::Response& response);
  bool OnWhatIf(WhatIf::Request& request, WhatIf::Response& response);
  void OnWatchTimer(const ros::TimerEvent& event);
  // Copies, checks and installs `dir` (on the thread that calls it, but for
  // the installation); `event` is "reload" or "watch".
  TheoryChangeResult Reload(const std::string& dir, const std::string& event);
  // Runs `job` on the cycle's thread and waits for it; false if the node
  // shuts down first.
  bool RunOnCycleThread(const std::function<void()>& job);
  // On the cycle's thread: the trace line, the log line, /diagnostics.
  void RecordTheoryChange(const decision::TheoryChange& change);
  void PublishRulesDiagnostics();

  decision::Options options_;
  decision::Deliberator& deliberator_;
  std::optional<decision::TraceWriter> trace_;
  std::string node_name_;
  std::map<decision::Stage, decision::StageStatistics> stages_;
  decision::HealthMonitor health_;
  decision::ClockWatch clock_watch_;
  // ROS time of the latest cycle; unset before one and after a pause.
  std::optional<double> last_cycle_time_;
  bool observations_arrived_ = false;
  // Set while a cycle runs: the services answer "busy" if called from
  // inside it (the planner's wait delivers pending callbacks).
  bool in_cycle_ = false;
  // Unknown resource names and (name, state) pairs already warned about.
  std::set<std::string> warned_names_;
  std::set<std::pair<std::string, std::string>> warned_states_;
  // Statuses ignored so far, for the throttled warnings.
  std::uint64_t foreign_statuses_ = 0;
  std::uint64_t unknown_status_values_ = 0;
  std::uint64_t invalid_text_messages_ = 0;
  // A cycle has run since the start or the latest ~reset.
  bool cycled_ = false;
  ros::Time extensions_checked_;
  std::vector<std::string> extensions_disputed_;
  std::string extensions_note_ = "not checked yet";

  ros::Subscriber resources_sub_;
  ros::Subscriber data_sub_;
  ros::Subscriber status_sub_;
  ros::Publisher trigger_pub_;
  ros::Publisher decision_pub_;
  ros::Publisher diagnostics_pub_;
  ros::ServiceServer get_extension_srv_;
  ros::ServiceServer explain_srv_;
  ros::ServiceServer reset_srv_;
  ros::Timer timer_;
  ros::WallTimer watchdog_;

  reasoning::Engine* engine_ = nullptr;
  decision::LiveTheory* live_ = nullptr;
  // The W_obs of the latest cycles, newest last (the cycle's thread only).
  std::deque<std::vector<std::string>> recent_observations_;
  // The latest theory change that was refused, for /diagnostics; empty once
  // one succeeds (the cycle's thread only).
  std::string refused_change_;
  ros::CallbackQueue live_queue_;
  std::unique_ptr<ros::AsyncSpinner> live_spinner_;
  std::mutex change_mutex_;  // one reload, rollback or what-if at a time
  std::optional<decision::FolderWatch> watch_;
  ros::ServiceServer reload_srv_;
  ros::ServiceServer rollback_srv_;
  ros::ServiceServer what_if_srv_;
  ros::WallTimer watch_timer_;
};

// Reads the parameters, creates the engine, loads the theory, the mission
// and the domain, and spins until shutdown. Returns the process's exit
// code: 1, after an ERROR naming the cause, when the configuration is bad.
int RunDecisionNode();

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_DECISION_NODE_H_

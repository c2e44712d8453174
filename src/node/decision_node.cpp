#include "nmr_deliberation/node/decision_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <utility>

#include "nmr_deliberation/SkillTrigger.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/decision/session_planner.h"
#include "nmr_deliberation/node/msg_conversion.h"
#include "nmr_deliberation/node/parameters.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::node {
namespace {

constexpr const char* kStages[] = {"extension", "planning", "verification",
                                   "fallback", "total"};

double StageValue(const decision::Decision& d, const std::string& stage) {
  if (stage == "extension") return d.extension_ms;
  if (stage == "planning") return d.planning_ms;
  if (stage == "verification") return d.verification_ms;
  if (stage == "fallback") return d.fallback_ms;
  return d.total_ms;
}

std::string Fixed(double value) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << value;
  return out.str();
}

}  // namespace

DecisionNode::DecisionNode(ros::NodeHandle& node, ros::NodeHandle& private_node,
                           const decision::Options& options,
                           decision::Deliberator& deliberator,
                           std::optional<decision::TraceWriter> trace)
    : options_(options),
      deliberator_(deliberator),
      trace_(std::move(trace)),
      node_name_(ros::this_node::getName()) {
  for (const char* stage : kStages) {
    stages_.emplace(stage, decision::StageStatistics(static_cast<std::size_t>(
                               options_.diagnostics_window)));
  }
  resources_sub_ = node.subscribe("skill_layer/resources", 10,
                                  &DecisionNode::OnResources, this);
  data_sub_ =
      node.subscribe("skill_layer/data", 10, &DecisionNode::OnData, this);
  status_sub_ =
      node.subscribe("skill_layer/status", 100, &DecisionNode::OnStatus, this);
  trigger_pub_ = node.advertise<SkillTrigger>("skill_layer/trigger", 10);
  decision_pub_ =
      private_node.advertise<nmr_deliberation::Decision>("decision", 100);
  diagnostics_pub_ =
      node.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  get_extension_srv_ = private_node.advertiseService(
      "get_extension", &DecisionNode::OnGetExtension, this);
  explain_srv_ =
      private_node.advertiseService("explain", &DecisionNode::OnExplain, this);
  timer_ = node.createTimer(ros::Duration(1.0 / options_.rate_hz),
                            &DecisionNode::OnTimer, this);
}

void DecisionNode::OnTimer(const ros::TimerEvent&) {
  try {
    RunCycle();
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("decision cycle failed: " << e.what());
  }
}

void DecisionNode::RunCycle() {
  // Until the skill layer has spoken once, there is nothing to decide on: a
  // node started before the skill layer would otherwise act on the
  // silent-skill-layer fallback for a vehicle it knows nothing about.
  if (!deliberator_.observations().HasReceived()) {
    ROS_INFO_THROTTLE(5.0,
                      "waiting for the skill layer: nothing received yet on "
                      "%s or %s",
                      resources_sub_.getTopic().c_str(),
                      data_sub_.getTopic().c_str());
    return;
  }
  const ros::Time now = ros::Time::now();
  const decision::Decision decision = deliberator_.Cycle(now.toSec());
  if (decision.trigger_id != 0) {
    trigger_pub_.publish(ToTrigger(decision, now));
  }
  decision_pub_.publish(ToMsg(decision));
  if (trace_) {
    if (auto written = trace_->Write(decision); !written) {
      ROS_ERROR_STREAM_THROTTLE(10.0, written.error().message);
    }
  }
  Log(decision);
  PublishDiagnostics(decision);
}

void DecisionNode::Log(const decision::Decision& decision) {
  const std::string line = decision::Summary(decision);
  if (decision.outcome == decision::outcome::kMissionComplete) {
    // Reported once; the cycles that follow while it stays complete go to
    // DEBUG.
    if (decision.mission_complete_news) {
      ROS_INFO_STREAM(line);
      ROS_INFO_STREAM("mission complete: " << decision.reason
                                           << "; waiting for a new goal");
    } else {
      ROS_DEBUG_STREAM(line);
    }
    return;
  }
  if (decision.outcome == decision::outcome::kFallback &&
      decision.action.empty()) {
    ROS_ERROR_STREAM(line);
    return;
  }
  ROS_INFO_STREAM(line);
}

void DecisionNode::PublishDiagnostics(const decision::Decision& decision) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = node_name_ + ": decision cycle";
  status.hardware_id = node_name_;
  const double period_ms = 1000.0 / options_.rate_hz;
  if (decision.total_ms > period_ms) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "cycle " + std::to_string(decision.cycle) + " took " +
                     Fixed(decision.total_ms) + " ms, over its period of " +
                     Fixed(period_ms) + " ms";
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message =
        "cycle " + std::to_string(decision.cycle) + ": " + decision.outcome;
  }
  auto add = [&status](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  add("cycle", std::to_string(decision.cycle));
  add("outcome", decision.outcome);
  add("period ms", Fixed(period_ms));
  for (const char* stage : kStages) {
    decision::StageStatistics& stats = stages_.at(stage);
    stats.Add(StageValue(decision, stage));
    const std::string name(stage);
    add(name + " last ms", Fixed(stats.last()));
    add(name + " mean ms", Fixed(stats.Mean()));
    add(name + " p99 ms", Fixed(stats.P99()));
  }
  add("window cycles", std::to_string(stages_.at("total").count()));
  add("inferences", std::to_string(decision.inferences));
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(status);
  diagnostics_pub_.publish(array);
}

void DecisionNode::OnResources(const ResourceStates::ConstPtr& msg) {
  try {
    AddToStore(*msg, ros::Time::now(), deliberator_.observations());
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("resources message dropped: " << e.what());
  }
}

void DecisionNode::OnData(const DataValues::ConstPtr& msg) {
  try {
    AddToStore(*msg, ros::Time::now(), deliberator_.observations());
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("data message dropped: " << e.what());
  }
}

void DecisionNode::OnStatus(const SkillStatus::ConstPtr& msg) {
  try {
    if (!AddToStore(*msg, deliberator_.observations())) {
      ROS_WARN_STREAM("skill status of trigger "
                      << msg->id << " ignored: unknown status value "
                      << static_cast<int>(msg->status));
    }
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("skill status dropped: " << e.what());
  }
}

bool DecisionNode::OnGetExtension(GetExtension::Request&,
                                  GetExtension::Response& response) {
  try {
    const auto& last = deliberator_.last();
    if (!last) {
      response.ok = false;
      response.error = "no decision cycle has run yet";
      return true;
    }
    response.ok = true;
    response.cycle = last->cycle;
    response.inconsistent = last->inconsistent;
    response.conflict = last->conflict;
    response.observations = last->observations;
    response.extension = last->extension;
    response.applied_defaults = last->applied_defaults;
    for (const auto& blocked : last->blocked_defaults) {
      response.blocked_defaults.push_back(ToMsg(blocked));
    }
    response.goals = last->goals;
    response.outcome = last->outcome;
    response.action = last->action;
    response.action_args = last->action_args;
  } catch (const std::exception& e) {
    response.ok = false;
    response.error = e.what();
  }
  return true;
}

bool DecisionNode::OnExplain(Explain::Request& request,
                             Explain::Response& response) {
  try {
    auto explanation = deliberator_.Explain(request.literal);
    if (!explanation.ok()) {
      response.ok = false;
      response.error = ToString(explanation.error());
      return true;
    }
    response.ok = true;
    response.literal_read = explanation->literal;
    response.holds = explanation->holds;
    response.explanation = explanation->text;
  } catch (const std::exception& e) {
    response.ok = false;
    response.error = e.what();
  }
  return true;
}

int RunDecisionNode() {
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  auto options = LoadOptions(private_node);
  if (!options.ok()) {
    ROS_ERROR_STREAM("bad configuration: " << options.error().message);
    return 1;
  }
  auto engine =
      reasoning::Engine::Create(reasoning::EngineOptions{options->nmr_dir});
  if (!engine.ok()) {
    ROS_ERROR_STREAM("~nmr_dir: the reasoning engine does not start: "
                     << ToString(engine.error()));
    return 1;
  }
  auto files = decision::RuleFiles(options->rules_dir);
  if (!files.ok()) {
    ROS_ERROR_STREAM("~rules_dir: " << files.error().message);
    return 1;
  }
  auto theory = (*engine)->LoadTheory(*files);
  if (!theory.ok()) {
    ROS_ERROR_STREAM(
        "~rules_dir: the theory does not load: " << ToString(theory.error()));
    return 1;
  }
  auto mission = decision::LoadMission(options->mission);
  if (!mission.ok()) {
    ROS_ERROR_STREAM("~mission: " << mission.error().message);
    return 1;
  }
  auto writer = decision::ProblemWriter::FromDomainFile(options->domain,
                                                        mission->Objects());
  if (!writer.ok()) {
    ROS_ERROR_STREAM("~domain: " << writer.error().message);
    return 1;
  }
  std::optional<decision::TraceWriter> trace;
  if (!options->trace_file.empty()) {
    auto opened = decision::TraceWriter::Open(options->trace_file);
    if (!opened.ok()) {
      ROS_ERROR_STREAM("~trace_file: " << opened.error().message);
      return 1;
    }
    trace = std::move(opened).value();
  }
  // "session": ffplan_serve kept running, one problem per cycle; "process":
  // a process per cycle (options->planner_mode, resolved and checked).
  const std::unique_ptr<decision::Planner> planner = decision::MakePlanner(
      options->planner_mode, options->planner_argv, options->domain,
      std::chrono::milliseconds(
          static_cast<long>(std::llround(options->planner_timeout_s * 1000))));
  decision::SteadyClock clock;
  decision::DeliberatorOptions cycle_options;
  cycle_options.max_observation_age = options->max_observation_age_s;
  cycle_options.rules_hash = theory->hash;
  decision::Deliberator deliberator(cycle_options, *mission, *writer, **engine,
                                    *planner, clock);

  std::string command;
  for (const auto& word : options->planner_argv) {
    command += (command.empty() ? "" : " ") + word;
  }
  ROS_INFO_STREAM("theory: "
                  << theory->files.size() << " files, " << theory->defaults
                  << " defaults, " << theory->w_rules << " W rules, hash "
                  << theory->hash << " (" << options->rules_dir << ")");
  ROS_INFO_STREAM("mission " << mission->name << ": "
                             << mission->waypoints.size() << " waypoints, "
                             << mission->transects.size() << " transects");
  ROS_INFO_STREAM("planner: " << command << " (" << options->planner_mode
                              << " mode, timeout " << options->planner_timeout_s
                              << " s); cycle at " << options->rate_hz << " Hz");
  DecisionNode decision_node(node, private_node, *options, deliberator,
                             std::move(trace));
  ros::spin();
  return 0;
}

}  // namespace nmr_deliberation::node

#include "nmr_deliberation/node/decision_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/callback_queue.h>

#include <boost/make_shared.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <future>
#include <memory>
#include <sstream>
#include <utility>

#include "nmr_deliberation/SkillTrigger.h"
#include "nmr_deliberation/decision/deliberation.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/node/msg_conversion.h"
#include "nmr_deliberation/node/parameters.h"
#include "nmr_deliberation/node/service_answer.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::node {
namespace {

// How often the node compares the extensions (ROS time): one
// ComputeAllExtensions(kExtensionsCompared), a few milliseconds for
// rules/auv.
const ros::Duration kExtensionsCheckPeriod(10.0);
// The extensions compared at each check, at most.
constexpr std::size_t kExtensionsCompared = 16;
// The disputed literals a note names, at most.
constexpr std::size_t kDisputedNamed = 8;

// The `extensions` value of /diagnostics: "one", or "3: the priority
// order chose one; they differ on a, b" ("16+" when there are more).
std::string ExtensionsNote(const decision::ExtensionsSummary& summary) {
  if (!summary.several()) return summary.count == 0 ? "none" : "one";
  std::string note = std::to_string(summary.count) + (summary.cut ? "+" : "") +
                     ": the priority order chose one; they differ on ";
  for (std::size_t i = 0; i < summary.disputed.size() && i < kDisputedNamed;
       ++i) {
    note += (i == 0 ? "" : ", ") + summary.disputed[i];
  }
  if (summary.disputed.size() > kDisputedNamed) {
    note += " and " + std::to_string(summary.disputed.size() - kDisputedNamed) +
            " more";
  }
  return note;
}

std::string Fixed(double value) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << value;
  return out.str();
}

// A job for the cycle's thread, queued on the global callback queue that
// thread spins.
class JobCallback : public ros::CallbackInterface {
 public:
  // `busy` set: the queue keeps the job for later (the planner's wait
  // delivers the global queue's callbacks in the middle of a cycle).
  JobCallback(std::function<void()> job, const bool* busy)
      : job_(std::move(job)), busy_(busy) {}
  CallResult call() override {
    job_();
    return Success;
  }
  bool ready() override { return busy_ == nullptr || !*busy_; }

 private:
  std::function<void()> job_;
  const bool* busy_;
};

// How long the folder must stay quiet before a watched change is reloaded.
constexpr std::chrono::milliseconds kWatchQuiet(500);

std::string FirstOf(const std::vector<std::string>& errors) {
  if (errors.empty()) return "no reason given";
  return errors.front() +
         (errors.size() > 1
              ? " (and " + std::to_string(errors.size() - 1) + " more)"
              : "");
}

}  // namespace

DecisionNode::DecisionNode(ros::NodeHandle& node, ros::NodeHandle& private_node,
                           const decision::Options& options,
                           decision::Deliberator& deliberator,
                           std::optional<decision::TraceWriter> trace)
    : options_(options),
      deliberator_(deliberator),
      trace_(std::move(trace)),
      node_name_(ros::this_node::getName()),
      health_(1.0 / options.rate_hz, options.fallback_error_cycles),
      clock_watch_(options.clock_timeout_s) {
  for (const decision::Stage stage : decision::kStages) {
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
  deliberator_.SetObservationPoll([this] { return DeliverObservations(); });
  reset_srv_ =
      private_node.advertiseService("reset", &DecisionNode::OnReset, this);
  timer_ = node.createTimer(ros::Duration(1.0 / options_.rate_hz),
                            &DecisionNode::OnTimer, this);
  watchdog_ = node.createWallTimer(ros::WallDuration(options_.clock_timeout_s),
                                   &DecisionNode::OnWatchdog, this);
}

bool DecisionNode::DeliverObservations() {
  observations_arrived_ = false;
  ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0));
  return observations_arrived_;
}

void DecisionNode::OnWatchdog(const ros::WallTimerEvent&) {
  try {
    CheckClock(ros::Time::now().toSec());
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("clock watchdog failed: " << e.what());
  }
}

bool DecisionNode::CheckClock(double now) {
  const decision::ClockWatch::Reading reading =
      clock_watch_.Check(now, ros::WallTime::now().toSec());
  using Event = decision::ClockWatch::Event;
  std::ostringstream text;
  switch (reading.event) {
    case Event::kNone:
      return true;
    case Event::kStalled: {
      text << "ROS time has not advanced for " << Fixed(reading.stalled_for_s)
           << " s of wall time (/clock stopped?): no decision cycle runs and "
              "nothing is sent";
      if (const auto latest = deliberator_.observations().LatestSkill()) {
        text << "; the latest trigger (" << latest->id << ", "
             << latest->call.ToTerm() << ") stays in force";
      }
      ROS_ERROR_STREAM(text.str());
      PublishClockDiagnostics(text.str());
      return false;
    }
    case Event::kResumed:
      ROS_WARN_STREAM("ROS time advances again after "
                      << Fixed(reading.stalled_for_s)
                      << " s of wall time standing still");
      return true;
    case Event::kJumpedBack:
      text << "ROS time went back by " << Fixed(reading.jumped_by_s)
           << " s (simulator or bag restarted): the readings and trigger "
              "times of the old timeline are dropped; waiting for the skill "
              "layer";
      ROS_ERROR_STREAM(text.str());
      deliberator_.observations().ClockWentBack();
      last_cycle_time_.reset();
      PublishClockDiagnostics(text.str());
      return true;
  }
  return true;
}

void DecisionNode::PublishClockDiagnostics(const std::string& message) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = node_name_ + ": decision cycle";
  status.hardware_id = node_name_;
  status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  status.message = message;
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(status);
  diagnostics_pub_.publish(array);
}

DecisionNode::~DecisionNode() {
  // The live-theory thread first: its callbacks use this object.
  if (live_spinner_) live_spinner_->stop();
}

void DecisionNode::OnTimer(const ros::TimerEvent&) {
  try {
    RunCycle();
  } catch (const std::exception& e) {
    in_cycle_ = false;
    ROS_ERROR_STREAM("decision cycle failed: " << e.what());
  }
}

void DecisionNode::RunCycle() {
  const ros::Time now = ros::Time::now();
  if (!CheckClock(now.toSec())) return;
  // Until the skill layer has published both its resources and its data,
  // there is nothing to decide on: a node started before the skill layer
  // would otherwise act on the silent-skill-layer fallback for a vehicle it
  // knows nothing about, and one that has the data but not yet the
  // resources sees a vehicle without localisation and sends it home.
  if (!deliberator_.observations().HasReceived()) {
    last_cycle_time_.reset();
    ROS_INFO_THROTTLE(5.0,
                      "waiting for the skill layer: nothing received yet on "
                      "%s or %s",
                      resources_sub_.getTopic().c_str(),
                      data_sub_.getTopic().c_str());
    return;
  }
  // Nor before the skill layer's trigger subscription is connected: the
  // first trigger would be lost (nothing queues it), and the skill it
  // starts late, once sent again. Checked until the first cycle only: later,
  // a lost skill layer is the status timeout's and the silence's to handle.
  if (!cycled_ && trigger_pub_.getNumSubscribers() == 0) {
    last_cycle_time_.reset();
    ROS_INFO_THROTTLE(5.0,
                      "waiting for the skill layer: no subscriber yet on "
                      "%s",
                      trigger_pub_.getTopic().c_str());
    return;
  }
  cycled_ = true;
  // A cycle that overran its period delays the next one: ROS's timer skips
  // the periods it missed, it does not queue them.
  const std::uint64_t missed =
      last_cycle_time_ ? health_.MissedBetween(*last_cycle_time_, now.toSec())
                       : 0;
  last_cycle_time_ = now.toSec();
  in_cycle_ = true;
  const decision::Decision decision = deliberator_.Cycle(now.toSec());
  in_cycle_ = false;
  if (decision.trigger_id != 0) {
    // A cycle that waited for the planner ends well after `now` (a safety
    // action observed meanwhile): the status timeout counts from here.
    const ros::Time sent = ros::Time::now();
    deliberator_.observations().RecordSentAt(decision.trigger_id, sent.toSec());
    trigger_pub_.publish(ToTrigger(decision, sent));
  }
  decision_pub_.publish(ToMsg(decision));
  if (trace_) {
    if (auto written = trace_->Write(decision); !written) {
      ROS_ERROR_STREAM_THROTTLE(10.0, written.error().message);
    }
  }
  const decision::Health health = health_.Judge(decision, missed);
  Log(decision, health);
  CheckExtensions(now);
  PublishDiagnostics(decision, health, missed);
  if (live_ != nullptr) {
    recent_observations_.push_back(decision.observations);
    while (recent_observations_.size() >
           static_cast<std::size_t>(options_.reload_check_cycles)) {
      recent_observations_.pop_front();
    }
    PublishRulesDiagnostics();
  }
}

void DecisionNode::CheckExtensions(const ros::Time& now) {
  if (!extensions_checked_.isZero() &&
      now - extensions_checked_ < kExtensionsCheckPeriod) {
    return;
  }
  extensions_checked_ = now;
  const Expected<decision::ExtensionsSummary> summary =
      deliberator_.SummarizeExtensions(kExtensionsCompared);
  if (!summary) {
    extensions_note_ = "unknown: " + summary.error().message;
    ROS_WARN_STREAM_THROTTLE(60.0, "could not look for a second extension: "
                                       << summary.error().message);
    return;
  }
  extensions_note_ = ExtensionsNote(*summary);
  // Several extensions are a property of the theory (its priority order
  // settles conflicts by design; doc/extensions.md), not a fault: INFO,
  // once each time the literals they differ on change.
  if (summary->disputed != extensions_disputed_) {
    extensions_disputed_ = summary->disputed;
    ROS_INFO_STREAM(
        "extensions under the current observations: " << extensions_note_);
  }
}

void DecisionNode::Log(const decision::Decision& decision,
                       const decision::Health& health) {
  const std::string line = decision::Summary(decision);
  if (decision.outcome == decision::Outcome::kMissionComplete) {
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
  if (decision.outcome == decision::Outcome::kFallback &&
      decision.action.empty()) {
    ROS_ERROR_STREAM(line);
    return;
  }
  // A fallback (a crashing or hanging planner, a silent skill layer...) is
  // a warning, an error once it persists (~fallback_error_cycles).
  if (!decision.fallback_cause.empty()) {
    if (health.level == decision::HealthLevel::kError) {
      ROS_ERROR_STREAM(line << " [" << health_.fallback_streak()
                            << " fallback cycles in a row]");
    } else {
      ROS_WARN_STREAM(line);
    }
    return;
  }
  ROS_INFO_STREAM(line);
}

void DecisionNode::PublishDiagnostics(const decision::Decision& decision,
                                      const decision::Health& health,
                                      std::uint64_t missed_periods) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = node_name_ + ": decision cycle";
  status.hardware_id = node_name_;
  const double period_ms = 1000.0 / options_.rate_hz;
  status.level = static_cast<std::uint8_t>(health.level);
  status.message = health.message;
  auto add = [&status](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  add("cycle", std::to_string(decision.cycle));
  add("outcome", decision::OutcomeName(decision.outcome));
  add("period ms", Fixed(period_ms));
  add("fallback cause", decision.fallback_cause);
  add("fallback cycles in a row", std::to_string(health_.fallback_streak()));
  add("missed periods before this cycle", std::to_string(missed_periods));
  add("missed periods since start", std::to_string(health_.missed_periods()));
  for (const decision::Stage stage : decision::kStages) {
    decision::StageStatistics& stats = stages_.at(stage);
    stats.Add(decision::StageMs(decision, stage));
    const std::string name(decision::StageName(stage));
    add(name + " last ms", Fixed(stats.last()));
    add(name + " mean ms", Fixed(stats.Mean()));
    add(name + " p99 ms", Fixed(stats.P99()));
  }
  add("window cycles",
      std::to_string(stages_.at(decision::Stage::kTotal).count()));
  add("inferences", std::to_string(decision.inferences));
  add("extensions", extensions_note_);
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(status);
  diagnostics_pub_.publish(array);
}

void DecisionNode::OnResources(const ResourceStates::ConstPtr& msg) {
  try {
    observations_arrived_ = true;
    const auto refused =
        AddToStore(*msg, ros::Time::now(), deliberator_.observations());
    if (!refused.ok()) {
      WarnInvalidText("resources", refused.error());
      return;
    }
    for (const RefusedResource& resource : *refused) {
      if (resource.use == decision::ResourceUse::kUnknownName) {
        if (warned_names_.insert(resource.name).second) {
          ROS_WARN_STREAM("resource '"
                          << resource.name
                          << "' is not in the skill-layer contract: ignored, "
                             "it never enters W_obs (warned once)");
        }
      } else if (warned_states_.emplace(resource.name, resource.state).second) {
        ROS_WARN_STREAM("resource '"
                        << resource.name << "' in state '" << resource.state
                        << "', which the skill-layer contract does not list: "
                           "it counts as unknown (no resource/2, no was/2) "
                           "until a listed state arrives (warned once)");
      }
    }
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("resources message dropped: " << e.what());
  }
}

void DecisionNode::OnData(const DataValues::ConstPtr& msg) {
  try {
    observations_arrived_ = true;
    const auto stored =
        AddToStore(*msg, ros::Time::now(), deliberator_.observations());
    if (!stored.ok()) WarnInvalidText("data", stored.error());
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("data message dropped: " << e.what());
  }
}

void DecisionNode::OnStatus(const SkillStatus::ConstPtr& msg) {
  try {
    observations_arrived_ = true;
    const auto stored = AddToStore(*msg, deliberator_.observations());
    if (!stored.ok()) {
      WarnInvalidText("status", stored.error());
      return;
    }
    const std::optional<decision::StatusUse>& use = *stored;
    if (!use) {
      ++unknown_status_values_;
      ROS_WARN_STREAM_THROTTLE(
          10.0, "skill status of trigger "
                    << msg->id << " ignored: unknown status value "
                    << static_cast<int>(msg->status) << " ("
                    << unknown_status_values_
                    << " such statuses so far; at most one warning in 10 s)");
    } else if (*use != decision::StatusUse::kStored) {
      ++foreign_statuses_;
      ROS_WARN_STREAM_THROTTLE(
          10.0, "skill status " << msg->id << " (" << msg->skill
                                << ") ignored: "
                                << (*use == decision::StatusUse::kNotSent
                                        ? "this node sent no trigger with "
                                          "that id"
                                    : *use == decision::StatusUse::kForgotten
                                        ? "older than the latest triggers "
                                          "this node keeps"
                                        : "this node's trigger with that id "
                                          "is another skill")
                                << " (" << foreign_statuses_
                                << " such statuses so far; at most one "
                                   "warning in 10 s)");
    }
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("skill status dropped: " << e.what());
  }
}

void DecisionNode::WarnInvalidText(const char* topic, const Error& error) {
  ++invalid_text_messages_;
  ROS_WARN_STREAM_THROTTLE(
      10.0, "skill_layer/" << topic << " message dropped, not one of its "
                           << "entries stored: " << error.message << " ("
                           << invalid_text_messages_
                           << " such messages so far; at most one warning "
                              "in 10 s)");
}

bool DecisionNode::OnGetExtension(GetExtension::Request&,
                                  GetExtension::Response& response) {
  return AnswerService(response, [&] {
    if (in_cycle_) return Refuse(response, kCycleRunning);
    const auto& last = deliberator_.last();
    if (!last) return Refuse(response, "no decision cycle has run yet");
    FillResponse(*last, response);
  });
}

bool DecisionNode::OnExplain(Explain::Request& request,
                             Explain::Response& response) {
  return AnswerService(response, [&] {
    if (in_cycle_) return Refuse(response, kCycleRunning);
    auto explanation = deliberator_.Explain(request.literal);
    if (!explanation.ok()) {
      return Refuse(response, ToString(explanation.error()));
    }
    response.ok = true;
    response.literal_read = explanation->literal;
    response.holds = explanation->holds;
    response.explanation = explanation->text;
  });
}

void DecisionNode::ServeLiveTheory(ros::NodeHandle& private_node,
                                   reasoning::Engine& engine,
                                   decision::LiveTheory& live) {
  engine_ = &engine;
  live_ = &live;
  ros::NodeHandle live_node(private_node);
  live_node.setCallbackQueue(&live_queue_);
  reload_srv_ = live_node.advertiseService("reload_rules",
                                           &DecisionNode::OnReloadRules, this);
  rollback_srv_ = live_node.advertiseService(
      "rollback_rules", &DecisionNode::OnRollbackRules, this);
  what_if_srv_ =
      live_node.advertiseService("what_if", &DecisionNode::OnWhatIf, this);
  if (options_.watch_rules) {
    auto watch = decision::FolderWatch::Open(options_.rules_dir);
    if (watch.ok()) {
      watch_.emplace(std::move(watch).value());
      // Wall time: a paused simulation must not hold a reload back.
      watch_timer_ = live_node.createWallTimer(
          ros::WallDuration(0.1),
          [this](const ros::WallTimerEvent&) { OnWatchTimer({}); });
      ROS_INFO_STREAM("watching " << options_.rules_dir
                                  << " for changes of its .pl files");
    } else {
      ROS_ERROR_STREAM("~watch_rules: " << watch.error().message);
    }
  }
  live_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &live_queue_);
  live_spinner_->start();
}

bool DecisionNode::RunOnCycleThread(const std::function<void()>& job) {
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> finished = done->get_future();
  ros::getGlobalCallbackQueue()->addCallback(boost::make_shared<JobCallback>(
      [job, done] {
        try {
          job();
        } catch (const std::exception& e) {
          ROS_ERROR_STREAM("live theory: " << e.what());
        }
        done->set_value();
      },
      &in_cycle_));
  while (finished.wait_for(std::chrono::milliseconds(100)) !=
         std::future_status::ready) {
    if (!ros::ok()) return false;
  }
  return true;
}

DecisionNode::TheoryChangeResult DecisionNode::Reload(
    const std::string& dir, const std::string& event) {
  TheoryChangeResult result;
  std::vector<std::vector<std::string>> w_obs;
  std::uint64_t cycle = 0;
  if (!RunOnCycleThread([&] {
        w_obs.assign(recent_observations_.begin(), recent_observations_.end());
        result.previous_hash = live_->current_hash();
        cycle = deliberator_.last() ? deliberator_.last()->cycle : 0;
      })) {
    result.errors.push_back("the node is shutting down");
    return result;
  }
  result.hash = result.previous_hash;
  decision::TheoryChange change;
  change.event = event;
  change.rules_dir = dir;
  change.old_hash = result.previous_hash;
  change.new_hash = result.previous_hash;
  change.after_cycle = cycle;

  auto snapshot = live_->Snapshot(dir);
  if (!snapshot.ok()) {
    result.errors.push_back(snapshot.error().message);
  } else {
    result.files = snapshot->source_files;
    const decision::TheoryCheck check = live_->Check(*snapshot, w_obs);
    result.checked_cycles = static_cast<int>(w_obs.size());
    if (!check.ok) result.errors = check.errors;
    if (check.ok) {
      RunOnCycleThread([&] {
        const auto start = std::chrono::steady_clock::now();
        auto installed = live_->Install(*engine_, *snapshot);
        if (!installed.ok()) {
          result.errors.push_back(installed.error().message);
          return;
        }
        deliberator_.SetRulesHash(installed->hash);
        result.ok = true;
        result.hash = installed->hash;
        change.load_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - start)
                             .count();
      });
      if (!result.ok && result.errors.empty()) {
        result.errors.push_back("the node is shutting down");
      }
    }
  }
  change.ok = result.ok;
  change.new_hash = result.hash;
  change.files = result.files;
  change.errors = result.errors;
  RunOnCycleThread([&] { RecordTheoryChange(change); });
  return result;
}

void DecisionNode::RecordTheoryChange(const decision::TheoryChange& change) {
  decision::TheoryChange stamped = change;
  stamped.stamp = ros::Time::now().toSec();
  if (trace_) {
    if (auto written = trace_->Write(stamped); !written) {
      ROS_ERROR_STREAM_THROTTLE(10.0, written.error().message);
    }
  }
  const std::string what =
      change.event == "rollback" ? "rollback" : "reload of " + change.rules_dir;
  if (change.ok) {
    refused_change_.clear();
    ROS_INFO_STREAM("theory " << change.new_hash << " in force (" << what
                              << ", " << change.files.size()
                              << " files, loaded between two cycles in "
                              << Fixed(change.load_ms) << " ms; was "
                              << change.old_hash << ")");
    return;
  }
  refused_change_ = what + " refused: " + FirstOf(change.errors);
  ROS_WARN_STREAM(refused_change_ << "; theory " << change.old_hash
                                  << " stays in force");
  for (std::size_t i = 1; i < change.errors.size(); ++i) {
    ROS_WARN_STREAM("  " << change.errors[i]);
  }
}

void DecisionNode::PublishRulesDiagnostics() {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = node_name_ + ": theory";
  status.hardware_id = node_name_;
  if (refused_change_.empty()) {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = "theory " + live_->current_hash() + " in force";
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = refused_change_;
  }
  auto add = [&status](const std::string& key, const std::string& value) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    status.values.push_back(kv);
  };
  add("rules hash", live_->current_hash());
  add("rules dir",
      live_->current() ? live_->current()->source_dir : std::string());
  add("previous hash", live_->previous_hash());
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(status);
  diagnostics_pub_.publish(array);
}

bool DecisionNode::OnReloadRules(ReloadRules::Request& request,
                                 ReloadRules::Response& response) {
  return AnswerService(response, [&] {
    std::lock_guard<std::mutex> lock(change_mutex_);
    const std::string dir =
        request.rules_dir.empty() ? options_.rules_dir : request.rules_dir;
    const TheoryChangeResult result = Reload(dir, "reload");
    response.ok = result.ok;
    response.hash = result.hash;
    response.previous_hash = result.previous_hash;
    response.files = result.files;
    response.errors = result.errors;
    response.checked_cycles = result.checked_cycles;
  });
}

bool DecisionNode::OnRollbackRules(RollbackRules::Request&,
                                   RollbackRules::Response& response) {
  return AnswerService(response, [&] {
    std::lock_guard<std::mutex> lock(change_mutex_);
    const bool ran = RunOnCycleThread([&] {
      decision::TheoryChange change;
      change.event = "rollback";
      change.old_hash = live_->current_hash();
      change.new_hash = change.old_hash;
      change.after_cycle = deliberator_.last() ? deliberator_.last()->cycle : 0;
      response.previous_hash = change.old_hash;
      const auto start = std::chrono::steady_clock::now();
      auto back = live_->Rollback(*engine_);
      change.load_ms = std::chrono::duration<double, std::milli>(
                           std::chrono::steady_clock::now() - start)
                           .count();
      if (back.ok()) {
        deliberator_.SetRulesHash(back->hash);
        change.ok = true;
        change.new_hash = back->hash;
        change.files = back->files;
        response.files = back->files;
      } else {
        change.errors.push_back(back.error().message);
        response.error = back.error().message;
      }
      response.ok = change.ok;
      response.hash = change.new_hash;
      RecordTheoryChange(change);
    });
    if (!ran) Refuse(response, "the node is shutting down");
  });
}

bool DecisionNode::OnWhatIf(WhatIf::Request& request,
                            WhatIf::Response& response) {
  return AnswerService(response, [&] {
    std::lock_guard<std::mutex> lock(change_mutex_);
    std::optional<decision::RuleSnapshot> aside;
    if (!request.rules_dir.empty()) {
      // Other rules are checked out of process first, on the latest
      // cycle's W_obs, like a reload.
      std::vector<std::vector<std::string>> latest;
      RunOnCycleThread([&] {
        if (!recent_observations_.empty()) {
          latest.push_back(recent_observations_.back());
        }
      });
      auto snapshot = live_->Snapshot(request.rules_dir);
      if (!snapshot.ok()) return Refuse(response, snapshot.error().message);
      const decision::TheoryCheck check = live_->Check(*snapshot, latest);
      if (!check.ok) {
        return Refuse(response,
                      request.rules_dir + ": " + FirstOf(check.errors));
      }
      aside = std::move(snapshot).value();
    }
    Expected<decision::WhatIfAnswer> answer =
        Unexpected(ErrorCode::kInternal, "the node is shutting down");
    RunOnCycleThread([&] {
      if (!aside) {
        answer = deliberator_.WhatIf(request.add, request.remove);
        return;
      }
      auto loaded = live_->LoadAside(*engine_, *aside);
      if (!loaded.ok()) {
        answer = Unexpected(loaded.error());
        return;
      }
      const std::string in_force = deliberator_.rules_hash();
      deliberator_.SetRulesHash(loaded->hash);
      answer = deliberator_.WhatIf(request.add, request.remove);
      deliberator_.SetRulesHash(in_force);
      if (auto restored = live_->Restore(*engine_); !restored.ok()) {
        ROS_ERROR_STREAM("what-if: the theory in force did not load back: "
                         << restored.error().message);
      }
    });
    if (!answer.ok()) return Refuse(response, ToString(answer.error()));
    FillResponse(*answer, response);
  });
}

void DecisionNode::OnWatchTimer(const ros::TimerEvent&) {
  if (!watch_ || !watch_->Poll(std::chrono::steady_clock::now(), kWatchQuiet)) {
    return;
  }
  try {
    std::lock_guard<std::mutex> lock(change_mutex_);
    Reload(options_.rules_dir, "watch");
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("~watch_rules: " << e.what());
  }
}

bool DecisionNode::OnReset(Reset::Request&, Reset::Response& response) {
  return AnswerService(response, [&] {
    // Called from the planner's wait, in the middle of a cycle.
    if (in_cycle_) return Refuse(response, kCycleRunning);
    deliberator_.Reset();
    cycled_ = false;
    response.ok = true;
    response.message =
        "observations and skill executions forgotten; the next trigger id "
        "is " +
        std::to_string(deliberator_.observations().NextTriggerId());
    ROS_INFO_STREAM("reset for a new mission: " << response.message);
  });
}

int RunDecisionNode() {
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  auto options = LoadOptions(private_node);
  if (!options.ok()) {
    ROS_ERROR_STREAM("bad configuration: " << options.error().message);
    return 1;
  }
  auto built = decision::CreateDeliberation(
      *options, decision::DeliberationTools{NmrEvalPath(), NmrLintPath()});
  if (!built.ok()) {
    ROS_ERROR_STREAM(built.error().message);
    return 1;
  }
  decision::Deliberation& deliberation = **built;
  const reasoning::TheoryInfo& theory = deliberation.theory;
  const decision::Mission& mission = deliberation.deliberator->mission();

  std::string command;
  for (const auto& word : options->planner_argv) {
    command += (command.empty() ? "" : " ") + word;
  }
  ROS_INFO_STREAM("theory: "
                  << theory.files.size() << " files, " << theory.defaults
                  << " defaults, " << theory.w_rules << " W rules, hash "
                  << theory.hash << " (" << options->rules_dir << ")");
  ROS_INFO_STREAM("mission " << mission.name << ": " << mission.waypoints.size()
                             << " waypoints, " << mission.transects.size()
                             << " transects");
  ROS_INFO_STREAM("planner: "
                  << command << " ("
                  << decision::PlannerModeName(options->planner_mode)
                  << " mode, timeout " << options->planner_timeout_s
                  << " s); cycle at " << options->rate_hz << " Hz");
  ROS_INFO_STREAM("skill-layer contract: "
                  << (options->contract.empty()
                          ? std::string("none, every resource accepted")
                          : options->contract));
  DecisionNode decision_node(node, private_node, *options,
                             *deliberation.deliberator,
                             std::move(deliberation.trace));
  decision_node.ServeLiveTheory(private_node, *deliberation.engine,
                                *deliberation.live);
  ros::spin();
  return 0;
}

}  // namespace nmr_deliberation::node

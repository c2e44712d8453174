#include "nmr_deliberation/decision/observation_store.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::decision {

const char* SkillStateName(SkillState state) {
  switch (state) {
    case SkillState::kRunning:
      return "running";
    case SkillState::kSuccess:
      return "success";
    case SkillState::kFailure:
      return "failure";
    case SkillState::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string SkillCall::ToTerm() const { return FormatCompound(skill, args); }

ResourceUse ObservationStore::UpdateResource(const std::string& name,
                                             const std::string& state,
                                             Seconds stamp) {
  received_resources_ = true;
  if (!known_.states.empty()) {
    const auto known = known_.states.find(name);
    if (known == known_.states.end()) return ResourceUse::kUnknownName;
    const std::set<std::string>& states = known->second;
    const bool waypoint = states.count(KnownResources::kAnyWaypoint) > 0 &&
                          known_.waypoints.count(state) > 0;
    if (!waypoint && states.count(state) == 0) {
      resources_.erase(name);
      return ResourceUse::kUnknownState;
    }
  }
  Reading& reading = resources_[name];
  reading.state = state;
  reading.stamp = stamp;
  seen_states_.emplace(name, state);
  return ResourceUse::kStored;
}

void ObservationStore::UpdateDatum(const std::string& name,
                                   const std::vector<double>& values,
                                   Seconds stamp) {
  received_data_ = true;
  const bool finite = std::all_of(values.begin(), values.end(),
                                  [](double v) { return std::isfinite(v); });
  if (!finite || values.empty()) {
    data_.erase(name);
    return;
  }
  Reading& reading = data_[name];
  reading.values = values;
  reading.stamp = stamp;
}

StatusUse ObservationStore::UpdateSkillStatus(std::uint64_t id,
                                              const SkillCall& call,
                                              SkillState state,
                                              const std::string& reason) {
  // Even an id this node never sent must not be reused by its next
  // trigger: the skill layer would take that trigger for a repeat.
  max_id_ = std::max(max_id_, id);
  const auto found = executions_.find(id);
  if (found == executions_.end()) {
    return id <= forgotten_max_id_ ? StatusUse::kForgotten
                                   : StatusUse::kNotSent;
  }
  SkillExecution& execution = found->second;
  if (!(execution.call == call)) return StatusUse::kOtherSkill;
  execution.state = state;
  execution.reason = reason;
  if (state == SkillState::kSuccess) succeeded_.insert(call.ToTerm());
  if (state == SkillState::kFailure) failed_.insert(call.ToTerm());
  return StatusUse::kStored;
}

void ObservationStore::KeepLatestExecutions() {
  // Only the latest execution is read; a few before it are kept for a
  // status that arrives late. One entry per trigger grew without bound.
  while (executions_.size() > kKeptExecutions) {
    forgotten_max_id_ = std::max(forgotten_max_id_, executions_.begin()->first);
    executions_.erase(executions_.begin());
  }
}

void ObservationStore::RecordTrigger(std::uint64_t id, const SkillCall& call,
                                     Seconds stamp) {
  SkillExecution& execution = executions_[id];
  execution.id = id;
  execution.call = call;
  execution.triggered_at = stamp;
  max_id_ = std::max(max_id_, id);
  KeepLatestExecutions();
}

void ObservationStore::ClockWentBack() {
  received_resources_ = false;
  received_data_ = false;
  resources_.clear();
  data_.clear();
  for (auto& [id, execution] : executions_) {
    execution.triggered_at = -std::numeric_limits<Seconds>::infinity();
    // A skill running in the old timeline does not run in the new one (a
    // restarted skill layer runs nothing, and says nothing of it): its
    // status is forgotten, so that the skill decided next is triggered
    // again. Not waited for any more, nor given up by a cycle.
    if (execution.state == SkillState::kRunning) execution.state.reset();
    if (!execution.state) execution.given_up = true;
  }
}

void ObservationStore::RecordResent(std::uint64_t id, Seconds stamp) {
  const auto found = executions_.find(id);
  if (found != executions_.end()) found->second.resent_at = stamp;
}

void ObservationStore::RecordSentAt(std::uint64_t id, Seconds stamp) {
  const auto found = executions_.find(id);
  if (found == executions_.end()) return;
  SkillExecution& execution = found->second;
  if (execution.resent_at) {
    execution.resent_at = std::max(*execution.resent_at, stamp);
  } else {
    execution.triggered_at = std::max(execution.triggered_at, stamp);
  }
}

void ObservationStore::GiveUp(std::uint64_t id) {
  const auto found = executions_.find(id);
  if (found != executions_.end()) found->second.given_up = true;
}

void ObservationStore::Reset() {
  received_resources_ = false;
  received_data_ = false;
  resources_.clear();
  data_.clear();
  seen_states_.clear();
  executions_.clear();
  succeeded_.clear();
  failed_.clear();
  forgotten_max_id_ = 0;
}

bool ObservationStore::IsFresh(const Reading& reading, Seconds now,
                               Seconds max_age) {
  return now - reading.stamp <= max_age;
}

std::vector<std::string> ObservationStore::Literals(Seconds now,
                                                    Seconds max_age) const {
  std::vector<std::string> literals;
  for (const auto& [name, reading] : resources_) {
    if (!IsFresh(reading, now, max_age)) continue;
    literals.push_back("resource(" + FormatAtom(name) + "," +
                       FormatAtom(reading.state) + ")");
  }
  for (const auto& [name, reading] : data_) {
    if (!IsFresh(reading, now, max_age)) continue;
    if (reading.values.size() != 1 && reading.values.size() != 3) continue;
    std::string literal = "data(" + FormatAtom(name);
    for (double value : reading.values) literal += "," + FormatNumber(value);
    literals.push_back(literal + ")");
  }
  for (const auto& [name, state] : seen_states_) {
    literals.push_back("was(" + FormatAtom(name) + "," + FormatAtom(state) +
                       ")");
  }
  if (auto latest = LatestSkill()) {
    // A trigger without a status yet counts as running until it is given
    // up: the status may trail the resources that already show its effect.
    if (latest->state || !latest->given_up) {
      literals.push_back(
          "skill(" + latest->call.ToTerm() + "," +
          SkillStateName(latest->state.value_or(SkillState::kRunning)) + ")");
    }
  }
  for (const auto& term : succeeded_) {
    literals.push_back("succeeded(" + term + ")");
  }
  for (const auto& term : failed_) literals.push_back("failed(" + term + ")");
  return literals;
}

bool ObservationStore::HasFresh(Seconds now, Seconds max_age) const {
  for (const auto& entry : resources_) {
    if (IsFresh(entry.second, now, max_age)) return true;
  }
  for (const auto& entry : data_) {
    if (IsFresh(entry.second, now, max_age)) return true;
  }
  return false;
}

std::optional<SkillExecution> ObservationStore::LatestSkill() const {
  if (executions_.empty()) return std::nullopt;
  return executions_.rbegin()->second;
}

}  // namespace nmr_deliberation::decision

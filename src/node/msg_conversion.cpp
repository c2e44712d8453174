#include "nmr_deliberation/node/msg_conversion.h"

namespace nmr_deliberation::node {

double StampOf(const std_msgs::Header& header, const ros::Time& received) {
  return header.stamp.isZero() ? received.toSec() : header.stamp.toSec();
}

std::vector<RefusedResource> AddToStore(const ResourceStates& msg,
                                        const ros::Time& received,
                                        decision::ObservationStore& store) {
  const double stamp = StampOf(msg.header, received);
  std::vector<RefusedResource> refused;
  for (const auto& resource : msg.resources) {
    const decision::ResourceUse use =
        store.UpdateResource(resource.name, resource.state, stamp);
    if (use != decision::ResourceUse::kStored) {
      refused.push_back({resource.name, resource.state, use});
    }
  }
  return refused;
}

void AddToStore(const DataValues& msg, const ros::Time& received,
                decision::ObservationStore& store) {
  const double stamp = StampOf(msg.header, received);
  for (const auto& datum : msg.data) {
    store.UpdateDatum(datum.name, datum.values, stamp);
  }
}

std::optional<decision::SkillState> ToSkillState(std::uint8_t status) {
  switch (status) {
    case SkillStatus::RUNNING:
      return decision::SkillState::kRunning;
    case SkillStatus::SUCCESS:
      return decision::SkillState::kSuccess;
    case SkillStatus::FAILURE:
      return decision::SkillState::kFailure;
    case SkillStatus::INTERRUPTED:
      return decision::SkillState::kInterrupted;
    default:
      return std::nullopt;
  }
}

std::optional<decision::StatusUse> AddToStore(
    const SkillStatus& msg, decision::ObservationStore& store) {
  const auto state = ToSkillState(msg.status);
  if (!state) return std::nullopt;
  return store.UpdateSkillStatus(
      msg.id, decision::SkillCall{msg.skill, msg.args}, *state, msg.reason);
}

BlockedDefault ToMsg(const reasoning::BlockedDefault& blocked) {
  BlockedDefault msg;
  msg.label = blocked.label;
  msg.consequent = blocked.consequent;
  msg.blocking_literal = blocked.blocking_literal;
  msg.blocking_rule = blocked.blocking_rule;
  return msg;
}

nmr_deliberation::Decision ToMsg(const decision::Decision& d) {
  nmr_deliberation::Decision msg;
  msg.header.stamp.fromSec(d.stamp);
  msg.cycle = d.cycle;
  msg.observations = d.observations;
  msg.inconsistent = d.inconsistent;
  msg.conflict = d.conflict;
  msg.extension = d.extension;
  msg.applied_defaults = d.applied_defaults;
  for (const auto& blocked : d.blocked_defaults) {
    msg.blocked_defaults.push_back(ToMsg(blocked));
  }
  msg.goals = d.goals;
  msg.plan = d.plan;
  msg.outcome = decision::OutcomeName(d.outcome);
  msg.action = d.action;
  msg.action_args = d.action_args;
  msg.reason = d.reason;
  msg.fallback_cause = d.fallback_cause;
  msg.action_extension = d.action_extension;
  msg.trigger_id = d.trigger_id;
  msg.unacknowledged = d.unacknowledged;
  msg.extension_ms = d.extension_ms;
  msg.planning_ms = d.planning_ms;
  msg.verification_ms = d.verification_ms;
  msg.fallback_ms = d.fallback_ms;
  msg.total_ms = d.total_ms;
  msg.inferences = d.inferences;
  msg.rules_hash = d.rules_hash;
  return msg;
}

SkillTrigger ToTrigger(const decision::Decision& decision,
                       const ros::Time& stamp) {
  SkillTrigger msg;
  msg.header.stamp = stamp;
  msg.id = decision.trigger_id;
  msg.skill = decision.action;
  msg.args = decision.action_args;
  return msg;
}

void FillResponse(const decision::Decision& decision,
                  GetExtension::Response& response) {
  response.ok = true;
  response.cycle = decision.cycle;
  response.inconsistent = decision.inconsistent;
  response.conflict = decision.conflict;
  response.observations = decision.observations;
  response.extension = decision.extension;
  response.applied_defaults = decision.applied_defaults;
  for (const auto& blocked : decision.blocked_defaults) {
    response.blocked_defaults.push_back(ToMsg(blocked));
  }
  response.goals = decision.goals;
  response.outcome = decision::OutcomeName(decision.outcome);
  response.action = decision.action;
  response.action_args = decision.action_args;
}

void FillResponse(const decision::WhatIfAnswer& answer,
                  WhatIf::Response& response) {
  const decision::Decision& d = answer.decision;
  response.ok = true;
  response.rules_hash = d.rules_hash;
  response.cycle = d.cycle;
  response.observations = d.observations;
  response.inconsistent = d.inconsistent;
  response.conflict = d.conflict;
  response.added = answer.added;
  response.removed = answer.removed;
  response.now_applied = answer.now_applied;
  response.no_longer_applied = answer.no_longer_applied;
  response.now_blocked = answer.now_blocked;
  response.no_longer_blocked = answer.no_longer_blocked;
  response.safety_action = answer.safety_action;
  response.goals = d.goals;
  response.plan = d.plan;
  response.outcome = decision::OutcomeName(d.outcome);
  response.action = d.action;
  response.action_args = d.action_args;
  response.reason = d.reason;
  response.fallback_cause = d.fallback_cause;
}

}  // namespace nmr_deliberation::node

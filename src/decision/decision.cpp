#include "nmr_deliberation/decision/decision.h"

#include <cstdio>
#include <ostream>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::decision {
namespace {

std::string Ms(double ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g ms", ms);
  return buffer;
}

}  // namespace

std::string Join(const std::vector<std::string>& items,
                 const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSafety:
      return "safety";
    case Outcome::kPlan:
      return "plan";
    case Outcome::kOverride:
      return "override";
    case Outcome::kFallback:
      return "fallback";
    case Outcome::kContinue:
      return "continue";
    case Outcome::kMissionComplete:
      return "mission_complete";
  }
  return "unknown";
}

std::optional<Outcome> OutcomeFromName(std::string_view name) {
  for (Outcome outcome :
       {Outcome::kSafety, Outcome::kPlan, Outcome::kOverride,
        Outcome::kFallback, Outcome::kContinue, Outcome::kMissionComplete}) {
    if (name == OutcomeName(outcome)) return outcome;
  }
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& out, Outcome outcome) {
  return out << OutcomeName(outcome);
}

const char* FailureCauseName(FailureCause cause) {
  switch (cause) {
    case FailureCause::kPlannerFailed:
      return "planner_failed";
    case FailureCause::kPlannerTimeout:
      return "planner_timeout";
    case FailureCause::kUnsolvable:
      return "unsolvable";
    case FailureCause::kInconsistentObservations:
      return "inconsistent_observations";
    case FailureCause::kNoVerifiedAction:
      return "no_verified_action";
    case FailureCause::kSkillLayerSilent:
      return "skill_layer_silent";
    case FailureCause::kNoSkillStatus:
      return "no_skill_status";
  }
  return "unknown";
}

std::string ActionTerm(const Decision& decision) {
  if (decision.action.empty()) return "";
  return FormatCompound(decision.action, decision.action_args);
}

std::string Summary(const Decision& decision) {
  std::string line = "[cycle " + std::to_string(decision.cycle) + "] " +
                     OutcomeName(decision.outcome) + ": ";
  const std::string action = ActionTerm(decision);
  line += action.empty() ? "no action" : action;
  if (!decision.reason.empty()) line += " (" + decision.reason + ")";
  line += " | goals: ";
  line += decision.goals.empty() ? "none" : Join(decision.goals, ", ");
  line += " | ext " + Ms(decision.extension_ms) + ", plan " +
          Ms(decision.planning_ms) + ", verify " + Ms(decision.verification_ms);
  if (!decision.fallback_cause.empty()) {
    line += ", fallback " + Ms(decision.fallback_ms);
  }
  return line;
}

}  // namespace nmr_deliberation::decision

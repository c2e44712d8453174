// The record of one decision cycle (doc/design.md, "The Decision
// record"); it mirrors msg/Decision.msg field by field.
#ifndef NMR_DELIBERATION_DECISION_DECISION_H_
#define NMR_DELIBERATION_DECISION_DECISION_H_

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::decision {

// What a cycle decided (Deliberator::Cycle). Decision.msg's OUTCOME_
// constants and the trace's "outcome" are OutcomeName() of it.
enum class Outcome {
  kSafety,
  kPlan,
  kOverride,
  kFallback,
  kContinue,
  kMissionComplete,
};
// "safety", "plan", "override", "fallback", "continue", "mission_complete".
const char* OutcomeName(Outcome outcome);
// The Outcome whose OutcomeName is `name`; nullopt for any other text.
std::optional<Outcome> OutcomeFromName(std::string_view name);
// OutcomeName(outcome), for test failure messages and logs.
std::ostream& operator<<(std::ostream& out, Outcome outcome);

// Why a cycle could not decide (doc/skill_layer_contract.md:
// decision_failure(Cause)).
enum class FailureCause {
  kPlannerFailed,
  kPlannerTimeout,
  kUnsolvable,
  kInconsistentObservations,
  kNoVerifiedAction,
  kSkillLayerSilent,
  kNoSkillStatus,
};
// "planner_failed", "planner_timeout", ...: the atom Cause.
const char* FailureCauseName(FailureCause cause);

struct Decision {
  std::uint64_t cycle = 0;
  double stamp = 0.0;  // seconds, the node's clock
  std::vector<std::string> observations;
  bool inconsistent = false;
  std::string conflict;  // the clashing pair when inconsistent
  std::vector<std::string> extension;
  std::vector<std::string> applied_defaults;  // "label: consequent"
  std::vector<reasoning::BlockedDefault> blocked_defaults;
  std::vector<std::string> goals;
  std::vector<std::string> plan;  // "(action arg ...)"
  // A record no step has filled in yet is a fallback with no action.
  Outcome outcome = Outcome::kFallback;
  std::string action;
  std::vector<std::string> action_args;
  std::string reason;
  // Set when the action comes from a fallback (outcome fallback, or
  // continue of a fallback action); empty otherwise.
  std::string fallback_cause;
  // The extension whose first do_safe is the action: the first one
  // (safety), the verifying one (plan, override) or the fallback's.
  std::vector<std::string> action_extension;
  std::uint64_t trigger_id = 0;
  // A trigger that got no status in time (Deliberator::Cycle): "resent"
  // when it was sent once more in this cycle (trigger_id is its id),
  // "given_up" when it got none after that either; empty otherwise.
  std::string unacknowledged;
  double extension_ms = 0.0;
  double planning_ms = 0.0;
  double verification_ms = 0.0;
  double fallback_ms = 0.0;
  double total_ms = 0.0;
  std::int64_t inferences = 0;
  std::string rules_hash;

  // Set on the first mission_complete cycle after one that was not.
  bool mission_complete_news = false;
};

// `items` with `separator` between them.
std::string Join(const std::vector<std::string>& items,
                 const std::string& separator);

// "move_to(home,t1_start)", or "" when there is no action.
std::string ActionTerm(const Decision& decision);

// The node's one INFO line, e.g.
// [cycle 12] plan: move_to(t1_end,t2_start) (verified step 0 of 9) |
// goals: transect_done(t2_start,t2_end), at(home) | ext 0.21 ms, plan 1.8 ms,
// verify 0.2 ms
std::string Summary(const Decision& decision);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_DECISION_H_

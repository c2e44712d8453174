#include "nmr_deliberation/decision/deliberator.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <utility>

#include "nmr_deliberation/decision/term.h"
#include "nmr_deliberation/reasoning/derivation_text.h"

namespace nmr_deliberation::decision {
namespace {

std::string PlanStepText(const planning::PlanStep& step) {
  std::string out = "(" + step.action;
  for (const auto& arg : step.args) out += " " + arg;
  return out + ")";
}

std::string ConflictText(const reasoning::Conflict& conflict) {
  std::string text =
      conflict.positive.literal + " (" + conflict.positive.rule + ")";
  if (!conflict.negative.literal.empty()) {
    text += " and " + conflict.negative.literal + " (" +
            conflict.negative.rule + ")";
  }
  return text;
}

// The rule behind do_safe(action) in `extension`: the default that added
// it, or a W rule.
std::string SourceOf(const reasoning::Extension& extension,
                     const std::string& action) {
  const std::string literal = "do_safe(" + action + ")";
  for (const auto& applied : extension.applied) {
    if (applied.consequent == literal) return "default " + applied.label;
  }
  return "a W rule";
}

// do_safe's argument as a skill and its atom arguments; nullopt for any
// other term.
std::optional<SkillCall> AsSkillCall(const std::string& action) {
  auto term = ParseTerm(action);
  if (!term.ok()) return std::nullopt;
  SkillCall call;
  call.skill = term->name;
  for (const auto& arg : term->args) {
    if (!arg.is_atom()) return std::nullopt;
    call.args.push_back(arg.name);
  }
  return call;
}

bool GoalHolds(const std::string& goal, const std::set<std::string>& state) {
  auto literal = ParseLiteral(goal);
  if (!literal.ok()) return false;
  if (literal->negated) return state.count(ToString(literal->atom)) == 0;
  return state.count(ToString(literal->atom)) > 0;
}

}  // namespace

Deliberator::Deliberator(DeliberatorOptions options, Mission mission,
                         ProblemWriter problem_writer,
                         reasoning::Reasoner& engine, Planner& planner,
                         Clock& clock)
    : options_(std::move(options)),
      mission_(std::move(mission)),
      mission_facts_(mission_.Facts()),
      problem_writer_(std::move(problem_writer)),
      engine_(engine),
      planner_(planner),
      clock_(clock) {}

Expected<reasoning::ExtensionResult> Deliberator::Evaluate(
    const std::vector<std::string>& extra, Decision& decision) {
  auto result = engine_.ComputeExtensionWith(extra);
  if (result.ok()) decision.inferences += result->cost.inferences;
  return result;
}

Expected<reasoning::ExtensionResult> Deliberator::Observe(
    const std::vector<std::string>& observations, Decision& decision) {
  if (!static_facts_set_) {
    auto set = engine_.SetStaticFacts(mission_facts_);
    if (!set.ok()) return Unexpected(set.error());
    static_facts_set_ = true;
  }
  auto set = engine_.SetObservations(observations);
  if (!set.ok()) return Unexpected(set.error());
  return Evaluate({}, decision);
}

Decision Deliberator::Cycle(Seconds now) {
  // A trigger sent twice without a status is given up before W_obs is
  // written, so that W_obs no longer says it runs.
  std::string given_up;
  if (const auto latest = store_.LatestSkill();
      latest && !latest->state && !latest->given_up && latest->resent_at &&
      now - *latest->resent_at > options_.status_timeout) {
    store_.GiveUp(latest->id);
    given_up = "trigger " + std::to_string(latest->id) + " (" +
               latest->call.ToTerm() + ") got no status within " +
               FormatNumber(options_.status_timeout) +
               " s of being sent, nor of being sent again";
  }
  return Run(++cycle_, now, store_.Literals(now, options_.max_observation_age),
             store_.HasFresh(now, options_.max_observation_age),
             store_.LatestSkill(), true, given_up);
}

Decision Deliberator::Replay(std::uint64_t cycle, Seconds now,
                             const std::vector<std::string>& observations) {
  bool fresh = false;
  std::optional<SkillExecution> latest;
  for (const auto& text : observations) {
    auto literal = ParseLiteral(text);
    if (!literal.ok() || literal->negated) continue;
    const Term& atom = literal->atom;
    if ((atom.name == "resource" && atom.arity() == 2) ||
        (atom.name == "data" && (atom.arity() == 2 || atom.arity() == 4))) {
      fresh = true;
    } else if (atom.name == "skill" && atom.arity() == 2 &&
               atom.args[1].is_atom()) {
      SkillExecution execution;
      execution.call.skill = atom.args[0].name;
      for (const auto& arg : atom.args[0].args) {
        execution.call.args.push_back(arg.name);
      }
      for (SkillState state :
           {SkillState::kRunning, SkillState::kSuccess, SkillState::kFailure,
            SkillState::kInterrupted}) {
        if (atom.args[1].name == SkillStateName(state)) execution.state = state;
      }
      execution.triggered_at = now;
      latest = execution;
    }
  }
  return Run(cycle, now, observations, fresh, latest, false, "");
}

Decision Deliberator::Run(std::uint64_t cycle, Seconds now,
                          std::vector<std::string> observations, bool fresh,
                          const std::optional<SkillExecution>& latest,
                          bool record, const std::string& given_up) {
  Decision decision;
  decision.cycle = cycle;
  decision.stamp = now;
  decision.rules_hash = options_.rules_hash;
  const double start = clock_.NowMs();

  if (!given_up.empty()) decision.unacknowledged = "given_up";
  last_observations_ = std::move(observations);
  auto first = Observe(last_observations_, decision);
  decision.extension_ms = clock_.NowMs() - start;
  decision.observations = last_observations_;
  decision.observations.insert(decision.observations.end(),
                               mission_facts_.begin(), mission_facts_.end());
  // Only a cycle watches the observations while the planner runs (not a
  // replay or a what-if, whose W_obs is not the store's).
  watching_ = record;
  DecideFrom(first, fresh, given_up, decision);
  watching_ = false;

  const bool complete = decision.outcome == Outcome::kMissionComplete;
  decision.mission_complete_news = complete && !mission_complete_;
  mission_complete_ = complete;
  TrackRunningSkill(now, latest, record, decision);
  decision.total_ms = clock_.NowMs() - start;
  last_ = decision;
  return decision;
}

void Deliberator::DecideFrom(const Expected<reasoning::ExtensionResult>& first,
                             bool fresh, const std::string& given_up,
                             Decision& decision) {
  // No extension to act on: a fallback without an action.
  auto engine_failed = [&decision](const Error& error) {
    decision.outcome = Outcome::kFallback;
    decision.reason = "the reasoning engine failed: " + ToString(error);
  };
  if (!first.ok()) {
    engine_failed(first.error());
  } else if (first->inconsistency) {
    decision.inconsistent = true;
    decision.conflict = ConflictText(*first->inconsistency);
    // The fallback reasons from the mission's facts alone.
    if (auto cleared = engine_.SetObservations({}); !cleared.ok()) {
      engine_failed(cleared.error());
    } else {
      Fallback(FailureCause::kInconsistentObservations,
               "the observations are inconsistent: " + decision.conflict,
               decision);
    }
  } else {
    const reasoning::Extension& extension = first->extension;
    RecordExtension(extension, decision);
    if (!fresh) {
      decision.goals = extension.Goals();
      Fallback(FailureCause::kSkillLayerSilent,
               "no resource or datum is fresher than " +
                   FormatNumber(options_.max_observation_age) + " s",
               decision);
    } else if (!given_up.empty() && extension.SafeActions().empty()) {
      decision.goals = extension.Goals();
      Fallback(FailureCause::kNoSkillStatus, given_up, decision);
    } else {
      Decide(extension, decision);
    }
  }
}

void Deliberator::RecordExtension(const reasoning::Extension& extension,
                                  Decision& decision) {
  decision.extension = extension.literals;
  decision.applied_defaults.clear();
  for (const auto& applied : extension.applied) {
    decision.applied_defaults.push_back(applied.label + ": " +
                                        applied.consequent);
  }
  decision.blocked_defaults = extension.blocked;
}

std::optional<Expected<planning::Plan>> Deliberator::SolveWatching(
    const std::string& problem, Decision& decision) {
  if (!poll_ || !watching_) {
    // A what-if may plan while a dropped answer is still coming.
    if (abandoned_.valid()) static_cast<void>(abandoned_.get());
    return planner_.Solve(problem);
  }
  // Whether the engine holds other observations than the cycle's.
  bool moved = false;
  // Waits for `call`, watching the observations; false when they give a
  // do_safe, `decision` then being that safety decision.
  auto watch = [&](std::future<Expected<planning::Plan>>& call) {
    while (call.wait_for(std::chrono::milliseconds(10)) !=
           std::future_status::ready) {
      if (!poll_()) continue;
      std::vector<std::string> literals =
          store_.Literals(decision.stamp, options_.max_observation_age);
      if (literals == last_observations_) continue;
      auto now = Observe(literals, decision);
      moved = true;
      if (now.ok() && !now->inconsistency &&
          !now->extension.SafeActions().empty()) {
        last_observations_ = std::move(literals);
        decision.observations = last_observations_;
        decision.observations.insert(decision.observations.end(),
                                     mission_facts_.begin(),
                                     mission_facts_.end());
        RecordExtension(now->extension, decision);
        Decide(now->extension, decision);
        decision.reason +=
            " (observed while the planner ran; its answer is dropped)";
        return false;
      }
    }
    return true;
  };
  // The planner serves one call at a time: an answer dropped earlier comes
  // first.
  if (abandoned_.valid()) {
    if (!watch(abandoned_)) return std::nullopt;
    static_cast<void>(abandoned_.get());  // a moot answer
  }
  std::future<Expected<planning::Plan>> answer = std::async(
      std::launch::async, [this, problem] { return planner_.Solve(problem); });
  if (!watch(answer)) {
    abandoned_ = std::move(answer);
    return std::nullopt;
  }
  if (moved) {
    // Back to the cycle's W_obs, which the verification extends.
    auto back = Observe(last_observations_, decision);
    if (!back.ok()) return Expected<planning::Plan>(Unexpected(back.error()));
  }
  return answer.get();
}

void Deliberator::Decide(const reasoning::Extension& extension,
                         Decision& decision) {
  const std::vector<std::string> safe = extension.SafeActions();
  decision.goals = extension.Goals();
  if (!safe.empty()) {
    decision.outcome = Outcome::kSafety;
    decision.action = safe.front();
    decision.reason =
        "do_safe(" + safe.front() + ") by " + SourceOf(extension, safe.front());
    decision.action_extension = extension.literals;
    return;
  }

  const std::vector<std::string> state = extension.State();
  const std::set<std::string> state_set(state.begin(), state.end());
  const bool all_hold = std::all_of(
      decision.goals.begin(), decision.goals.end(),
      [&](const std::string& g) { return GoalHolds(g, state_set); });
  if (decision.goals.empty() || all_hold) {
    decision.outcome = Outcome::kMissionComplete;
    decision.reason = decision.goals.empty() ? "no goal in the extension"
                                             : "every goal holds in the state";
    return;
  }

  const double planning_start = clock_.NowMs();
  auto problem = problem_writer_.Write(state, decision.goals);
  if (!problem.ok()) {
    decision.planning_ms = clock_.NowMs() - planning_start;
    Fallback(FailureCause::kPlannerFailed,
             "no PDDL problem: " + problem.error().message, decision);
    return;
  }
  auto answer = SolveWatching(*problem, decision);
  if (!answer) {
    // A safety action arrived while the planner ran: `decision` is it.
    decision.planning_ms = clock_.NowMs() - planning_start;
    return;
  }
  Expected<planning::Plan>& plan = *answer;
  // The planner's answer is checked before any step of it is verified: a
  // planner_command other than the package's ffplan may answer anything.
  Expected<void> valid;
  if (plan.ok() && !plan->steps.empty()) {
    valid = problem_writer_.CheckPlan(*problem, *plan);
  }
  decision.planning_ms = clock_.NowMs() - planning_start;
  if (!plan.ok()) {
    FailureCause cause = FailureCause::kPlannerFailed;
    if (plan.error().code == ErrorCode::kTimeout) {
      cause = FailureCause::kPlannerTimeout;
    } else if (plan.error().code == ErrorCode::kUnsolvable) {
      cause = FailureCause::kUnsolvable;
    }
    Fallback(cause, "planner: " + ToString(plan.error()), decision);
    return;
  }
  for (const auto& step : plan->steps) {
    decision.plan.push_back(PlanStepText(step));
  }
  if (plan->steps.empty()) {
    Fallback(FailureCause::kPlannerFailed,
             "the planner returned the empty plan, but not every goal holds",
             decision);
    return;
  }
  if (!valid.ok()) {
    Fallback(FailureCause::kPlannerFailed,
             "the plan does not validate against the domain and the "
             "problem: " +
                 valid.error().message,
             decision);
    return;
  }

  const planning::PlanStep& step = plan->steps.front();
  const std::string a0 = FormatCompound(step.action, step.args);
  const double verify_start = clock_.NowMs();
  auto verified = Evaluate({"next_action(" + a0 + ")"}, decision);
  decision.verification_ms = clock_.NowMs() - verify_start;
  std::string why;
  if (!verified.ok()) {
    why = "verifying " + a0 + " failed: " + ToString(verified.error());
  } else if (verified->inconsistency) {
    why = "next_action(" + a0 +
          ") makes W inconsistent: " + ConflictText(*verified->inconsistency);
  } else if (verified->extension.SafeActions().empty()) {
    why = "the extension with next_action(" + a0 + ") has no do_safe";
  }
  if (!why.empty()) {
    Fallback(FailureCause::kNoVerifiedAction, why, decision);
    return;
  }
  const std::string chosen = verified->extension.SafeActions().front();
  decision.action = chosen;
  decision.action_extension = verified->extension.literals;
  const std::string of_n = " of " + std::to_string(plan->steps.size());
  if (chosen == a0) {
    decision.outcome = Outcome::kPlan;
    decision.reason = "verified step 0" + of_n;
  } else {
    decision.outcome = Outcome::kOverride;
    decision.reason = "plan step 0" + of_n + " " + a0 +
                      " replaced by do_safe(" + chosen + ") by " +
                      SourceOf(verified->extension, chosen);
  }
}

void Deliberator::Fallback(FailureCause cause, const std::string& why,
                           Decision& decision) {
  const std::string cause_name = FailureCauseName(cause);
  decision.outcome = Outcome::kFallback;
  decision.fallback_cause = cause_name;
  const double start = clock_.NowMs();
  auto result = Evaluate({"decision_failure(" + cause_name + ")"}, decision);
  decision.fallback_ms = clock_.NowMs() - start;
  std::string none;
  if (!result.ok()) {
    none = "the reasoning engine failed: " + ToString(result.error());
  } else if (result->inconsistency) {
    none = "decision_failure(" + cause_name +
           ") is inconsistent: " + ConflictText(*result->inconsistency);
  } else if (result->extension.SafeActions().empty()) {
    none =
        "no rule derives a do_safe from decision_failure(" + cause_name + ")";
  }
  if (!none.empty()) {
    decision.reason = cause_name + ": " + why + "; no fallback action: " + none;
    return;
  }
  decision.action = result->extension.SafeActions().front();
  decision.action_extension = result->extension.literals;
  decision.reason = cause_name + ": " + why + "; fallback do_safe(" +
                    decision.action + ") by " +
                    SourceOf(result->extension, decision.action);
}

void Deliberator::TrackRunningSkill(Seconds now,
                                    const std::optional<SkillExecution>& latest,
                                    bool record, Decision& decision) {
  if (decision.action.empty()) return;
  const std::optional<SkillCall> as_call = AsSkillCall(decision.action);
  if (!as_call) {
    decision.reason += "; not sent: " + decision.action +
                       " is not a skill name with atom arguments";
    return;
  }
  const SkillCall& call = *as_call;
  decision.action = call.skill;
  decision.action_args = call.args;
  if (latest && latest->call == call) {
    const bool running = latest->state == SkillState::kRunning;
    // Its effect holds: sending it again would only repeat it (e.g. a
    // shut_down that the theory keeps ordering once stopped).
    const bool succeeded = latest->state == SkillState::kSuccess;
    const bool pending = !latest->state && !latest->given_up;
    if (running || succeeded || pending) {
      const char* how = running ? "running" : succeeded ? "succeeded" : "sent";
      // A replayed W_obs names the skill but not its trigger's id.
      decision.reason = std::string(OutcomeName(decision.outcome)) + " (" +
                        decision.reason + "), " + how +
                        (record ? " as trigger " + std::to_string(latest->id)
                                : std::string(" as the latest skill"));
      decision.outcome = Outcome::kContinue;
      if (pending && !latest->resent_at &&
          now - latest->triggered_at > options_.status_timeout) {
        // The trigger or its statuses may have been lost: once more, with
        // the same id, which a skill layer that has it takes for a repeat.
        decision.trigger_id = latest->id;
        decision.unacknowledged = "resent";
        decision.reason += ", sent again: no status within " +
                           FormatNumber(options_.status_timeout) + " s";
        if (record) store_.RecordResent(latest->id, now);
      }
      return;
    }
  }
  if (!record) return;
  decision.trigger_id = store_.NextTriggerId();
  store_.RecordTrigger(decision.trigger_id, call, now);
}

void Deliberator::Reset() {
  store_.Reset();
  mission_complete_ = false;
  last_observations_.clear();
}

Expected<WhatIfAnswer> Deliberator::WhatIf(
    const std::vector<std::string>& add,
    const std::vector<std::string>& remove) {
  if (!last_) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "no decision cycle has run yet");
  }
  // Literals as the engine writes them, so that "~ usbl_captured" removes
  // "~usbl_captured".
  auto normalise = [](const std::vector<std::string>& texts)
      -> Expected<std::vector<std::string>> {
    std::vector<std::string> out;
    for (const std::string& text : texts) {
      auto literal = ParseLiteral(text);
      if (!literal.ok()) {
        return Unexpected(literal.error().code,
                          "'" + text + "': " + literal.error().message);
      }
      out.push_back(ToString(*literal));
    }
    return out;
  };
  auto added = normalise(add);
  if (!added) return Unexpected(added.error());
  auto removed = normalise(remove);
  if (!removed) return Unexpected(removed.error());
  const std::set<std::string> gone(removed->begin(), removed->end());
  auto keep = [&gone](const std::vector<std::string>& literals) {
    std::vector<std::string> out;
    for (const auto& literal : literals) {
      if (gone.count(literal) == 0) out.push_back(literal);
    }
    return out;
  };
  std::vector<std::string> observations = keep(last_observations_);
  for (const auto& literal : *added) {
    if (std::find(observations.begin(), observations.end(), literal) ==
        observations.end()) {
      observations.push_back(literal);
    }
  }
  const std::vector<std::string> statics = keep(mission_facts_);

  WhatIfAnswer answer;
  Decision& decision = answer.decision;
  decision.cycle = last_->cycle;
  decision.stamp = last_->stamp;
  decision.rules_hash = options_.rules_hash;
  decision.observations = observations;
  decision.observations.insert(decision.observations.end(), statics.begin(),
                               statics.end());
  // Unchanged static facts are not closed again (Engine::SetStaticFacts).
  Expected<reasoning::ExtensionResult> first =
      Unexpected(ErrorCode::kInternal, "not computed");
  if (auto set = engine_.SetStaticFacts(statics); !set.ok()) {
    first = Unexpected(set.error());
  } else if (auto obs = engine_.SetObservations(observations); !obs.ok()) {
    first = Unexpected(obs.error());
  } else {
    first = Evaluate({}, decision);
  }
  if (first.ok() && !first->inconsistency &&
      !first->extension.SafeActions().empty()) {
    answer.safety_action = first->extension.SafeActions().front();
  }
  // The freshness of the latest cycle: what-if asks about literals, not
  // about the time that has passed since.
  const bool fresh = last_->fallback_cause !=
                     FailureCauseName(FailureCause::kSkillLayerSilent);
  DecideFrom(first, fresh, "", decision);
  if (auto call = AsSkillCall(decision.action)) {
    decision.action = call->skill;
    decision.action_args = call->args;
  }

  // The engine back to the latest cycle's W_obs, so that the next cycle
  // starts from what it would have started from.
  Expected<void> restored = engine_.SetStaticFacts(mission_facts_);
  if (restored.ok()) restored = engine_.SetObservations(last_observations_);
  if (!restored.ok()) return Unexpected(restored.error());

  auto difference = [](const std::vector<std::string>& a,
                       const std::vector<std::string>& b) {
    const std::set<std::string> in_b(b.begin(), b.end());
    std::vector<std::string> out;
    for (const auto& x : a) {
      if (in_b.count(x) == 0) out.push_back(x);
    }
    return out;
  };
  auto blocked_texts = [](const std::vector<reasoning::BlockedDefault>& all) {
    std::vector<std::string> out;
    out.reserve(all.size());
    for (const auto& blocked : all) {
      out.push_back(blocked.label + ": " + blocked.consequent);
    }
    return out;
  };
  answer.added = difference(decision.extension, last_->extension);
  answer.removed = difference(last_->extension, decision.extension);
  answer.now_applied =
      difference(decision.applied_defaults, last_->applied_defaults);
  answer.no_longer_applied =
      difference(last_->applied_defaults, decision.applied_defaults);
  const auto blocked_now = blocked_texts(decision.blocked_defaults);
  const auto blocked_then = blocked_texts(last_->blocked_defaults);
  answer.now_blocked = difference(blocked_now, blocked_then);
  answer.no_longer_blocked = difference(blocked_then, blocked_now);
  return answer;
}

Expected<bool> Deliberator::SeveralExtensions() {
  if (!last_) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "no decision cycle has run yet");
  }
  auto set = engine_.SetObservations(last_observations_);
  if (!set.ok()) return Unexpected(set.error());
  auto two = engine_.ComputeAllExtensions(1);
  if (!two.ok()) return Unexpected(two.error());
  return two->multiple;
}

Expected<Explanation> Deliberator::Explain(const std::string& text) {
  return ExplainWith(text, {});
}

Expected<Explanation> Deliberator::ExplainWith(
    const std::string& text, const std::vector<std::string>& extra) {
  auto parsed = ParseLiteral(text);
  if (!parsed.ok()) return Unexpected(parsed.error());
  if (!last_) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "no decision cycle has run yet");
  }
  Explanation explanation;
  explanation.literal = ToString(*parsed);
  // The latest cycle's W_obs, or with `extra` the one its fallback or
  // verification saw, and that extension's blocked defaults.
  std::vector<std::string> observations = last_observations_;
  std::vector<reasoning::BlockedDefault> blocked_defaults =
      last_->blocked_defaults;
  std::string conflict = last_->inconsistent ? last_->conflict : "";
  if (!extra.empty()) {
    if (last_->inconsistent) observations.clear();
    observations.insert(observations.end(), extra.begin(), extra.end());
  }
  auto set = engine_.SetObservations(observations);
  if (!set.ok()) return Unexpected(set.error());
  if (!extra.empty()) {
    auto result = engine_.ComputeExtension();
    if (!result.ok()) return Unexpected(result.error());
    conflict =
        result->inconsistency ? ConflictText(*result->inconsistency) : "";
    blocked_defaults = result->extension.blocked;
  }
  auto derivation = engine_.Explain(explanation.literal);
  if (derivation.ok()) {
    explanation.holds = true;
    explanation.text = reasoning::FormatDerivation(*derivation);
    return explanation;
  }
  if (derivation.error().code != ErrorCode::kInvalidArgument) {
    return Unexpected(derivation.error());
  }
  if (!conflict.empty()) {
    explanation.text =
        "W_obs is inconsistent (" + conflict + "): there is no extension";
    return explanation;
  }
  std::vector<std::string> reasons;
  for (const auto& blocked : blocked_defaults) {
    if (blocked.consequent != explanation.literal) continue;
    reasons.push_back("default " + blocked.label + " would add it, but " +
                      blocked.blocking_literal + " (by " +
                      blocked.blocking_rule + ") blocks it");
  }
  TermLiteral complement = *parsed;
  complement.negated = !complement.negated;
  const std::string complement_text = ToString(complement);
  auto against = engine_.Explain(complement_text);
  if (against.ok()) {
    reasons.push_back("its complement is in the extension:\n" +
                      reasoning::FormatDerivation(*against));
  }
  if (reasons.empty()) {
    reasons.push_back(
        "nothing derives it: no observation, W rule or applicable default "
        "concludes it");
  }
  explanation.text = Join(reasons, "\n");
  return explanation;
}

}  // namespace nmr_deliberation::decision

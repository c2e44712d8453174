// The decision cycle of doc/design.md ("One decision cycle") and the
// paper's section IV.C: observations -> extension -> safety action, or
// goals and state -> planner -> verified first step -> skill trigger; a
// rule-defined fallback when a step fails. ROS-free: the node feeds the
// observation store, calls Cycle() at its rate and publishes the result.
#ifndef NMR_DELIBERATION_DECISION_DELIBERATOR_H_
#define NMR_DELIBERATION_DECISION_DELIBERATOR_H_

#include <cstdint>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/clock.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/decision/observation_store.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::decision {

struct DeliberatorOptions {
  // Resources and data older than this are absent from W_obs (seconds).
  Seconds max_observation_age = 3.0;
  // A trigger with no status this long after it was sent is sent once
  // more; with none this long after that, it is given up (seconds).
  Seconds status_timeout = 3.0;
  // Hash of the loaded rule files, copied into every Decision.
  std::string rules_hash;
};

// The answer to "why is X in / not in the extension?".
struct Explanation {
  std::string literal;  // as the engine writes it
  bool holds = false;
  std::string text;
};

// What the node would do on the latest cycle's W_obs changed by a few
// literals (Deliberator::WhatIf).
struct WhatIfAnswer {
  // The cycle's record as Cycle would fill it from the changed W_obs,
  // before the comparison with the running skill: no trigger is sent and
  // nothing is recorded. Its cycle and stamp are the latest cycle's.
  Decision decision;
  // A of the first extension's first do_safe(A); empty if none.
  std::string safety_action;
  // The extension's literals that the latest cycle's extension did not
  // hold, and those it held that are gone.
  std::vector<std::string> added;
  std::vector<std::string> removed;
  // Default instances ("label: consequent") applied or blocked now and not
  // in the latest cycle, and the other way round.
  std::vector<std::string> now_applied;
  std::vector<std::string> no_longer_applied;
  std::vector<std::string> now_blocked;
  std::vector<std::string> no_longer_blocked;
};

class Deliberator {
 public:
  // `engine` holds the loaded theory; it, `planner` and `clock` must
  // outlive the Deliberator, which uses the engine from the calling thread
  // and sets its static facts and observations.
  Deliberator(DeliberatorOptions options, Mission mission,
              ProblemWriter problem_writer, reasoning::Reasoner& engine,
              Planner& planner, Clock& clock);

  ObservationStore& observations() { return store_; }
  const Mission& mission() const { return mission_; }

  // One cycle at time `now` (the node's clock, seconds). When the Decision
  // has a trigger_id other than 0, the caller sends that trigger (action,
  // action_args); the store already counts it as the latest skill.
  //
  // W_obs = the store's literals + the mission's facts.
  //  - Cl(W_obs) inconsistent: fallback inconsistent_observations, W_obs
  //    replaced by the mission's facts.
  //  - no fresh resource or datum: fallback skill_layer_silent.
  //  - do_safe(A) in the extension: outcome safety, the first such A,
  //    sent before any planning (and during it: SetObservationPoll).
  //  - no goal, or every goal holds in the state: mission_complete, no
  //    trigger (mission_complete_news on the first such cycle in a row).
  //  - else the problem goes to the planner; a timeout, an unsolvable
  //    problem or any other failure (an empty plan included) is the
  //    fallback planner_timeout / unsolvable / planner_failed.
  //  - next_action(a0) is added to W_obs: the first do_safe(A) of that
  //    extension is sent (outcome plan if A = a0, override otherwise); none
  //    is the fallback no_verified_action.
  //  - fallback(Cause): W_obs + decision_failure(Cause); its first do_safe
  //    is the action; none leaves the action empty and says so.
  // An action equal to the latest skill while that one runs, after it
  // succeeded, or while it has no status yet and is not given up, is
  // outcome continue and sends nothing. Any other action (a different one,
  // or the same after a failure or an interruption) is a new trigger, with
  // an id larger than every id seen.
  //
  // A trigger without any status status_timeout after it was sent is sent
  // once more, same id (unacknowledged "resent"; the skill layer ignores a
  // repeated id, so a running skill goes on). Without a status
  // status_timeout after that, it is given up (unacknowledged "given_up"):
  // W_obs no longer says it runs and, unless the first extension holds a
  // do_safe, the cycle is the fallback no_skill_status.
  Decision Cycle(Seconds now);

  // Delivers what the skill layer sent since the last call into the store
  // (the node runs its pending message callbacks) and says whether
  // anything arrived.
  using ObservationPoll = std::function<bool()>;
  // With a poll, the planner runs on a thread of its own and the cycle
  // calls `poll` every 10 ms of wall time until it answers. When something
  // arrived, the first extension is computed again on the store's
  // literals: one with a do_safe ends the cycle at once, outcome safety,
  // and the planner's answer is dropped when it comes (the next planning
  // cycle waits for it first, at most planner_timeout). A hanging planner
  // thus never delays a safety action. Without a poll (the default) the
  // planner runs on the calling thread.
  void SetObservationPoll(ObservationPoll poll) { poll_ = std::move(poll); }

  // Forgets the observations, the executions and the mission's completion,
  // for a new mission with the same theory; the next trigger id is still
  // larger than every id seen.
  void Reset();

  // The cycle `cycle` at `now` again, from a recorded W_obs instead of the
  // store (nmr_replay): `observations` are the store's literals of that
  // cycle (W_obs less the mission's facts, which are this Deliberator's).
  // A resource(R,S) or data literal among them is a fresh reading; their
  // skill(A,Status) is the latest skill (a trigger without a status yet is
  // written as running). The decision is Cycle's, but the store is neither
  // read nor changed and no trigger is recorded: trigger_id is 0.
  Decision Replay(std::uint64_t cycle, Seconds now,
                  const std::vector<std::string>& observations);

  // What Cycle would decide if the latest cycle's W_obs (the store's
  // literals and the mission's facts) had `add` and lacked `remove`. The
  // planner runs; the store, the running skill, the latest record and the
  // engine's W_obs are as they were. kSyntax for a literal that does not
  // parse; kInvalidArgument before the first cycle.
  Expected<WhatIfAnswer> WhatIf(const std::vector<std::string>& add,
                                const std::vector<std::string>& remove);

  // The hash copied into every later Decision (after a change of theory).
  void SetRulesHash(std::string hash) { options_.rules_hash = std::move(hash); }
  const std::string& rules_hash() const { return options_.rules_hash; }

  // The latest cycle's record; nullopt before the first.
  const std::optional<Decision>& last() const { return last_; }

  // Evaluates `literal` against the theory and the latest cycle's W_obs.
  // kSyntax if it does not parse; kInvalidArgument before the first cycle.
  Expected<Explanation> Explain(const std::string& literal);
  // The same against the latest cycle's W_obs (none if it was
  // inconsistent) plus `extra`, e.g. {"next_action(dive)"}: the extension
  // that verifies a step or the fallback's.
  Expected<Explanation> ExplainWith(const std::string& literal,
                                    const std::vector<std::string>& extra);

  // Whether the theory has more than one extension under the latest
  // cycle's W_obs (the priority order then chose the one acted on); false
  // when W_obs is inconsistent. kInvalidArgument before the first cycle.
  Expected<bool> SeveralExtensions();

 private:
  // The engine's static facts are the mission's, set at the first cycle;
  // its observations are the store's, set at each cycle.
  Expected<reasoning::ExtensionResult> Observe(
      const std::vector<std::string>& observations, Decision& decision);
  // The extension of the engine's W_obs plus `extra`.
  Expected<reasoning::ExtensionResult> Evaluate(
      const std::vector<std::string>& extra, Decision& decision);
  // Everything after the first extension: an engine failure or an
  // inconsistency, the silent skill layer (`fresh` false), a trigger given
  // up (`given_up` says which) without a safety action, or Decide.
  void DecideFrom(const Expected<reasoning::ExtensionResult>& first, bool fresh,
                  const std::string& given_up, Decision& decision);
  void Decide(const reasoning::Extension& extension, Decision& decision);
  // Copies the first extension's literals and defaults into `decision`.
  static void RecordExtension(const reasoning::Extension& extension,
                              Decision& decision);
  // The planner's answer to `problem`; nullopt when observations that
  // arrived meanwhile (poll_) give a do_safe, `decision` then being that
  // safety decision.
  std::optional<Expected<planning::Plan>> SolveWatching(
      const std::string& problem, Decision& decision);
  // W_obs + decision_failure(Cause), W_obs as the engine holds it.
  void Fallback(FailureCause cause, const std::string& why, Decision& decision);
  // A cycle from `observations` (the store's part of W_obs), `fresh` (any
  // resource or datum fresh), the latest skill and the trigger Cycle gave
  // up on (`given_up`, empty if none); Cycle and Replay.
  Decision Run(std::uint64_t cycle, Seconds now,
               std::vector<std::string> observations, bool fresh,
               const std::optional<SkillExecution>& latest, bool record,
               const std::string& given_up);
  // Outcome continue when the action repeats `latest` while it runs, after
  // it succeeded or while it has no status yet; else, with `record`, a new
  // trigger in the store.
  void TrackRunningSkill(Seconds now,
                         const std::optional<SkillExecution>& latest,
                         bool record, Decision& decision);

  DeliberatorOptions options_;
  Mission mission_;
  std::vector<std::string> mission_facts_;
  ProblemWriter problem_writer_;
  reasoning::Reasoner& engine_;
  Planner& planner_;
  Clock& clock_;
  ObservationStore store_;
  std::uint64_t cycle_ = 0;
  bool mission_complete_ = false;
  bool static_facts_set_ = false;
  // The store's literals of the latest cycle (W_obs less the mission's).
  std::vector<std::string> last_observations_;
  std::optional<Decision> last_;
  ObservationPoll poll_;
  // True while Cycle decides (SolveWatching watches then only).
  bool watching_ = false;
  // A planner call whose answer a safety action made moot.
  std::future<Expected<planning::Plan>> abandoned_;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_DELIBERATOR_H_

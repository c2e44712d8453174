// Grounding in three phases, as Fast Downward's translator does it:
// normalise (names to numbers, formulas compiled; grounding/normalise.h),
// instantiate (the schemas to a fixpoint of relaxed reachability over
// atoms, formulas in normal form; grounding/instantiate.h), finish (negated
// fluents, relaxed reachability over the ground actions, pruning and
// renumbering; grounding/finish.h).
#include "nmr_deliberation/planning/grounding.h"

#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "grounding/budget.h"
#include "grounding/facts.h"
#include "grounding/finish.h"
#include "grounding/instantiate.h"
#include "grounding/normalise.h"

namespace nmr_deliberation::planning {

namespace {

std::string Upper(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string Task::ActionName(int action) const {
  const GroundAction& a = actions[action];
  if (a.schema < 0) return "REACH-GOAL";
  std::string s = Upper(schema_names[a.schema]);
  for (int o : a.args) s += " " + Upper(objects[o]);
  return s;
}

std::string Task::ActionPddl(int action) const {
  const GroundAction& a = actions[action];
  if (a.schema < 0) return "(reach-goal)";
  std::string s = "(" + schema_names[a.schema];
  for (int o : a.args) s += " " + objects[o];
  return s + ")";
}

Expected<GroundingResult> Ground(const Domain& domain, const Problem& problem,
                                 const GroundingLimits& limits) {
  grounding::FactTable facts;
  std::vector<GroundAction> actions;
  grounding::Budget budget(limits, problem.file, facts, actions);

  auto task = grounding::Normalise(domain, problem);
  if (!task) return Unexpected(task.error());

  GroundingResult result;
  grounding::Instantiator instantiator(domain, *task, &facts, &actions,
                                       &budget);
  if (auto r = instantiator.Run(); !r) return Unexpected(r.error());
  result.stats.schemas = static_cast<int>(domain.actions.size());
  result.stats.candidates = static_cast<long long>(actions.size());
  auto goal = instantiator.Goal(problem.file);
  if (!goal) return Unexpected(goal.error());
  if (goal->outcome != GroundingOutcome::kTask) {
    result.outcome = goal->outcome;
    return result;
  }

  grounding::MaintainNegations(facts, &actions);
  const std::vector<int> init =
      grounding::InitialFacts(*task, instantiator.init_atoms(), &facts);
  grounding::Finish(domain, facts, init, goal->facts, &task->names, &actions,
                    &result);
  return result;
}

}  // namespace nmr_deliberation::planning

// The last phase of grounding: negated fluents maintained as facts of their
// own, the initial state as facts, relaxed reachability over the ground
// actions (conditional effects included), then what cannot matter removed
// (unreachable actions and effects, facts that always hold or that nothing
// needs) and the facts that remain renumbered densely, in their order.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FINISH_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FINISH_H_

#include <vector>

#include "facts.h"
#include "keys.h"
#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "normalise.h"

namespace nmr_deliberation::planning::grounding {

// Adding p deletes (not p) and deleting p adds it.
void MaintainNegations(const FactTable& facts,
                       std::vector<GroundAction>* actions);

// The facts of the initial state, sorted: its atoms that are not static,
// and the negations of the atoms that are not in it.
std::vector<int> InitialFacts(const NormalTask& task, const KeyMap& init_atoms,
                              FactTable* facts);

// The task searched, into `result` (its task and the reachable and
// relevant counts of its stats), or kGoalFalse when a goal fact is not
// relaxed-reachable. Takes the actions and the objects.
void Finish(const Domain& domain, const FactTable& facts,
            const std::vector<int>& init, const std::vector<int>& goal,
            Names* names, std::vector<GroundAction>* actions,
            GroundingResult* result);

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FINISH_H_

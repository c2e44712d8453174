// The second phase of grounding: the action schemas instantiated to a
// fixpoint of relaxed reachability over atoms. A binding of a schema's
// parameters is grounded once the top-level atoms of its precondition are
// among those the initial state and the actions grounded so far can make
// true; its precondition and effects are then brought to normal form (one
// ground action per disjunct). Then the goal, in normal form too.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_INSTANTIATE_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_INSTANTIATE_H_

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "budget.h"
#include "facts.h"
#include "keys.h"
#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "normal_form.h"
#include "normalise.h"

namespace nmr_deliberation::planning::grounding {

// The goal as one conjunction of facts.
struct GroundGoal {
  GroundingOutcome outcome = GroundingOutcome::kTask;
  std::vector<int> facts;  // sorted; with kTask
};

class Instantiator {
 public:
  // Ground actions go to `actions`, facts to `facts`; `task` must outlive
  // the instantiator.
  Instantiator(const Domain& domain, const NormalTask& task, FactTable* facts,
               std::vector<GroundAction>* actions, Budget* budget);
  ~Instantiator();

  // Every schema to the fixpoint. Errors: the budget's, kResource for a
  // normal form beyond bounds.
  Expected<void> Run();

  // The goal's normal form. A disjunctive goal gets an artificial fact and
  // an artificial action per disjunct that adds it.
  Expected<GroundGoal> Goal(const std::string& file);

  // The atoms true initially.
  const KeyMap& init_atoms() const { return init_atoms_; }

 private:
  struct Constraint;
  struct IndexedConstraint;
  struct Schema;

  void IndexInitialAtoms(std::vector<Key>* keys);
  Expected<void> ToFixpoint();
  void Prepare(int schema, Schema* out);
  void IndexConstraints(Schema* out);
  Expected<void> InstantiateSchema(int schema, Schema* data);
  Expected<void> Enumerate(size_t depth);
  bool Holds(const Constraint& c);
  bool AllHold(const std::vector<const Constraint*>& checked);
  bool FindBitsets(size_t depth);
  Expected<void> Build(size_t num_params, const CFormula& pre,
                       const CEffect& eff);
  void BuildSimple(size_t num_params, const Schema& data);
  void Keep(GroundAction action);
  void Reach(int fact);

  const Domain& domain_;
  const NormalTask& task_;
  const Names& names_;
  FactTable& facts_;
  std::vector<GroundAction>& actions_;
  Budget& budget_;
  KeyMap init_atoms_;
  KeyMap reached_;  // atoms possibly reachable
  AtomIndex init_index_, reached_index_;
  std::vector<long long> reached_count_;  // per predicate, atoms reached
  size_t words_ = 1;                      // of a bitset over the objects
  Binding binding_;
  NormalForms forms_;
  std::vector<std::unique_ptr<Schema>> schemas_;
  int schema_ = -1;
  Schema* schema_data_ = nullptr;
};

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_INSTANTIATE_H_

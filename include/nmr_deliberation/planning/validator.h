// A plan validator on the lifted semantics of the domain and problem,
// independent of the grounding and search code: each step's action is looked
// up by name, its arguments checked against the parameter types, its
// precondition evaluated on the current state (quantifiers over the
// objects, closed world, equality by name), its effects applied (conditions
// on the state before the step, deletes before adds), and the goal checked
// at the end.
#ifndef NMR_DELIBERATION_PLANNING_VALIDATOR_H_
#define NMR_DELIBERATION_PLANNING_VALIDATOR_H_

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/plan.h"

namespace nmr_deliberation::planning {

struct PlanCheck {
  bool valid = false;
  bool timed_out = false;  // stopped by ValidationLimits: neither valid nor not
  int failed_step = -1;    // 0-based; plan.size() when the goal fails
  std::string message;     // why, naming the step and what does not hold
};

// A quantifier is evaluated over every object: a goal "(forall (?a ?b ?c ?d
// ?e ?f) ...)" over 100 objects has 10^12 cases, an effect "(forall (?a ?b
// ?c ?d) (p ?a ?b ?c ?d))" adds 10^8 atoms. These bound the work and the
// memory.
struct ValidationLimits {
  double time_limit_seconds = 0;  // wall clock from the call; 0: no limit
  // Atoms one step may add and delete; beyond, the plan is invalid at that
  // step ("effects of more than N atoms").
  size_t max_effect_atoms = 10'000'000;
};

// The validator of one domain, for checking many plans against it (a
// planner's answer every cycle): what depends on the domain alone (names
// and predicates as integers, the closure of every type under its parents,
// the actions' preconditions and effects over variable slots) is prepared
// once, here; a check then prepares only the problem (its objects, initial
// state and goal) and runs the plan on a set of integer facts. Copies share
// the prepared domain.
class PlanValidator {
 public:
  explicit PlanValidator(std::shared_ptr<const Domain> domain);

  PlanCheck Check(const Problem& problem, const std::vector<PlanStep>& plan,
                  const ValidationLimits& limits = {}) const;

  const Domain& domain() const { return *domain_; }

  struct Tables;  // the prepared domain (validator.cpp)

 private:
  std::shared_ptr<const Domain> domain_;
  std::shared_ptr<const Tables> tables_;
};

// PlanValidator(domain).Check(problem, plan, limits), for one plan.
PlanCheck ValidatePlan(const Domain& domain, const Problem& problem,
                       const std::vector<PlanStep>& plan,
                       const ValidationLimits& limits = {});

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_VALIDATOR_H_

// Grounding a PDDL task into integer facts and actions, as FF does: every
// action schema is instantiated over the objects of its parameter types,
// static predicates (never changed by an effect) and equality are evaluated
// away, the ADL constructs are compiled away (quantifiers expanded over the
// objects, formulas turned into disjunctive normal form with one action per
// disjunct, negated fluents encoded as facts of their own, `when` effects
// kept as conditional effects), and only the actions and facts reachable in
// the relaxed problem (delete lists ignored) are kept.
#ifndef NMR_DELIBERATION_PLANNING_GROUNDING_H_
#define NMR_DELIBERATION_PLANNING_GROUNDING_H_

#include <cstddef>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/pddl.h"

namespace nmr_deliberation::planning {

// A conditional effect; an unconditional one has an empty `condition`.
struct GroundEffect {
  std::vector<int> condition;  // facts, sorted
  std::vector<int> add;        // facts, sorted
  std::vector<int> del;        // facts, sorted
};

struct GroundAction {
  int schema = -1;        // index into Domain::actions; -1 for artificial
  std::vector<int> args;  // indices into Task::objects
  std::vector<int> pre;   // facts, sorted
  std::vector<GroundEffect> effects;
};

// A grounded task: facts 0..facts.size()-1, states are sets of facts.
struct Task {
  std::vector<std::string> objects;       // lower case
  std::vector<std::string> schema_names;  // lower case
  std::vector<std::string> facts;         // e.g. "(on a b)", "(not (clear a))"
  std::vector<GroundAction> actions;
  std::vector<int> init;  // sorted
  std::vector<int> goal;  // sorted; a conjunction of facts

  // "PICK BALL4 ROOMA LEFT" (upper case, as FF prints it).
  std::string ActionName(int action) const;
  // "(pick ball4 rooma left)", one line of a plan file.
  std::string ActionPddl(int action) const;
  bool IsArtificial(int action) const { return actions[action].schema < 0; }
};

enum class GroundingOutcome {
  kTask,       // a task to search
  kGoalTrue,   // the goal simplified to TRUE (static facts only)
  kGoalFalse,  // the goal is FALSE: static or relaxed-unreachable
};

struct GroundingStats {
  int schemas = 0;           // action templates instantiated
  long long candidates = 0;  // ground actions built before reachability
  int reachable_facts = 0;
  int reachable_actions = 0;
  int relevant_facts = 0;
};

struct GroundingResult {
  GroundingOutcome outcome = GroundingOutcome::kTask;
  Task task;
  GroundingStats stats;
};

// Bounds on one grounding. Grounding is polynomial in the objects with the
// actions' arity as exponent (and exponential in a formula's quantifier and
// disjunction structure), so a short file can ask for more than any machine
// has: these bounds make such a run end with an error instead.
struct GroundingLimits {
  // Wall-clock seconds from the call; 0: no limit. Checked between ground
  // actions, objects of a quantifier and conjunctions of a normal form.
  double time_limit_seconds = 0;
  // An estimate of the bytes the grounding holds (ground actions, facts and
  // normal forms, with their containers' overhead); 0: no limit.
  size_t max_bytes = size_t{4096} << 20;
};

// Grounds `problem`; errors (kSemantic, located) for an object of a wrong
// type; kResource if a formula's normal form grows beyond bounds or the
// grounding would hold more than `limits.max_bytes`; kTimeout when
// `limits.time_limit_seconds` passes.
Expected<GroundingResult> Ground(const Domain& domain, const Problem& problem,
                                 const GroundingLimits& limits = {});

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_GROUNDING_H_

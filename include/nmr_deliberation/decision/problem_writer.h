// Writes the PDDL problem of one cycle: the mission's objects, the state
// literals that are domain predicates as :init, the goals as :goal.
#ifndef NMR_DELIBERATION_DECISION_PROBLEM_WRITER_H_
#define NMR_DELIBERATION_DECISION_PROBLEM_WRITER_H_

#include <cstddef>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/planner_client.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::decision {

// What the writer needs of a domain.
struct DomainSignature {
  std::string name;                               // (domain NAME)
  std::map<std::string, std::size_t> predicates;  // name -> arity
  std::set<std::string> constants;
  // The type the problem gives its objects; empty for an untyped domain.
  std::string object_type;
};

// The signature of a parsed domain; object_type is "waypoint" when the
// domain declares that type (doc/skill_layer_contract.md, "Mission files"),
// else empty.
DomainSignature SignatureOf(const planning::Domain& domain);

// One cycle's problem twice: the text the planner reads, and the same
// problem as the planning library's model (what planning::ParseProblem reads
// from the text: names in lower case, objects typed as in :objects), built
// from the same atoms, so that a plan is checked without reading the text
// back.
struct CycleProblem {
  std::string pddl;
  planning::Problem model;
};

class ProblemWriter {
 public:
  ProblemWriter(planning::Domain domain, std::vector<std::string> objects);

  // Reads the domain file with the planning library's parser.
  static Expected<ProblemWriter> FromDomainFile(
      const std::string& domain_file, std::vector<std::string> objects);

  // The problem. :init holds every positive literal of `state` whose
  // name and arity are a domain predicate and whose arguments are all
  // objects or domain constants (others are not facts of the planning
  // model and are left out), in the order given, duplicates dropped.
  // :goal is (and G...) of `goals` in the order given; a goal may be
  // negative ("~at(home)" becomes (not (at home))). A goal whose predicate
  // or arity is not in the domain, or whose argument is not an object or
  // constant, is a kSemantic error naming the goal.
  Expected<CycleProblem> Build(const std::vector<std::string>& state,
                               const std::vector<std::string>& goals) const;
  // Build()'s text.
  Expected<std::string> Write(const std::vector<std::string>& state,
                              const std::vector<std::string>& goals) const;

  // Checks `plan` against the domain and `problem`, a model Build()
  // returned, with the domain's planning::PlanValidator (prepared once,
  // when the writer is made): every step's action is one of
  // the domain, its arguments objects of the problem of the right types,
  // its precondition holds when it starts, and the goal holds after the
  // last step. kSemantic with the validator's reason (the step and what
  // does not hold) otherwise; a planner's output is not trusted.
  Expected<void> CheckPlan(const planning::Problem& problem,
                           const planning::Plan& plan) const;

  const DomainSignature& domain() const { return domain_; }

 private:
  // The parsed domain, and its validator; shared by the copies.
  planning::PlanValidator validator_;
  DomainSignature domain_;
  std::vector<std::string> objects_;
  std::set<std::string> names_;  // objects and constants
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_PROBLEM_WRITER_H_

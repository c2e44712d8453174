// The first phase of grounding: names resolved to numbers. Objects and
// predicates are numbered, each type gets the objects it holds (with its
// subtypes'), predicates are classed as static (no effect changes them) or
// added (some effect adds them), and every formula and effect of the actions
// and the goal is compiled with its terms and quantifier domains resolved.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMALISE_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMALISE_H_

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/pddl.h"

namespace nmr_deliberation::planning::grounding {

// A formula with names resolved: term >= 0 is an object, term < 0 the
// variable slot -term-1.
struct CFormula {
  FormulaKind kind = FormulaKind::kTrue;
  int predicate = -1;
  std::vector<int> terms;
  std::vector<int> slots;                 // quantified variables
  std::vector<std::vector<int>> domains;  // their objects
  std::vector<CFormula> children;
};

struct CEffect {
  EffectKind kind = EffectKind::kAnd;
  int predicate = -1;
  std::vector<int> terms;
  std::vector<int> slots;
  std::vector<std::vector<int>> domains;
  CFormula condition;
  std::vector<CEffect> children;
};

// Objects and predicates by number.
struct Names {
  std::vector<std::string> objects;
  std::unordered_map<std::string, int> object_index;
  std::unordered_map<std::string, std::vector<int>> type_objects;
  std::vector<std::string> predicates;
  std::vector<size_t> arity;  // per predicate
  std::unordered_map<std::string, int> predicate_index;
  std::vector<char> is_static;  // per predicate: no effect changes it
  std::vector<char> added;      // per predicate: some effect adds it

  // The objects of any of `types`, in declaration order.
  std::vector<int> ObjectsOf(const std::vector<std::string>& types) const;
};

// An action schema compiled: parameter k is slot k.
struct CompiledSchema {
  CFormula pre;
  CEffect eff;
  std::vector<std::vector<int>> domains;  // per parameter, its objects
  size_t slots = 0;    // parameters and quantified variables, plus one
  bool empty = false;  // a parameter type without objects
};

struct NormalTask {
  Names names;
  std::vector<CompiledSchema> schemas;  // one per Domain::actions
  CFormula goal;
  size_t goal_slots = 0;
  // The initial atoms as (predicate, objects).
  std::vector<std::pair<int, std::vector<int>>> init;
};

// Errors: kResource (more than 65534 objects or predicates, a predicate of
// more than 15 or an action of more than 16 parameters), kSemantic (an
// undeclared parameter or object, located).
Expected<NormalTask> Normalise(const Domain& domain, const Problem& problem);

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMALISE_H_

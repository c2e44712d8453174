// PDDL domains and problems as the parser reads them: the STRIPS subset with
// typing, negative preconditions and equality, plus the ADL features FF
// handles (disjunctive, existential and universal preconditions, conditional
// effects). Names are stored in lower case (PDDL is case-insensitive).
//
// This is the lifted representation: the grounding (grounding.h) and the
// plan validator (validator.h) both start from it.
#ifndef NMR_DELIBERATION_PLANNING_PDDL_H_
#define NMR_DELIBERATION_PLANNING_PDDL_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::planning {

// Where a construct starts in its file (line and column count from 1).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// "FILE:LINE:COL", the prefix of every parse and semantic error.
std::string ToString(const SourceLocation& location);

// A parameter, variable, constant or object with its type. `types` holds one
// name, or several for `(either t1 t2 ...)`; an untyped name is of type
// "object".
struct TypedName {
  std::string name;  // variables keep their '?'
  std::vector<std::string> types;
  SourceLocation location;
};

struct TypeDecl {
  std::string name;
  std::vector<std::string> parents;  // "object" for a top-level type
  SourceLocation location;
};

struct Predicate {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation location;
};

// A variable ("?x") or a constant/object name.
struct Term {
  std::string name;
  bool is_variable() const { return !name.empty() && name[0] == '?'; }
};

enum class FormulaKind {
  kTrue,    // the empty conjunction "()"
  kAtom,    // (predicate term ...)
  kEquals,  // (= t1 t2)
  kNot,     // (not f)
  kAnd,     // (and f ...)
  kOr,      // (or f ...)
  kImply,   // (imply f g): children[0] -> children[1]
  kExists,  // (exists (vars) f)
  kForall,  // (forall (vars) f)
};

struct Formula {
  FormulaKind kind = FormulaKind::kTrue;
  std::string predicate;             // kAtom
  std::vector<Term> terms;           // kAtom, kEquals
  std::vector<TypedName> variables;  // kExists, kForall
  std::vector<Formula> children;
  SourceLocation location;
};

enum class EffectKind {
  kAnd,     // (and e ...)
  kAdd,     // (predicate term ...)
  kDelete,  // (not (predicate term ...))
  kForall,  // (forall (vars) e)
  kWhen,    // (when condition e)
};

struct Effect {
  EffectKind kind = EffectKind::kAnd;
  std::string predicate;             // kAdd, kDelete
  std::vector<Term> terms;           // kAdd, kDelete
  std::vector<TypedName> variables;  // kForall
  Formula condition;                 // kWhen
  std::vector<Effect> children;      // kAnd: all; kForall, kWhen: one
  SourceLocation location;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  Formula precondition;  // kTrue when absent
  Effect effect;         // an empty kAnd when absent
  SourceLocation location;
};

struct Domain {
  std::string name;
  std::string file;
  std::vector<std::string> requirements;  // e.g. ":strips", ":typing"
  std::vector<TypeDecl> types;            // declared types (not "object")
  std::vector<TypedName> constants;
  std::vector<Predicate> predicates;
  std::vector<Action> actions;

  // nullptr when not declared.
  const Predicate* FindPredicate(std::string_view name) const;
  const Action* FindAction(std::string_view name) const;
};

// A ground atom of the initial state.
struct GroundAtom {
  std::string predicate;
  std::vector<std::string> args;
  SourceLocation location;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;  // those of the problem file only
  std::vector<GroundAtom> init;
  Formula goal;
};

// Bounds of the parser, so that what it accepts can be grounded and
// validated by code that recurses once per level of nesting and once per
// variable: lists nested deeper (the domain or problem's own "(define"
// counts as level 1), and more variables in scope at one place (an action's
// parameters and the variables of the quantifiers around it), are errors
// naming file and line. FF itself allows 15 parameters a schema.
inline constexpr size_t kMaxPddlNesting = 1000;
inline constexpr size_t kMaxPddlVariablesInScope = 256;

// The requirements the parser and planner support; any other one is an
// error naming it.
bool IsSupportedRequirement(std::string_view requirement);

// Parses a domain from `text`; `file` names it in error messages. Errors are
// kSyntax (with what was expected) or kSemantic (an undeclared predicate,
// type, constant or parameter, a wrong arity, an unsupported requirement),
// each message starting with "FILE:LINE:COL: ".
Expected<Domain> ParseDomain(std::string_view text, const std::string& file);
Expected<Domain> ParseDomainFile(const std::string& path);  // kIo if unreadable

// Parses a problem of `domain`; objects may be the domain's constants or the
// problem's objects.
Expected<Problem> ParseProblem(std::string_view text, const std::string& file,
                               const Domain& domain);
Expected<Problem> ParseProblemFile(const std::string& path,
                                   const Domain& domain);

// Reads a whole file; kIo naming the path if it cannot.
Expected<std::string> ReadTextFile(const std::string& path);

// All objects of a problem: the domain's constants, then the problem's
// objects (a name declared in both appears once, with the union of types).
std::vector<TypedName> AllObjects(const Domain& domain, const Problem& problem);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PDDL_H_

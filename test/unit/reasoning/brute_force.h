// A reference implementation of the extension semantics of doc/rule_language.md
// ("What the engine computes") for small propositional theories, written from
// the definition alone and independent of the engine: every subset of defaults
// is a candidate, and a candidate is kept when it is a consistent fixed point
// of Gamma. Used to check the engine on random theories.
#ifndef NMR_DELIBERATION_TEST_UNIT_REASONING_BRUTE_FORCE_H_
#define NMR_DELIBERATION_TEST_UNIT_REASONING_BRUTE_FORCE_H_

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace nmr_deliberation::reasoning::reference {

// Literals over at most kMaxAtoms atoms: 2 * atom is the atom, 2 * atom + 1
// its negation; kFalse is the constant `false` (a constraint's head).
constexpr int kMaxAtoms = 8;
constexpr int kFalse = 2 * kMaxAtoms;
constexpr int kMaxDefaults = 10;

// A set of literals (bit L set when literal L is in it).
using LiteralSet = std::uint32_t;

struct WRule {
  std::vector<int> body;  // empty: `true`
  int head = 0;           // a literal or kFalse
};

struct Default {
  std::vector<int> prerequisite;  // empty: `true`
  int consequent = 0;             // a literal (never kFalse)
};

struct Theory {
  int atoms = 0;
  std::vector<int> observations;  // W_obs
  std::vector<WRule> rules;       // W, in file order
  std::vector<Default> defaults;  // D, in file order (priority)
};

// Cl(X): the least superset of X closed under the W rules.
LiteralSet Closure(const Theory& theory, LiteralSet set);

// No `false`, no P together with ~P.
bool Consistent(LiteralSet set);

// Gamma(E) of doc/rule_language.md, computed as a fixpoint from Cl(W_obs).
LiteralSet Gamma(const Theory& theory, LiteralSet candidate);

LiteralSet ObservationSet(const Theory& theory);

// Every extension, by enumerating the subsets of defaults. Empty when
// Cl(W_obs) is inconsistent.
std::set<LiteralSet> AllExtensions(const Theory& theory);

// The priority extension: from Cl(W_obs), repeatedly apply the first
// default in file order whose prerequisite holds, whose consequent is new
// and whose consequent keeps the closure consistent, until none applies.
LiteralSet PriorityExtension(const Theory& theory);

// Names: atom i is `p<i>`; a negation is written `~p<i>`.
std::string LiteralName(int literal);
std::vector<std::string> LiteralNames(LiteralSet set);
std::string ToString(LiteralSet set);  // "{p0, ~p3}"

// The theory as a rule file (labels d<i> and w<i>), and its observations as
// literals for Engine::SetObservations.
std::string RuleFileText(const Theory& theory);
std::vector<std::string> ObservationLiterals(const Theory& theory);

struct GeneratorLimits {
  int max_atoms = kMaxAtoms;
  int max_defaults = kMaxDefaults;
  int max_rules = 15;
  int max_observations = 3;
  int max_body = 3;
};

// A random theory within the limits (at least one atom).
Theory RandomTheory(std::mt19937& random, const GeneratorLimits& limits = {});

// A random theory made of conflicts: defaults in opposite pairs (up to
// 2^pairs extensions), prerequisites on other defaults' atoms, and W rules
// chained along the atoms (p<i> -> p<i+1> or ~p<i+1>, either sign), so that
// one applied default blocks others several rules away. At least 2 atoms,
// at most kMaxDefaults defaults.
Theory ConflictingTheory(std::mt19937& random);

// A random theory of two to four blocks over disjoint atoms, each a chain
// of W rules along its atoms (blocking several rules deep) with opposite
// defaults at its ends, and now and then a rule or a constraint that joins
// two blocks: the search must split the independent blocks (up to 2^4
// extensions or more) and keep the joined ones together.
Theory BlockTheory(std::mt19937& random);

}  // namespace nmr_deliberation::reasoning::reference

#endif  // NMR_DELIBERATION_TEST_UNIT_REASONING_BRUTE_FORCE_H_

// The default-logic engine: an embedded SWI-Prolog that computes extensions
// of normal default theories read from rule files (doc/rule_language.md).
#ifndef NMR_DELIBERATION_REASONING_ENGINE_H_
#define NMR_DELIBERATION_REASONING_ENGINE_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::reasoning {

struct EngineOptions {
  // Folder holding the engine's own Prolog modules (the package's rules/nmr).
  std::string nmr_dir;
  // Bound on each Prolog stack (global, local, trail), in bytes.
  std::size_t stack_limit_bytes = std::size_t{512} << 20;
  // Bound on the logical inferences of one computation (extension,
  // enumeration, explanation); exceeding it is a kResource error.
  std::int64_t inference_limit = 50'000'000;
};

// A literal is written as Prolog writes it: "localized", "~usbl_captured",
// "at(home)", "do_safe(move_to(home,t1_start))".
using Literal = std::string;

struct AppliedDefault {
  std::string label;   // the default's label in its rule file
  Literal consequent;  // the ground consequent this instance added
};

struct BlockedDefault {
  std::string label;
  Literal consequent;         // the consequent it would have added
  Literal blocking_literal;   // the literal that made it inconsistent
  std::string blocking_rule;  // label of the rule or default that derived it
};

// How a literal came to be: an observation, a W rule or a default, with the
// derivations of the premises that rule used.
struct Derivation {
  Literal literal;
  std::string rule;  // rule or default label; "observation" for W_obs
  bool by_default = false;
  std::vector<Derivation> premises;
  // The premises are not given: the derivation is cut 1,000 levels deep or
  // after 10,000 steps (a long chain of rules, premises shared many times).
  bool truncated = false;
};

struct Cost {
  double time_ms = 0.0;         // wall time of the computation
  std::int64_t inferences = 0;  // SWI-Prolog logical inferences it took
};

struct Extension {
  std::vector<Literal> literals;        // every literal of the extension
  std::vector<AppliedDefault> applied;  // in the order they were applied
  std::vector<BlockedDefault> blocked;

  bool Contains(const Literal& literal) const;
  std::vector<Literal> SafeActions() const;  // A for every do_safe(A)
  std::vector<Literal> Goals() const;        // X for every goal(X)
  // S = E - G: every literal but goal(X) and ~goal(X), in derivation order.
  std::vector<Literal> State() const;
};

// Cl(W_obs) holds P and ~P (or false): the two derivations that clash.
struct Conflict {
  Derivation positive;
  Derivation negative;  // for `false`, the derivation of false and nothing
};

struct ExtensionResult {
  // When set, Cl(W_obs) is inconsistent and `extension` is empty.
  std::optional<Conflict> inconsistency;
  Extension extension;  // the extension of the priority order
  Cost cost;
};

struct AllExtensionsResult {
  std::optional<Conflict> inconsistency;
  std::vector<Extension> extensions;  // the first is the priority one
  bool multiple = false;              // more than one extension exists
  bool truncated = false;             // the bound stopped the enumeration
  Cost cost;
};

struct TheoryInfo {
  std::vector<std::string> files;
  std::size_t defaults = 0;
  std::size_t w_rules = 0;
  std::string hash;  // of the files' contents, in load order
};

// One finding of the designers' static checks (nmr_lint, rules/nmr/lint.pl).
struct LintFinding {
  std::string severity;  // "error", "warning" or "allowed"
  std::string check;     // e.g. "unproducible", "unknown_state"
  std::string file;
  int line = 0;
  std::string label;    // of the rule the finding is about
  std::string message;  // what is wrong, naming the literal
};

// Properties decided over a space of cases (nmr_check, rules/nmr/check.pl).
struct CheckOptions {
  // A property with more cases left after pruning is not decided.
  std::uint64_t max_cases = 2'000'000;
  std::size_t max_counterexamples = 3;  // kept per property
  // The properties must hold in every extension of a case, not only in
  // the priority one.
  bool all_extensions = false;
  // Every case of the space evaluated, without proof, cone or classes:
  // the reference the pruned decision is tested against (small spaces).
  bool brute_force = false;
  // The properties of the file only, without the built-in checks (at most
  // one do_safe, a fallback, consistent observations).
  bool no_builtins = false;
};

struct Counterexample {
  std::vector<Literal> observations;  // W_obs beyond the static facts
  std::vector<Literal> extra;         // what the cycle added, if anything
  std::vector<Literal> offending;     // the literals that show the failure
};

struct PropertyResult {
  std::string label;
  std::string file;  // "builtin" for the built-in checks
  int line = 0;
  // Numbers of cases (floats: the whole space can exceed 2^64): the whole
  // space, that of the property's dependency cone, those of the cone proved
  // without evaluation, and those evaluated.
  double space = 0;
  double cone = 0;
  double pruned = 0;
  std::uint64_t evaluated = 0;
  std::string verdict;  // "holds", "fails" or "undecided"
  std::string why;      // for "undecided"
  std::uint64_t violations = 0;
  std::vector<Counterexample> counterexamples;
};

// What the decision cycle asks of a loaded theory (decision::Deliberator):
// W_obs in, extensions and derivations out. Engine is the one
// implementation; a test wraps it to make one call fail.
class Reasoner {
 public:
  virtual ~Reasoner() = default;
  virtual Expected<void> SetStaticFacts(
      const std::vector<Literal>& literals) = 0;
  virtual Expected<void> SetObservations(
      const std::vector<Literal>& literals) = 0;
  virtual Expected<ExtensionResult> ComputeExtension() = 0;
  virtual Expected<ExtensionResult> ComputeExtensionWith(
      const std::vector<Literal>& extra) = 0;
  virtual Expected<AllExtensionsResult> ComputeAllExtensions(
      std::size_t max_count) = 0;
  virtual Expected<Derivation> Explain(const Literal& literal) = 0;
};

// Owns the process's embedded SWI-Prolog. At most one Engine exists per
// process, and it must be used from the thread that created it.
class Engine final : public Reasoner {
  struct Passkey {};  // only Create can make one

 public:
  static Expected<std::unique_ptr<Engine>> Create(const EngineOptions& options);
  explicit Engine(Passkey);  // use Create
  ~Engine() override;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Reads the rule files, in order, as one theory. On failure the previously
  // loaded theory stays in force.
  Expected<TheoryInfo> LoadTheory(const std::vector<std::string>& files);

  // W_obs is the static facts plus the observations, ground literals.
  //
  // The static facts are the part that stays the same from one decision
  // cycle to the next (a mission's facts). Their closure under the W rules,
  // with the theory's own facts, is computed once and kept until they or
  // the theory change.
  Expected<void> SetStaticFacts(const std::vector<Literal>& literals) override;
  // Replaces the observations. The closure of W_obs is kept, built on that
  // of the static facts, until the observations change.
  Expected<void> SetObservations(const std::vector<Literal>& literals) override;

  // The extension of W_obs. Its literals begin with the closure of the
  // static facts; then come those of the observations, then the rest, each
  // part in derivation order.
  Expected<ExtensionResult> ComputeExtension() override;
  // The extension of W_obs plus `extra`, W_obs unchanged: the closure kept
  // for W_obs is extended with `extra`, not computed again (the check of a
  // plan's first action, a fallback).
  Expected<ExtensionResult> ComputeExtensionWith(
      const std::vector<Literal>& extra) override;
  Expected<AllExtensionsResult> ComputeAllExtensions(
      std::size_t max_count) override;

  // The derivation of a literal of the priority extension under the current
  // observations; an error of kind kInvalidArgument if it is not in it.
  Expected<Derivation> Explain(const Literal& literal) override;

  // The designers' static checks of rule files (rules/nmr/lint.pl), which
  // are read as LoadTheory reads them (with its errors) but not loaded: the
  // theory in force stays. `vocabulary` lists ground terms that say what
  // the skill-layer contract and the planning domain provide
  // (produced(resource,2), state(gps,captured), skill(move_to,2), ...;
  // see lint.pl). Findings come in file and line order.
  Expected<std::vector<LintFinding>> Lint(
      const std::vector<std::string>& files,
      const std::vector<std::string>& vocabulary);

  // Decides the properties of `property_file` for the theory in force,
  // which was loaded from `files`, over the space of cases `space` (ground
  // terms one(Id, Literals), any(Id, Literal), number(Id, Functor,
  // FixedArgs, Size, Min, Max); see check.pl), with the static facts in
  // force. The observations in force are left for the caller to set again.
  Expected<std::vector<PropertyResult>> CheckProperties(
      const std::vector<std::string>& files, const std::string& property_file,
      const std::vector<std::string>& space, const CheckOptions& options);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_REASONING_ENGINE_H_

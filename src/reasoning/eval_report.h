// What nmr_eval prints: the evaluation of a theory as text for a rule
// designer, or as one JSON object (doc/nmr_eval.md).
#ifndef NMR_DELIBERATION_SRC_REASONING_EVAL_REPORT_H_
#define NMR_DELIBERATION_SRC_REASONING_EVAL_REPORT_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {

struct EvalReport {
  TheoryInfo theory;
  std::optional<std::string> observation_file;
  std::vector<Literal> observations;
  std::optional<Conflict> inconsistency;
  // The priority extension first; all of them when `all` is set.
  std::vector<Extension> extensions;
  bool all = false;
  bool multiple = false;
  // False when looking for a second extension failed (a large theory can
  // exhaust the engine's bounds there): `multiple` is then unknown.
  bool multiple_checked = true;
  bool truncated = false;
  std::optional<Literal> why_literal;
  std::optional<Derivation> why;  // set when why_literal was derived
  Cost cost;
};

// The report for people: sections "Extension", "Applied defaults",
// "Blocked defaults (blocked by LITERAL, derived by RULE)", the conflict of
// inconsistent observations, the --why derivation tree, "Cost: ...".
std::string FormatText(const EvalReport& report);

// The report as one JSON object (keys documented in doc/nmr_eval.md).
std::string FormatJson(const EvalReport& report);

// `text` as a JSON string literal, quotes included.
std::string JsonString(std::string_view text);

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_SRC_REASONING_EVAL_REPORT_H_

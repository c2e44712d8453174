// Command line and observation file of nmr_eval, the theory evaluator
// (doc/nmr_eval.md).
#ifndef NMR_DELIBERATION_SRC_REASONING_EVAL_SUPPORT_EVAL_OPTIONS_H_
#define NMR_DELIBERATION_SRC_REASONING_EVAL_SUPPORT_EVAL_OPTIONS_H_

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::reasoning {

// Exit codes of nmr_eval.
enum class EvalExit : int {
  kOk = 0,
  kUsage = 1,         // bad command line
  kLoadError = 2,     // a rule or observation file does not load
  kInconsistent = 3,  // Cl(W_obs) is inconsistent
  kEngineError = 4,   // the engine failed (start, resources, --why)
};

struct EvalOptions {
  bool all = false;                             // --all: every extension
  bool json = false;                            // --json: one JSON object
  bool help = false;                            // --help
  std::optional<std::string> why;               // --why LITERAL
  std::optional<std::string> observation_file;  // --obs FILE
  std::optional<std::string> nmr_dir;           // --nmr-dir DIR
  std::size_t max_extensions = 64;              // --max N (with --all)
  std::vector<std::string> rule_files;          // RULEFILE...
};

// Parses argv[1..]; an error of kind kInvalidArgument names the culprit.
Expected<EvalOptions> ParseEvalArguments(const std::vector<std::string>& args);

std::string EvalUsage(std::string_view program);

// Where the engine's Prolog modules are: --nmr-dir, else rules/nmr in the
// share folder of the package the executable is installed in, else
// `build_default` (the source tree's rules/nmr).
std::string ResolveNmrDir(const EvalOptions& options,
                          const std::string& executable,
                          const std::string& build_default);

// One literal of an observation file and the line it came from.
struct ObservationLine {
  std::string literal;
  int line = 0;
};

// Reads an observation file: one literal per line (`p(a)` or `~p(a)`, an
// optional final `.`), `%` starts a comment outside quotes, blank lines are
// skipped. Errors of kind kSyntax name `file:line`.
Expected<std::vector<ObservationLine>> ParseObservations(
    std::string_view text, const std::string& file_name);
Expected<std::vector<ObservationLine>> ReadObservationFile(
    const std::string& path);

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_SRC_REASONING_EVAL_SUPPORT_EVAL_OPTIONS_H_

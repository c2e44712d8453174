// nmr_replay, the decision replay for rule designers (doc/replay.md): every
// cycle of a trace run again from its recorded W_obs with other rule files,
// and the cycles whose decision differs.
#ifndef NMR_DELIBERATION_SRC_DECISION_REPLAY_H_
#define NMR_DELIBERATION_SRC_DECISION_REPLAY_H_

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/decision/trace_reader.h"

namespace nmr_deliberation::decision {

// Exit codes of nmr_replay.
enum class ReplayExit : int {
  kSame = 0,      // no cycle decides differently
  kDiffers = 1,   // at least one cycle does
  kUsage = 2,     // bad command line
  kBadInput = 3,  // the trace, rule files, domain or planner do not load
  kFailed = 4,    // the engine failed while replaying
};

struct ReplayOptions {
  std::string rules_dir;    // --rules DIR; empty: the recorded or shipped one
  std::string nmr_dir;      // --nmr-dir DIR; empty: the package's rules/nmr
  std::string domain;       // --domain FILE; empty: the recorded or shipped one
  std::string ffplan;       // --ffplan PATH; empty: the built ffplan
  bool keep_plans = false;  // --keep-plans: the recorded plans, no planner
  bool json = false;        // --json: one JSON object
  bool help = false;        // --help
  std::string trace;        // TRACE.jsonl
};

// Parses argv[1..]; kInvalidArgument naming the culprit.
Expected<ReplayOptions> ParseReplayArguments(
    const std::vector<std::string>& args);
std::string ReplayUsage(std::string_view program);

// True for the literals the observation store writes (resource/2, data/2,
// data/4, was/2, skill/2, succeeded/1, failed/1); the rest of a recorded
// W_obs are the mission's facts.
bool IsStoreLiteral(const std::string& literal);

// What is compared: outcome (with the fallback cause), the action sent,
// the safety action (the first do_safe of the cycle's extension) and the
// goals (as a set). Each field is written as text; "" is none.
struct FieldChange {
  std::string field;
  std::string recorded;
  std::string replayed;
};
std::vector<FieldChange> CompareDecisions(const Decision& recorded,
                                          const Decision& replayed);

// The first literal, in derivation order, that one extension has and the
// other has not: of the cycle's extension, else of the action's extension
// (the recorded one against the replayed rules' extension of the same
// W_obs plus the same next_action or decision_failure literal). change is
// "added" (replayed only) or "dropped" (recorded only).
struct LiteralChange {
  std::string literal;
  std::string change;
  // "extension", or "extension with next_action(A)" (or decision_failure)
  std::string extension;
  std::string explanation;  // how the replayed rules derive it, or why not
};

// The literal behind the changed decision, as the replayed rules see it:
// do_safe of the safety action that changed (the new one, else the old
// one), else goal(X) of the first goal that changed; "" when neither did.
std::string DecisiveLiteral(const Decision& recorded, const Decision& replayed);

struct CycleDifference {
  int line = 0;
  std::uint64_t cycle = 0;
  double stamp = 0.0;
  std::vector<FieldChange> changes;
  std::string recorded_reason;
  std::string replayed_reason;
  std::optional<LiteralChange> first_literal;
  std::string decisive_literal;  // DecisiveLiteral; "" for none
  std::string decisive_explanation;
};

// Runs the replay of `options` and prints its report to `out` (errors to
// `err`). `nmr_default`, `rules_default`, `domain_default` and
// `ffplan_default` stand in for options left empty with nothing recorded.
int RunReplay(const ReplayOptions& options, const std::string& nmr_default,
              const std::string& rules_default,
              const std::string& domain_default,
              const std::string& ffplan_default, std::ostream& out,
              std::ostream& err);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_SRC_DECISION_REPLAY_H_

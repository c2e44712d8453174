// Reads the trace file that TraceWriter writes (trace_writer.h): one
// Decision per line, with the settings the cycle ran with when the line
// records them.
#ifndef NMR_DELIBERATION_DECISION_TRACE_READER_H_
#define NMR_DELIBERATION_DECISION_TRACE_READER_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/decision/trace_writer.h"

namespace nmr_deliberation::decision {

struct TraceRecord {
  int line = 0;  // 1-based line of the file
  // Set for a line of "kind": "theory_change" (a reload or rollback in the
  // running node), which holds no decision.
  std::optional<TheoryChange> theory_change;
  Decision decision;
  // Unset for a line written before the trace recorded its settings.
  std::optional<TraceSettings> settings;
};

// One line. A line with "kind": "theory_change" is a TheoryChange (keys
// stamp, event, ok, old_hash, new_hash required); any other "kind" is an
// error. Else a Decision, required keys: cycle, stamp, observations,
// outcome, action, rules_hash; every other key of ToJson is read when present
// (a missing one keeps Decision's default); unknown keys are ignored. Errors
// name "FILE:LINE: ": kSyntax when the line is not a JSON object, kSemantic for
// a missing key or a value of the wrong type ("field goals: expected a
// list of strings").
Expected<TraceRecord> ParseTraceLine(std::string_view text,
                                     const std::string& file, int line);

// Every non-blank line of `path`; kIo when it cannot be read, the first
// line's error otherwise.
Expected<std::vector<TraceRecord>> ReadTrace(const std::string& path);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_TRACE_READER_H_

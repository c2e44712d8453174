// The trace file: one JSON object per line and per cycle, with the keys of
// msg/Decision.msg (the header becomes "stamp", in seconds).
#ifndef NMR_DELIBERATION_DECISION_TRACE_WRITER_H_
#define NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

#include <cstdio>
#include <memory>
#include <string>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/decision.h"

namespace nmr_deliberation::decision {

// One line of JSON, no newline. Keys in Decision.msg's order; blocked
// defaults are objects {label, consequent, blocking_literal, blocking_rule}.
std::string ToJson(const Decision& decision);

class TraceWriter {
 public:
  // Opens `path` for appending; kIo naming it if it cannot.
  static Expected<TraceWriter> Open(const std::string& path);

  // Appends ToJson(decision) and a newline, and flushes.
  Expected<void> Write(const Decision& decision);

  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  TraceWriter(std::string path, std::FILE* file);

  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

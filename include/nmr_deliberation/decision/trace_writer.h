// The trace file: one JSON object per line and per cycle, with the keys of
// msg/Decision.msg (the header becomes "stamp", in seconds).
#ifndef NMR_DELIBERATION_DECISION_TRACE_WRITER_H_
#define NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

#include <cstdint>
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
  // Opens `path` for appending; kIo naming it if it cannot. `max_bytes`
  // bounds the file's size: 0 never rotates.
  static Expected<TraceWriter> Open(const std::string& path,
                                    std::uint64_t max_bytes = 0);

  // Appends ToJson(decision) and a newline, and flushes. When the line
  // would take a non-empty file beyond max_bytes, the file is first
  // renamed to `path`.1 (replacing an older one) and a new `path` begun:
  // the trace never takes more than about twice max_bytes on disk.
  Expected<void> Write(const Decision& decision);

  const std::string& path() const { return path_; }
  // The name the full file is renamed to.
  std::string rotated_path() const { return path_ + ".1"; }

 private:
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  TraceWriter(std::string path, std::FILE* file, std::uint64_t max_bytes,
              std::uint64_t size);
  Expected<void> Rotate();

  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
  std::uint64_t max_bytes_ = 0;
  std::uint64_t size_ = 0;  // bytes in the current file
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

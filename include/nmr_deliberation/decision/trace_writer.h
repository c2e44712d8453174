// The trace file: one JSON object per line and per cycle, with the keys of
// msg/Decision.msg (the header becomes "stamp", in seconds) and, last,
// "settings": the node's configuration that the cycle ran with, so that
// nmr_replay can run it again (doc/replay.md). Lines written before
// "settings" existed lack it; readers must accept that and ignore keys they
// do not know.
#ifndef NMR_DELIBERATION_DECISION_TRACE_WRITER_H_
#define NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/decision.h"

namespace nmr_deliberation::decision {

// The part of the node's configuration a trace line records: what replaying
// the cycle needs besides its W_obs (the rules come from the replay).
struct TraceSettings {
  std::string rules_dir;        // ~rules_dir
  std::string domain;           // ~domain
  std::string mission;          // ~mission
  std::string planner_command;  // ~planner_command, as given
  std::string planner_mode;     // ~planner_mode, resolved
  double planner_timeout_s = 1.0;
  double max_observation_age_s = 3.0;
};

// One line of JSON, no newline. Keys in Decision.msg's order; blocked
// defaults are objects {label, consequent, blocking_literal, blocking_rule};
// with `settings`, a last key "settings": {rules_dir, domain, mission,
// planner_command, planner_mode, planner_timeout_s, max_observation_age_s}.
std::string ToJson(const Decision& decision,
                   const TraceSettings* settings = nullptr);

// A change of the theory in force in a running node (a reload or a
// rollback, accepted or not): its own line in the trace, told apart from
// the Decision records by "kind": "theory_change", so that a trace can be
// read per theory. Decisions after it carry new_hash as rules_hash.
struct TheoryChange {
  double stamp = 0.0;     // the node's clock, seconds
  std::string event;      // "reload", "watch" (a reload on file change),
                          // "rollback"
  bool ok = false;        // the theory in force changed
  std::string old_hash;   // the theory in force before
  std::string new_hash;   // after (old_hash when rejected)
  std::string rules_dir;  // the folder read (empty for a rollback)
  std::vector<std::string> files;
  std::vector<std::string> errors;  // why it was rejected
  std::uint64_t after_cycle = 0;    // the latest cycle before the change
  double load_ms = 0.0;  // wall time the engine took to load it (on the
                         // cycle's thread, between two cycles)
};

// One line of JSON, no newline: "kind", then the fields above in order.
std::string ToJson(const TheoryChange& change);

class TraceWriter {
 public:
  // Opens `path` for appending; kIo naming it if it cannot. Every line
  // records `settings`. `max_bytes` bounds the file's size: 0 never
  // rotates.
  static Expected<TraceWriter> Open(const std::string& path,
                                    TraceSettings settings,
                                    std::uint64_t max_bytes = 0);

  // Appends ToJson(decision, settings) (or of the change) and a newline,
  // and flushes. When the line would take a non-empty file beyond
  // max_bytes, the file is first renamed to `path`.1 (replacing an older
  // one) and a new `path` begun: the trace never takes more than about
  // twice max_bytes on disk.
  Expected<void> Write(const Decision& decision);
  Expected<void> Write(const TheoryChange& change);

  const std::string& path() const { return path_; }
  // The name the full file is renamed to.
  std::string rotated_path() const { return path_ + ".1"; }

 private:
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  TraceWriter(std::string path, TraceSettings settings, std::FILE* file,
              std::uint64_t max_bytes, std::uint64_t size);
  Expected<void> Rotate();
  Expected<void> WriteLine(const std::string& json);

  std::string path_;
  TraceSettings settings_;
  std::unique_ptr<std::FILE, Closer> file_;
  std::uint64_t max_bytes_ = 0;
  std::uint64_t size_ = 0;  // bytes in the current file
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_TRACE_WRITER_H_

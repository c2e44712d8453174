// The theory in force in a running decision node, and the theories that may
// replace it. A rule folder is first frozen into a snapshot (a private copy
// of its .pl files, so that later edits cannot change what was checked),
// then checked out of process by nmr_eval on recent observations, and only
// then loaded into the engine, between two cycles. The theory in force
// before the last change is kept for a rollback.
//
// Snapshot() and Check() touch no engine and may run on any thread; they
// are what keeps a slow or hostile rule folder away from the cycle's
// thread. Install() and Rollback() load into the engine and run on its
// thread (the cycle's).
#ifndef NMR_DELIBERATION_DECISION_LIVE_THEORY_H_
#define NMR_DELIBERATION_DECISION_LIVE_THEORY_H_

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::decision {

// The .pl files of a rule folder as they were at one moment, copied into a
// private folder that is removed when the last copy of the snapshot goes.
struct RuleSnapshot {
  std::string source_dir;                 // the folder they were read from
  std::vector<std::string> source_files;  // the originals, in load order
  std::vector<std::string> files;         // their copies, in the same order
  std::string root;                       // the private folder
  std::shared_ptr<const void> keep;       // owns `root` (removes it)

  // `text` with every copy's path replaced by its original's, so that an
  // error names the file the user edits.
  std::string ToSourceNames(std::string text) const;
};

// What Check() found.
struct TheoryCheck {
  bool ok = false;
  std::string hash;                 // the theory's hash, when it loaded
  std::vector<std::string> errors;  // one "FILE:LINE: ..." or sentence each
  int cases = 0;                    // W_obs sets it was evaluated on
};

struct LiveTheoryOptions {
  std::string nmr_eval;  // the nmr_eval executable
  std::string nmr_dir;   // the engine's own Prolog (nmr_eval --nmr-dir)
  // The nmr_lint executable (empty: no lint), and what it checks the rules
  // against (each may be empty: those checks are not made).
  std::string nmr_lint;
  std::string contract;
  std::string domain;
  // Bound on one nmr_eval run (loading and one extension).
  std::chrono::milliseconds timeout{10000};
};

class LiveTheory {
 public:
  explicit LiveTheory(LiveTheoryOptions options);

  // Copies every .pl file of `dir` (sorted by name, as the node loads a
  // rule folder) into a new snapshot. kIo naming the folder or file that
  // cannot be read, or a folder without .pl file.
  Expected<RuleSnapshot> Snapshot(const std::string& dir) const;

  // Runs nmr_lint on the snapshot (when configured): its errors reject it,
  // its warnings do not. Then runs nmr_eval once per set of W_obs (once with
  // no observation when there is none). Each run is a child process
  // bounded by the timeout. ok when the lint found no error and every
  // nmr_eval run loaded the theory and computed an extension or found the
  // observations inconsistent (which is a property of the observations,
  // not an engine error); otherwise `errors` holds every lint error or
  // load error with the original file names, or the engine's error and the
  // W_obs set it came from.
  TheoryCheck Check(
      const RuleSnapshot& snapshot,
      const std::vector<std::vector<std::string>>& w_obs_sets) const;

  // The theory in force and the one before the latest change; set by
  // Install and Rollback only (the engine's thread).
  const std::optional<RuleSnapshot>& current() const { return current_; }
  const std::optional<RuleSnapshot>& previous() const { return previous_; }
  std::string current_hash() const { return current_hash_; }
  std::string previous_hash() const { return previous_hash_; }

  // Loads `snapshot` into `engine`; on success it is the theory in force
  // and the former one is kept for Rollback. On failure the engine keeps
  // the theory it had (Engine::LoadTheory), and so does this object; the
  // error names the original files.
  Expected<reasoning::TheoryInfo> Install(reasoning::Engine& engine,
                                          RuleSnapshot snapshot);

  // Loads the theory in force before the latest Install back; the one it
  // replaces becomes the previous theory, so a second Rollback undoes the
  // first. kInvalidArgument when there is none.
  Expected<reasoning::TheoryInfo> Rollback(reasoning::Engine& engine);

  // Loads `snapshot` into `engine` without making it the theory in force
  // (a what-if under other rules); Restore loads the theory in force back.
  Expected<reasoning::TheoryInfo> LoadAside(reasoning::Engine& engine,
                                            const RuleSnapshot& snapshot) const;
  Expected<void> Restore(reasoning::Engine& engine) const;

 private:
  LiveTheoryOptions options_;
  std::optional<RuleSnapshot> current_;
  std::optional<RuleSnapshot> previous_;
  std::string current_hash_;
  std::string previous_hash_;
};

// Tells when the .pl files of a folder have changed (Linux inotify): a
// file written and closed, created, removed or renamed. A burst of changes
// (an editor saving several files, a checkout) counts once the folder has
// been quiet for a while.
class FolderWatch {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;

  // kIo naming the folder if it cannot be watched.
  static Expected<FolderWatch> Open(const std::string& dir);
  FolderWatch(FolderWatch&& other) noexcept;
  FolderWatch& operator=(FolderWatch&&) = delete;
  FolderWatch(const FolderWatch&) = delete;
  FolderWatch& operator=(const FolderWatch&) = delete;
  ~FolderWatch();

  // Reads the events waiting, without blocking. True once, when a .pl
  // file changed and no other change followed for `quiet` until `now`.
  bool Poll(TimePoint now, std::chrono::milliseconds quiet);

  const std::string& dir() const { return dir_; }

 private:
  FolderWatch(std::string dir, int fd) : dir_(std::move(dir)), fd_(fd) {}
  std::string dir_;
  int fd_ = -1;
  bool pending_ = false;
  TimePoint last_change_{};
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_LIVE_THEORY_H_

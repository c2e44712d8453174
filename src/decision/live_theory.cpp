#include "nmr_deliberation/decision/live_theory.h"

#include <stdlib.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>
#include <utility>

#include "nmr_deliberation/common/private_dir.h"
#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/planning/planner_client.h"

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;

// nmr_eval's exit codes (doc/nmr_eval.md).
constexpr int kEvalOk = 0;
constexpr int kEvalLoadError = 2;
constexpr int kEvalInconsistent = 3;
// nmr_lint's (doc/rule_designers.md).
constexpr int kLintClean = 0;
constexpr int kLintWarnings = 1;
constexpr int kLintErrors = 2;
constexpr int kLintLoadError = 4;


Expected<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Unexpected(ErrorCode::kIo, path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Unexpected(ErrorCode::kIo, path + ": cannot be read");
  return text.str();
}

Expected<void> WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    return Unexpected(ErrorCode::kIo, "cannot write " + path.string());
  }
  return {};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// The value of "theory_hash" in nmr_eval's JSON report; empty if absent.
std::string TheoryHash(const std::string& json) {
  const std::string key = "\"theory_hash\": \"";
  const std::size_t at = json.find(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size();
  const std::size_t end = json.find('"', begin);
  return end == std::string::npos ? "" : json.substr(begin, end - begin);
}

// nmr_eval and nmr_lint prefix their messages with their name; the errors
// are the user's.
std::string WithoutProgramName(std::string line) {
  for (const std::string prefix : {"nmr_eval: ", "nmr_lint: "}) {
    if (line.compare(0, prefix.size(), prefix) == 0) {
      line.erase(0, prefix.size());
    }
  }
  return line;
}

}  // namespace

std::string RuleSnapshot::ToSourceNames(std::string text) const {
  for (std::size_t i = 0; i < files.size() && i < source_files.size(); ++i) {
    const std::string& copy = files[i];
    for (std::size_t at = text.find(copy); at != std::string::npos;
         at = text.find(copy, at + source_files[i].size())) {
      text.replace(at, copy.size(), source_files[i]);
    }
  }
  return text;
}

LiveTheory::LiveTheory(LiveTheoryOptions options)
    : options_(std::move(options)) {}

Expected<RuleSnapshot> LiveTheory::Snapshot(const std::string& dir) const {
  Expected<std::vector<std::string>> sources = RuleFiles(dir);
  if (!sources) return Unexpected(sources.error());
  if (sources->empty()) {
    return Unexpected(ErrorCode::kIo, dir + ": no .pl file in the folder");
  }
  // Removed with what it holds when the last copy of the snapshot goes.
  Expected<PrivateDir> made = PrivateDir::Create("nmr_rules");
  if (!made) return Unexpected(made.error());
  const auto folder =
      std::make_shared<const PrivateDir>(std::move(made).value());
  const fs::path rules = folder->path() / "rules";
  std::error_code error;
  fs::create_directory(rules, error);
  if (error) {
    return Unexpected(ErrorCode::kIo, "cannot make " + rules.string());
  }
  RuleSnapshot snapshot;
  snapshot.source_dir = dir;
  snapshot.root = folder->path().string();
  snapshot.keep = folder;
  for (const std::string& source : *sources) {
    Expected<std::string> text = ReadFile(source);
    if (!text) return Unexpected(text.error());
    const fs::path copy = rules / fs::path(source).filename();
    if (Expected<void> written = WriteFile(copy, *text); !written) {
      return Unexpected(written.error());
    }
    snapshot.source_files.push_back(source);
    snapshot.files.push_back(copy.string());
  }
  return snapshot;
}

TheoryCheck LiveTheory::Check(
    const RuleSnapshot& snapshot,
    const std::vector<std::vector<std::string>>& w_obs_sets) const {
  TheoryCheck check;
  const fs::path folder = fs::path(snapshot.root) / "check";
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) {
    check.errors.push_back("cannot make " + folder.string());
    return check;
  }
  if (!options_.nmr_lint.empty()) {
    std::vector<std::string> argv = {options_.nmr_lint, "--nmr-dir",
                                     options_.nmr_dir};
    if (!options_.contract.empty()) {
      argv.insert(argv.end(), {"--contract", options_.contract});
    }
    if (!options_.domain.empty()) {
      argv.insert(argv.end(), {"--domain", options_.domain});
    }
    argv.insert(argv.end(), snapshot.files.begin(), snapshot.files.end());
    Expected<planning::ProgramOutput> run =
        planning::RunProgram(argv, folder, options_.timeout, "linter");
    if (!run) {
      check.errors.push_back("nmr_lint: " +
                             snapshot.ToSourceNames(run.error().message));
      return check;
    }
    if (run->exit_status != kLintClean && run->exit_status != kLintWarnings) {
      // The errors only: warnings do not reject a theory.
      const std::string& report =
          run->exit_status == kLintErrors ? run->out : run->err;
      for (const std::string& line : Lines(report)) {
        if (run->exit_status == kLintErrors &&
            line.find(": error: ") == std::string::npos) {
          continue;
        }
        check.errors.push_back(
            snapshot.ToSourceNames(WithoutProgramName(line)));
      }
      if (check.errors.empty() || (run->exit_status != kLintErrors &&
                                   run->exit_status != kLintLoadError)) {
        check.errors.push_back("nmr_lint exit status " +
                               std::to_string(run->exit_status));
      }
      return check;
    }
  }
  // No recorded W_obs yet: the theory must at least load.
  const std::size_t runs = w_obs_sets.empty() ? 1 : w_obs_sets.size();
  for (std::size_t i = 0; i < runs; ++i) {
    std::vector<std::string> argv = {options_.nmr_eval, "--json", "--nmr-dir",
                                     options_.nmr_dir};
    std::string obs_name;
    if (!w_obs_sets.empty()) {
      obs_name = "w_obs_" + std::to_string(i) + ".obs";
      std::string text;
      for (const std::string& literal : w_obs_sets[i]) text += literal + "\n";
      if (Expected<void> written = WriteFile(folder / obs_name, text);
          !written) {
        check.errors.push_back(written.error().message);
        return check;
      }
      argv.push_back("--obs");
      argv.push_back((folder / obs_name).string());
    }
    argv.insert(argv.end(), snapshot.files.begin(), snapshot.files.end());
    const std::string which = w_obs_sets.empty()
                                  ? std::string("loading the theory")
                                  : "the W_obs of recorded cycle " +
                                        std::to_string(i + 1) + " of " +
                                        std::to_string(w_obs_sets.size());
    Expected<planning::ProgramOutput> run =
        planning::RunProgram(argv, folder, options_.timeout, "validator");
    if (!run) {
      check.errors.push_back(which + ": " +
                             snapshot.ToSourceNames(run.error().message));
      return check;
    }
    if (run->exit_status == kEvalLoadError) {
      for (const std::string& line : Lines(run->err)) {
        check.errors.push_back(
            snapshot.ToSourceNames(WithoutProgramName(line)));
      }
      if (check.errors.empty()) {
        check.errors.push_back("the theory does not load (no message)");
      }
      return check;
    }
    if (run->exit_status != kEvalOk && run->exit_status != kEvalInconsistent) {
      std::string message = "nmr_eval exit status " +
                            std::to_string(run->exit_status) + " on " + which;
      for (const std::string& line : Lines(run->err)) {
        message += "; " + snapshot.ToSourceNames(WithoutProgramName(line));
      }
      check.errors.push_back(message);
      return check;
    }
    check.hash = TheoryHash(run->out);
    ++check.cases;
  }
  check.ok = true;
  return check;
}

Expected<reasoning::TheoryInfo> LiveTheory::LoadAside(
    reasoning::Engine& engine, const RuleSnapshot& snapshot) const {
  Expected<reasoning::TheoryInfo> info = engine.LoadTheory(snapshot.files);
  if (!info) {
    return Unexpected(info.error().code,
                      snapshot.ToSourceNames(info.error().message));
  }
  info->files = snapshot.source_files;
  return info;
}

Expected<void> LiveTheory::Restore(reasoning::Engine& engine) const {
  if (!current_) {
    return Unexpected(ErrorCode::kInvalidArgument, "no theory is in force");
  }
  Expected<reasoning::TheoryInfo> info = LoadAside(engine, *current_);
  if (!info) return Unexpected(info.error());
  return {};
}

Expected<reasoning::TheoryInfo> LiveTheory::Install(reasoning::Engine& engine,
                                                    RuleSnapshot snapshot) {
  Expected<reasoning::TheoryInfo> info = LoadAside(engine, snapshot);
  if (!info) return info;
  previous_ = std::move(current_);
  previous_hash_ = std::exchange(current_hash_, info->hash);
  current_ = std::move(snapshot);
  return info;
}

Expected<reasoning::TheoryInfo> LiveTheory::Rollback(
    reasoning::Engine& engine) {
  if (!previous_) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "no earlier theory to return to: no reload has "
                      "succeeded since the node started");
  }
  RuleSnapshot back = *previous_;
  return Install(engine, std::move(back));
}

Expected<FolderWatch> FolderWatch::Open(const std::string& dir) {
  const int fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) {
    return Unexpected(ErrorCode::kIo,
                      dir + ": cannot watch: " + std::strerror(errno));
  }
  const uint32_t mask = IN_CLOSE_WRITE | IN_CREATE | IN_DELETE | IN_MOVED_FROM |
                        IN_MOVED_TO | IN_ONLYDIR;
  if (::inotify_add_watch(fd, dir.c_str(), mask) < 0) {
    const int error = errno;
    ::close(fd);
    return Unexpected(ErrorCode::kIo,
                      dir + ": cannot watch: " + std::strerror(error));
  }
  return FolderWatch(dir, fd);
}

FolderWatch::FolderWatch(FolderWatch&& other) noexcept
    : dir_(std::move(other.dir_)),
      fd_(std::exchange(other.fd_, -1)),
      pending_(other.pending_),
      last_change_(other.last_change_) {}

FolderWatch::~FolderWatch() {
  if (fd_ >= 0) ::close(fd_);
}

bool FolderWatch::Poll(TimePoint now, std::chrono::milliseconds quiet) {
  alignas(inotify_event) std::array<char, 4096> buffer;
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n <= 0) break;  // EAGAIN: nothing more waiting
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(&buffer[at]);
      const std::string name = event->len > 0 ? event->name : "";
      if (name.size() > 3 && name.compare(name.size() - 3, 3, ".pl") == 0) {
        pending_ = true;
        last_change_ = now;
      }
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
  if (pending_ && now - last_change_ >= quiet) {
    pending_ = false;
    return true;
  }
  return false;
}

}  // namespace nmr_deliberation::decision

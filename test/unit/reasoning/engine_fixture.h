// What the engine test binaries share: one Engine per process (SWI-Prolog
// is initialised once), rule files written from inline text into a private
// temporary folder, and comparisons of literal sets.
#ifndef NMR_DELIBERATION_TEST_UNIT_REASONING_ENGINE_FIXTURE_H_
#define NMR_DELIBERATION_TEST_UNIT_REASONING_ENGINE_FIXTURE_H_

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning::testing {

inline EngineOptions DefaultTestEngineOptions() {
  EngineOptions options;
  options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
  return options;
}

// The process's engine, created on first use with `options` (later calls
// ignore their argument). A failure to create it aborts the test binary.
inline Engine& SharedEngine(
    const EngineOptions& options = DefaultTestEngineOptions()) {
  static std::unique_ptr<Engine> engine = [&options] {
    Expected<std::unique_ptr<Engine>> created = Engine::Create(options);
    if (!created) {
      std::fprintf(stderr, "cannot create the engine: %s\n",
                   ToString(created.error()).c_str());
      std::abort();
    }
    return std::move(created).value();
  }();
  return *engine;
}

// A private folder for the rule files of this process, removed at exit.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "nmr_reasoning_test.XXXXXX")
            .string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& ScratchPath() {
  static ScratchFolder folder;
  return folder.path();
}

// Writes `text` to a file `name` of the scratch folder; returns its path.
inline std::string WriteRuleFile(const std::string& name,
                                 const std::string& text) {
  const std::filesystem::path path = ScratchPath() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

inline std::string TheoryPath(const std::string& relative) {
  return std::string(NMR_SOURCE_DIR "/test/data/theories/") + relative;
}

inline std::set<std::string> AsSet(const std::vector<std::string>& items) {
  return std::set<std::string>(items.begin(), items.end());
}

inline std::vector<std::string> AppliedLabels(const Extension& e) {
  std::vector<std::string> labels;
  for (const AppliedDefault& d : e.applied) labels.push_back(d.label);
  return labels;
}

inline std::string Describe(const Extension& e) {
  std::string text = "literals:";
  for (const Literal& l : e.literals) text += " " + l;
  text += "\napplied:";
  for (const AppliedDefault& d : e.applied) {
    text += " " + d.label + "=" + d.consequent;
  }
  text += "\nblocked:";
  for (const BlockedDefault& d : e.blocked) {
    text += " " + d.label + "=" + d.consequent + " by " + d.blocking_literal +
            " from " + d.blocking_rule;
  }
  return text + "\n";
}

}  // namespace nmr_deliberation::reasoning::testing

#endif  // NMR_DELIBERATION_TEST_UNIT_REASONING_ENGINE_FIXTURE_H_

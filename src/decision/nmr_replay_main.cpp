// nmr_replay: runs the cycles of a decision trace again with other rule
// files and prints the decisions that change (doc/replay.md).
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "eval_options.h"
#include "nmr_deliberation/decision/options.h"
#include "replay.h"

// An exception that escapes (out of memory, say) is reported, not left to
// std::terminate.
int main(int argc, char** argv) try {
  namespace decision = nmr_deliberation::decision;
  using decision::ReplayExit;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const auto options = decision::ParseReplayArguments(args);
  if (!options) {
    std::cerr << "nmr_replay: " << options.error().message << "\n"
              << decision::ReplayUsage("nmr_replay");
    return static_cast<int>(ReplayExit::kUsage);
  }
  if (options->help) {
    std::cout << decision::ReplayUsage("nmr_replay");
    return static_cast<int>(ReplayExit::kSame);
  }
  // The package's folder: the installed share folder or the source tree,
  // as nmr_eval finds the engine's modules (its rules/nmr).
  const std::filesystem::path package =
      std::filesystem::path(nmr_deliberation::reasoning::ResolveNmrDir(
                                {}, "/proc/self/exe", NMR_DEFAULT_NMR_DIR))
          .parent_path()
          .parent_path();
  // The ffplan installed or built next to this executable, as the node
  // finds it.
  const std::string ffplan =
      decision::PackageExecutable("ffplan", NMR_DEFAULT_FFPLAN);
  return decision::RunReplay(*options, (package / "rules" / "nmr").string(),
                             (package / "rules" / "auv").string(),
                             (package / "pddl" / "auv_domain.pddl").string(),
                             ffplan, std::cout, std::cerr);
} catch (const std::exception& e) {
  std::cerr << "nmr_replay: internal error: " << e.what() << "\n";
  return static_cast<int>(nmr_deliberation::decision::ReplayExit::kFailed);
}

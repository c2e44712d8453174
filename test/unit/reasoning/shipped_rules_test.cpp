// Every rule file shipped in rules/ loads cleanly: each folder's .pl files
// together, in sorted order (rules/nmr, the engine's own code, excepted),
// and so does every valid theory of test/data/theories/. New files are
// covered without editing this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

namespace fs = std::filesystem;
using testing::SharedEngine;

// The .pl files under `root`, grouped by folder and sorted, skipping the
// folders in `excluded` and everything below them.
std::map<std::string, std::vector<std::string>> RuleFolders(
    const fs::path& root, const std::vector<fs::path>& excluded) {
  std::map<std::string, std::vector<std::string>> folders;
  for (auto it = fs::recursive_directory_iterator(root);
       it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && std::find(excluded.begin(), excluded.end(),
                                        it->path()) != excluded.end()) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".pl") {
      folders[it->path().parent_path().string()].push_back(it->path().string());
    }
  }
  for (auto& [folder, files] : folders) std::sort(files.begin(), files.end());
  return folders;
}

void ExpectLoadsAndEvaluates(const std::string& folder,
                             const std::vector<std::string>& files) {
  Engine& engine = SharedEngine();
  const auto loaded = engine.LoadTheory(files);
  ASSERT_TRUE(loaded.ok()) << folder << ": " << loaded.error().message;
  EXPECT_EQ(loaded->files.size(), files.size());
  EXPECT_GT(loaded->defaults + loaded->w_rules, 0u) << folder;
  ASSERT_TRUE(engine.SetObservations({}).ok());
  const auto result = engine.ComputeExtension();
  EXPECT_TRUE(result.ok()) << folder << ": " << result.error().message;
}

TEST(ShippedRulesTest, EveryRuleFolderLoads) {
  const fs::path root = NMR_SOURCE_DIR "/rules";
  const auto folders = RuleFolders(root, {root / "nmr"});
  ASSERT_FALSE(folders.empty()) << "no rule file found under " << root;
  for (const auto& [folder, files] : folders) {
    SCOPED_TRACE(folder);
    ExpectLoadsAndEvaluates(folder, files);
  }
}

TEST(ShippedRulesTest, EveryTestTheoryLoads) {
  const fs::path root = NMR_SOURCE_DIR "/test/data/theories";
  const auto folders = RuleFolders(root, {root / "malformed"});
  ASSERT_FALSE(folders.empty());
  std::size_t files_seen = 0;
  for (const auto& [folder, files] : folders) {
    // The theories at the top are one example each; a subfolder is one
    // theory in several files.
    if (fs::path(folder) == root) {
      for (const std::string& file : files) {
        SCOPED_TRACE(file);
        ExpectLoadsAndEvaluates(file, {file});
      }
    } else {
      SCOPED_TRACE(folder);
      ExpectLoadsAndEvaluates(folder, files);
    }
    files_seen += files.size();
  }
  EXPECT_GE(files_seen, 5u);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

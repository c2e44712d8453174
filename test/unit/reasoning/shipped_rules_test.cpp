// Every rule file shipped in rules/ loads and behaves: each folder's .pl
// files together, in sorted order (rules/nmr, the engine's own code,
// excepted), and so does every valid theory of test/data/theories/. The
// extension of the empty W_obs is a consistent one in which every applied
// default's consequent holds and every blocked default's blocking literal
// holds and its consequent does not; a shipped theory (not a properties/
// folder of nmr_check), which the decision node loads, has a fallback
// do_safe for every decision_failure cause the node reports. New files are
// covered without editing this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine_fixture.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/reasoning/derivation_text.h"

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

Literal ComplementOf(const Literal& literal) {
  return literal.rfind('~', 0) == 0 ? literal.substr(1) : "~" + literal;
}

// Loads `files` as one theory and checks its extension of the empty W_obs.
void ExpectLoadsAndBehaves(const std::string& folder,
                           const std::vector<std::string>& files) {
  Engine& engine = SharedEngine();
  const auto loaded = engine.LoadTheory(files);
  ASSERT_TRUE(loaded.ok()) << folder << ": " << loaded.error().message;
  EXPECT_EQ(loaded->files.size(), files.size());
  EXPECT_GT(loaded->defaults + loaded->w_rules, 0u) << folder;
  ASSERT_TRUE(engine.SetObservations({}).ok());
  const auto result = engine.ComputeExtension();
  ASSERT_TRUE(result.ok()) << folder << ": " << result.error().message;
  ASSERT_FALSE(result->inconsistency.has_value())
      << folder << ": " << FormatDerivation(result->inconsistency->positive)
      << FormatDerivation(result->inconsistency->negative);
  const Extension& extension = result->extension;
  for (const Literal& literal : extension.literals) {
    EXPECT_FALSE(extension.Contains(ComplementOf(literal)))
        << folder << ": " << literal << " and its complement";
  }
  for (const AppliedDefault& applied : extension.applied) {
    EXPECT_TRUE(extension.Contains(applied.consequent))
        << folder << ": " << applied.label << " applied, " << applied.consequent
        << " not in the extension";
  }
  for (const BlockedDefault& blocked : extension.blocked) {
    EXPECT_TRUE(extension.Contains(blocked.blocking_literal))
        << folder << ": " << blocked.label << " blocked by "
        << blocked.blocking_literal << ", which is not in the extension";
    EXPECT_FALSE(extension.Contains(blocked.consequent))
        << folder << ": " << blocked.label << " blocked, yet "
        << blocked.consequent << " holds";
  }
}

// With decision_failure(Cause) for each cause the node reports, the first
// extension has a do_safe: the fallback the node sends.
void ExpectFallbackForEveryCause(const std::string& folder) {
  Engine& engine = SharedEngine();
  for (decision::FailureCause cause :
       {decision::FailureCause::kPlannerFailed,
        decision::FailureCause::kPlannerTimeout,
        decision::FailureCause::kUnsolvable,
        decision::FailureCause::kInconsistentObservations,
        decision::FailureCause::kNoVerifiedAction,
        decision::FailureCause::kSkillLayerSilent,
        decision::FailureCause::kNoSkillStatus}) {
    const std::string failure =
        std::string("decision_failure(") + FailureCauseName(cause) + ")";
    ASSERT_TRUE(engine.SetObservations({failure}).ok());
    const auto result = engine.ComputeExtensionWith({});
    ASSERT_TRUE(result.ok()) << folder << ": " << result.error().message;
    EXPECT_FALSE(result->extension.SafeActions().empty())
        << folder << ": no do_safe with " << failure;
  }
  ASSERT_TRUE(engine.SetObservations({}).ok());
}

TEST(ShippedRulesTest, EveryRuleFolderLoadsAndBehaves) {
  const fs::path root = NMR_SOURCE_DIR "/rules";
  const auto folders = RuleFolders(root, {root / "nmr"});
  ASSERT_FALSE(folders.empty()) << "no rule file found under " << root;
  for (const auto& [folder, files] : folders) {
    SCOPED_TRACE(folder);
    ExpectLoadsAndBehaves(folder, files);
    // A properties/ folder holds nmr_check's property files, no theory.
    if (fs::path(folder).filename() != "properties") {
      ExpectFallbackForEveryCause(folder);
    }
  }
}

TEST(ShippedRulesTest, EveryTestTheoryLoadsAndBehaves) {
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
        ExpectLoadsAndBehaves(file, {file});
      }
    } else {
      SCOPED_TRACE(folder);
      ExpectLoadsAndBehaves(folder, files);
    }
    files_seen += files.size();
  }
  EXPECT_GE(files_seen, 5u);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

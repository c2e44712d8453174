// The cycle as CreateDeliberation builds it from the node's options: the
// package's defaults give the node's cycle; a part that does not load is
// named by its parameter. (One engine at a time: each test builds its own.)
#include "nmr_deliberation/decision/deliberation.h"

#include <gtest/gtest.h>

#include <string>

#include "nmr_deliberation/decision/options.h"
#include "nmr_deliberation/decision/session_planner.h"

namespace nmr_deliberation::decision {
namespace {

Options PackageOptions() {
  Options options = DefaultOptions(NMR_SOURCE_DIR);
  options.planner_argv = SplitCommand(options.planner_command, NMR_FFPLAN);
  auto mode = ResolvePlannerMode("process", options.planner_argv, NMR_FFPLAN);
  EXPECT_TRUE(mode.ok()) << mode.error().message;
  options.planner_mode = mode.ok() ? *mode : PlannerMode::kProcess;
  return options;
}

std::string ErrorOf(const Options& options) {
  auto built = CreateDeliberation(options, {});
  return built.ok() ? "" : built.error().message;
}

TEST(DeliberationTest, ThePackageDefaultsBuildTheNodesCycle) {
  auto built = CreateDeliberation(PackageOptions(), {});
  ASSERT_TRUE(built.ok()) << built.error().message;
  Deliberation& d = **built;
  ASSERT_NE(d.deliberator, nullptr);
  EXPECT_EQ(d.deliberator->mission().name, "two_transects");
  // The theory in force is the live theory's private copy.
  EXPECT_FALSE(d.theory.hash.empty());
  EXPECT_EQ(d.live->current_hash(), d.theory.hash);
  EXPECT_EQ(d.deliberator->rules_hash(), d.theory.hash);
  EXPECT_FALSE(d.trace.has_value());
  // The contract's resources only.
  EXPECT_EQ(d.deliberator->observations().UpdateResource("sonar", "on", 1.0),
            ResourceUse::kUnknownName);
  EXPECT_EQ(
      d.deliberator->observations().UpdateResource("gps", "captured", 1.0),
      ResourceUse::kStored);
  // It decides: nothing but one resource is known, the rules speak.
  const Decision decision = d.deliberator->Cycle(1.5);
  EXPECT_EQ(decision.cycle, 1u);
  EXPECT_EQ(decision.rules_hash, d.theory.hash);
  EXPECT_FALSE(decision.reason.empty());
}

TEST(DeliberationTest, APartThatDoesNotLoadIsNamedByItsParameter) {
  Options options = PackageOptions();
  options.mission = "/nonexistent/m.yaml";
  EXPECT_EQ(ErrorOf(options),
            "~mission: /nonexistent/m.yaml: cannot open file");

  options = PackageOptions();
  options.rules_dir = "/nonexistent";
  EXPECT_EQ(ErrorOf(options).rfind("~rules_dir: /nonexistent", 0), 0u)
      << ErrorOf(options);

  options = PackageOptions();
  options.domain = "/nonexistent/d.pddl";
  EXPECT_EQ(ErrorOf(options).rfind("~domain: ", 0), 0u) << ErrorOf(options);

  options = PackageOptions();
  options.contract = "/nonexistent/c.yaml";
  EXPECT_EQ(ErrorOf(options).rfind("~contract: ", 0), 0u) << ErrorOf(options);

  options = PackageOptions();
  options.nmr_dir = "/nonexistent";
  EXPECT_EQ(ErrorOf(options).rfind("~nmr_dir: the reasoning engine does not "
                                   "start",
                                   0),
            0u)
      << ErrorOf(options);
}

}  // namespace
}  // namespace nmr_deliberation::decision

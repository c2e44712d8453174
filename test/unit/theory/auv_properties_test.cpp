// Properties of the AUV theory over many observation cases drawn at random
// (fixed seed): whatever the skill layer reports (one state per resource,
// any of them stale), Cl(W_obs) is consistent and the extension orders at
// most one action; with decision_failure(Cause) exactly one; and a planned
// step checked by verification always yields exactly one action.
#include <gtest/gtest.h>

#include <algorithm>

#include <random>
#include <string>
#include <vector>

#include "auv_fixture.h"

namespace nmr_deliberation::theory_testing {
namespace {

struct ResourceStates {
  const char* name;
  std::vector<const char*> states;
};

// doc/skill_layer_contract.md.
const std::vector<ResourceStates> kResources = {
    {"gps", {"captured", "not_captured"}},
    {"usbl", {"captured", "not_captured"}},
    {"localization", {"precise", "imprecise"}},
    {"camera", {"off", "on", "failure"}},
    {"vertical_mode", {"surface", "diving", "underwater", "surfacing"}},
    {"motors", {"idle", "running", "failure"}},
    {"temperature_sensor", {"ok", "failure"}},
    {"pressure_sensor", {"ok", "failure"}},
    {"leak_sensor", {"ok", "failure"}},
    {"water_ingress", {"dry", "detected"}},
    {"place",
     {"home", "boat", "t1_start", "t1_end", "t2_start", "t2_end",
      "in_transit"}},
};

const std::vector<const char*> kSkills = {"move_to(home,t1_start)",
                                          "move_to(t1_end,t2_start)",
                                          "move_to(t2_end,home)",
                                          "dive",
                                          "surface",
                                          "camera_on",
                                          "camera_off",
                                          "do_transect(t1_start,t1_end)",
                                          "do_transect(t2_start,t2_end)",
                                          "go_home",
                                          "go_boat",
                                          "shut_down",
                                          "hold"};
// The steps a plan can start with: shut_down and hold achieve no goal of
// the domain, so the planner never puts them in a plan.
const std::vector<const char*> kPlannable(kSkills.begin(), kSkills.end() - 2);
const std::vector<const char*> kStatuses = {"running", "success", "failure",
                                            "interrupted"};
const std::vector<const char*> kCauses = {
    "planner_failed",     "planner_timeout",    "unsolvable",
    "no_verified_action", "skill_layer_silent", "inconsistent_observations",
    "no_skill_status"};

class RandomCases {
 public:
  // With probability `nominal`, a resource takes its first state (the
  // nominal one) rather than any.
  explicit RandomCases(unsigned seed, double nominal = 0.0)
      : rng_(seed), nominal_(nominal) {}

  std::vector<std::string> Next() {
    std::vector<std::string> literals;
    for (const auto& resource : kResources) {
      if (Chance(0.1)) continue;  // stale
      const char* state =
          Chance(nominal_) ? resource.states.front() : Pick(resource.states);
      literals.push_back(std::string("resource(") + resource.name + "," +
                         state + ")");
      if (Chance(0.5)) {
        literals.push_back(std::string("was(") + resource.name + "," +
                           Pick(resource.states) + ")");
      }
    }
    if (!Chance(0.1)) {
      const double levels[] = {0, 3, 5, 8, 12, 15, 20, 40, 100};
      literals.push_back("data(battery," + std::to_string(levels[Below(9)]) +
                         ")");
    }
    if (Chance(0.8)) {
      literals.push_back(std::string("skill(") + Pick(kSkills) + "," +
                         Pick(kStatuses) + ")");
    }
    for (int i = 0; i < 3; ++i) {
      if (Chance(0.3)) {
        literals.push_back(std::string("succeeded(") + Pick(kSkills) + ")");
      }
      if (Chance(0.2)) {
        literals.push_back(std::string("failed(") + Pick(kSkills) + ")");
      }
    }
    const auto facts = TwoTransects().Facts();
    literals.insert(literals.end(), facts.begin(), facts.end());
    return literals;
  }

  template <typename T>
  const T& Pick(const std::vector<T>& items) {
    return items[Below(items.size())];
  }

 private:
  bool Chance(double p) {
    return std::uniform_real_distribution<>(0, 1)(rng_) < p;
  }
  std::size_t Below(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  std::mt19937 rng_;
  double nominal_;
};

constexpr int kCases = 250;

TEST(AuvProperties, ConsistentWithAtMostOneOrder) {
  RandomCases cases(20210331);
  for (int i = 0; i < kCases; ++i) {
    const auto literals = cases.Next();
    const auto e = ExtensionOf(literals);
    EXPECT_LE(e.SafeActions().size(), 1u)
        << Joined(e.SafeActions()) << "\n for " << Joined(literals);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(AuvProperties, EveryDecisionFailureYieldsExactlyOneAction) {
  RandomCases cases(7);
  for (int i = 0; i < kCases; ++i) {
    auto literals = cases.Next();
    literals.push_back(std::string("decision_failure(") + cases.Pick(kCauses) +
                       ")");
    const auto e = ExtensionOf(literals);
    EXPECT_EQ(e.SafeActions().size(), 1u)
        << Joined(e.SafeActions()) << "\n for " << Joined(literals);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(AuvProperties, VerificationYieldsExactlyOneAction) {
  // The cycle verifies a step only when the first extension orders nothing
  // and has a goal left.
  RandomCases cases(42, 0.7);
  int verified = 0;
  for (int i = 0; i < 2 * kCases && verified < kCases; ++i) {
    auto literals = cases.Next();
    const auto first = ExtensionOf(literals);
    if (!first.SafeActions().empty() || first.Goals().empty()) continue;
    ++verified;
    const std::string step = cases.Pick(kPlannable);
    // A step that failed before is not verified (v_failed): at most another
    // order (an abort, a move before a dive), else the cycle falls back.
    const bool failed_before =
        std::find(literals.begin(), literals.end(), "failed(" + step + ")") !=
        literals.end();
    literals.push_back("next_action(" + step + ")");
    const auto e = ExtensionOf(literals);
    const auto safe = e.SafeActions();
    if (failed_before) {
      EXPECT_LE(safe.size(), 1u)
          << Joined(safe) << "\n for " << Joined(literals);
      EXPECT_EQ(std::find(safe.begin(), safe.end(), step), safe.end())
          << Joined(safe) << "\n for " << Joined(literals);
    } else {
      EXPECT_EQ(safe.size(), 1u)
          << Joined(safe) << "\n for " << Joined(literals);
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GE(verified, kCases / 4);
}

}  // namespace
}  // namespace nmr_deliberation::theory_testing

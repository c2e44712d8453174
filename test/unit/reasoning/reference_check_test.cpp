// The engine against the brute-force reference (brute_force.h): for random
// small propositional theories, the set of extensions, the priority
// extension and the inconsistency report must be those the definition of
// DESIGN.md gives. Seeded, so every run checks the same theories.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "brute_force.h"
#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

namespace ref = reference;
using testing::SharedEngine;
using Set = std::set<std::string>;

constexpr int kTheories = 2500;
constexpr unsigned kSeed = 20261214;

std::string Show(const std::set<Set>& sets) {
  std::string text;
  for (const Set& set : sets) {
    text += "  {";
    bool first = true;
    for (const std::string& literal : set) {
      text += (first ? "" : ", ") + literal;
      first = false;
    }
    text += "}\n";
  }
  return text.empty() ? "  (none)\n" : text;
}

Set ToSet(ref::LiteralSet set) {
  const std::vector<std::string> names = ref::LiteralNames(set);
  return Set(names.begin(), names.end());
}

TEST(ReferenceCheckTest, EngineExtensionsEqualTheBruteForceOnes) {
  Engine& engine = SharedEngine();
  std::mt19937 random(kSeed);
  int checked = 0;
  int inconsistent = 0;
  int multiple = 0;
  int mismatches = 0;
  for (int i = 0; i < kTheories && mismatches < 5; ++i) {
    const ref::Theory theory = ref::RandomTheory(random);
    const std::string text = ref::RuleFileText(theory);
    std::ostringstream context;
    context << "theory #" << i << " (seed " << kSeed << ")\n"
            << text << "W_obs:";
    for (const std::string& o : ref::ObservationLiterals(theory)) {
      context << " " << o;
    }
    context << "\n";
    const std::string path =
        testing::WriteRuleFile("random_" + std::to_string(i) + ".pl", text);
    const auto loaded = engine.LoadTheory({path});
    ASSERT_TRUE(loaded.ok()) << context.str() << loaded.error().message;
    EXPECT_EQ(loaded->defaults, theory.defaults.size()) << context.str();
    EXPECT_EQ(loaded->w_rules, theory.rules.size()) << context.str();
    ASSERT_TRUE(engine.SetObservations(ref::ObservationLiterals(theory)).ok())
        << context.str();

    const std::set<ref::LiteralSet> expected_sets = ref::AllExtensions(theory);
    const bool base_consistent =
        ref::Consistent(ref::Closure(theory, ref::ObservationSet(theory)));
    const auto priority = engine.ComputeExtension();
    ASSERT_TRUE(priority.ok()) << context.str() << priority.error().message;
    const auto all = engine.ComputeAllExtensions(2000);
    ASSERT_TRUE(all.ok()) << context.str() << all.error().message;
    ++checked;

    if (!base_consistent) {
      ++inconsistent;
      const bool ok = priority->inconsistency.has_value() &&
                      all->inconsistency.has_value() && all->extensions.empty();
      EXPECT_TRUE(ok) << context.str()
                      << "Cl(W_obs) is inconsistent, the engine says not";
      if (!ok) ++mismatches;
      continue;
    }
    std::set<Set> expected;
    for (ref::LiteralSet e : expected_sets) expected.insert(ToSet(e));
    std::set<Set> actual;
    for (const Extension& e : all->extensions) {
      actual.insert(testing::AsSet(e.literals));
    }
    const Set expected_priority = ToSet(ref::PriorityExtension(theory));
    const Set actual_priority = testing::AsSet(priority->extension.literals);
    bool ok =
        !priority->inconsistency && !all->inconsistency && !all->truncated &&
        actual == expected && all->extensions.size() == expected.size() &&
        all->multiple == (expected.size() > 1) &&
        actual_priority == expected_priority && !all->extensions.empty() &&
        testing::AsSet(all->extensions.front().literals) == expected_priority;
    EXPECT_TRUE(ok) << context.str() << "expected extensions:\n"
                    << Show(expected) << "engine's extensions ("
                    << all->extensions.size() << ", multiple " << all->multiple
                    << "):\n"
                    << Show(actual) << "expected priority extension:\n"
                    << Show({expected_priority})
                    << "engine's priority extension:\n"
                    << Show({actual_priority});
    if (!ok) ++mismatches;
    if (expected.size() > 1) ++multiple;
  }
  EXPECT_EQ(mismatches, 0);
  if (mismatches == 0) {
    EXPECT_EQ(checked, kTheories);
  }
  // The random theories exercise both interesting cases.
  EXPECT_GT(inconsistent, kTheories / 20);
  EXPECT_GT(multiple, kTheories / 20);
  std::printf(
      "checked %d theories: %d with inconsistent W_obs, %d with "
      "several extensions\n",
      checked, inconsistent, multiple);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

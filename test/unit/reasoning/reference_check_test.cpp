// The engine against the brute-force reference (brute_force.h): for random
// small propositional theories, the set of extensions, the priority
// extension and the inconsistency report must be those the definition of
// doc/rule_language.md gives. Seeded, so every run checks the same theories.
#include <gtest/gtest.h>

#include <algorithm>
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

struct Counts {
  int checked = 0;
  int inconsistent = 0;
  int multiple = 0;
  int most_extensions = 0;
  int mismatches = 0;
};

// Checks `count` theories of `generate` (seeded with `seed`) against the
// brute force: the set of extensions, the priority extension first, and
// the inconsistency report.
Counts CheckRandomTheories(ref::Theory (*generate)(std::mt19937&),
                           unsigned seed, int count) {
  Engine& engine = SharedEngine();
  std::mt19937 random(seed);
  Counts counts;
  int& checked = counts.checked;
  int& inconsistent = counts.inconsistent;
  int& multiple = counts.multiple;
  int& mismatches = counts.mismatches;
  for (int i = 0; i < count && mismatches < 5; ++i) {
    const ref::Theory theory = generate(random);
    const std::string text = ref::RuleFileText(theory);
    std::ostringstream context;
    context << "theory #" << i << " (seed " << seed << ")\n"
            << text << "W_obs:";
    for (const std::string& o : ref::ObservationLiterals(theory)) {
      context << " " << o;
    }
    context << "\n";
    const std::string path =
        testing::WriteRuleFile("random_" + std::to_string(i) + ".pl", text);
    const auto loaded = engine.LoadTheory({path});
    if (!loaded.ok()) {
      ADD_FAILURE() << context.str() << loaded.error().message;
      ++mismatches;
      continue;
    }
    EXPECT_EQ(loaded->defaults, theory.defaults.size()) << context.str();
    EXPECT_EQ(loaded->w_rules, theory.rules.size()) << context.str();
    if (!engine.SetObservations(ref::ObservationLiterals(theory)).ok()) {
      ADD_FAILURE() << context.str() << "the observations were refused";
      ++mismatches;
      continue;
    }

    const std::set<ref::LiteralSet> expected_sets = ref::AllExtensions(theory);
    const bool base_consistent =
        ref::Consistent(ref::Closure(theory, ref::ObservationSet(theory)));
    const auto priority = engine.ComputeExtension();
    const auto all = engine.ComputeAllExtensions(2000);
    if (!priority.ok() || !all.ok()) {
      ADD_FAILURE() << context.str() << "engine error: "
                    << (priority.ok() ? all.error() : priority.error()).message;
      ++mismatches;
      continue;
    }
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
    counts.most_extensions =
        std::max(counts.most_extensions, static_cast<int>(expected.size()));
  }
  EXPECT_EQ(mismatches, 0);
  if (mismatches == 0) {
    EXPECT_EQ(checked, count);
  }
  return counts;
}

TEST(ReferenceCheckTest, EngineExtensionsEqualTheBruteForceOnes) {
  const Counts counts = CheckRandomTheories(
      [](std::mt19937& random) { return ref::RandomTheory(random); }, kSeed,
      kTheories);
  const int checked = counts.checked;
  const int inconsistent = counts.inconsistent;
  const int multiple = counts.multiple;
  // The random theories exercise both interesting cases.
  EXPECT_GT(inconsistent, kTheories / 20);
  EXPECT_GT(multiple, kTheories / 20);
  std::printf(
      "checked %d theories: %d with inconsistent W_obs, %d with "
      "several extensions\n",
      checked, inconsistent, multiple);
}

// Theories made of conflicts (opposite defaults, blocking along chains of W
// rules): many have several extensions, where the search must branch, and
// its conflict analysis must not apply an instance that some extension
// blocks.
TEST(ReferenceCheckTest, ConflictingTheoriesHaveTheBruteForceExtensions) {
  const Counts counts =
      CheckRandomTheories(&ref::ConflictingTheory, kSeed + 2, kTheories / 2);
  EXPECT_GT(counts.multiple, kTheories / 6);
  EXPECT_GE(counts.most_extensions, 8);
  std::printf(
      "checked %d conflicting theories: %d with several extensions, at "
      "most %d\n",
      counts.checked, counts.multiple, counts.most_extensions);
}

// W_obs given in three parts: static facts, observations, and extra
// literals to ComputeExtensionWith. Each part is closed before the next and
// the first two are kept between computations; the extensions must be
// those of W_obs given whole, and the kept closures must follow every change
// of the parts.
struct Split {
  std::vector<int> static_facts, observations, extra;
};

Split RandomSplit(const ref::Theory& theory, std::mt19937& random) {
  Split split;
  for (int o : theory.observations) {
    switch (random() % 3) {
      case 0:
        split.static_facts.push_back(o);
        break;
      case 1:
        split.observations.push_back(o);
        break;
      default:
        split.extra.push_back(o);
        break;
    }
  }
  return split;
}

std::vector<std::string> Names(const std::vector<int>& literals) {
  std::vector<std::string> names;
  names.reserve(literals.size());
  for (int l : literals) names.push_back(ref::LiteralName(l));
  return names;
}

ref::Theory WithObservations(ref::Theory theory, std::vector<int> observed) {
  theory.observations = std::move(observed);
  return theory;
}

std::vector<int> Joined(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> joined = a;
  joined.insert(joined.end(), b.begin(), b.end());
  return joined;
}

// "" when `result` is the priority extension of `theory` (or both say
// Cl(W_obs) is inconsistent), else what differs.
std::string Mismatch(const ref::Theory& theory,
                     const Expected<ExtensionResult>& result) {
  if (!result.ok()) return "engine error: " + result.error().message;
  const bool consistent =
      ref::Consistent(ref::Closure(theory, ref::ObservationSet(theory)));
  if (!consistent || result->inconsistency) {
    return consistent == !result->inconsistency
               ? ""
               : std::string("inconsistency: expected ") +
                     (consistent ? "none" : "one");
  }
  const Set expected = ToSet(ref::PriorityExtension(theory));
  const Set actual = testing::AsSet(result->extension.literals);
  if (actual.size() != result->extension.literals.size()) {
    return "a literal is listed twice";
  }
  return actual == expected
             ? ""
             : "expected\n" + Show({expected}) + "engine's\n" + Show({actual});
}

TEST(ReferenceCheckTest, WObsInPartsGivesTheSameExtensions) {
  Engine& engine = SharedEngine();
  std::mt19937 random(kSeed + 1);
  ref::GeneratorLimits limits;
  limits.max_observations = 6;
  int mismatches = 0;
  int checked = 0;
  for (int i = 0; i < kTheories / 2 && mismatches < 5; ++i) {
    const ref::Theory theory = ref::RandomTheory(random, limits);
    const Split split = RandomSplit(theory, random);
    const ref::Theory kept = WithObservations(
        theory, Joined(split.static_facts, split.observations));
    const std::string text = ref::RuleFileText(theory);
    std::ostringstream context;
    context << "theory #" << i << " (seed " << kSeed + 1 << ")\n"
            << text << "static facts:";
    for (const auto& n : Names(split.static_facts)) context << " " << n;
    context << "\nobservations:";
    for (const auto& n : Names(split.observations)) context << " " << n;
    context << "\nextra:";
    for (const auto& n : Names(split.extra)) context << " " << n;
    context << "\n";
    const std::string path =
        testing::WriteRuleFile("split_" + std::to_string(i) + ".pl", text);
    ASSERT_TRUE(engine.LoadTheory({path}).ok()) << context.str();

    // W_obs whole, as the reference of the applied defaults' order.
    ASSERT_TRUE(engine.SetStaticFacts({}).ok());
    ASSERT_TRUE(engine.SetObservations(Names(theory.observations)).ok());
    const auto whole = engine.ComputeExtension();

    ASSERT_TRUE(engine.SetStaticFacts(Names(split.static_facts)).ok());
    ASSERT_TRUE(engine.SetObservations(Names(split.observations)).ok());
    const auto with_extra = engine.ComputeExtensionWith(Names(split.extra));
    const auto without = engine.ComputeExtension();
    const auto again = engine.ComputeExtensionWith(Names(split.extra));
    const auto all = engine.ComputeAllExtensions(2000);
    // The observations change: the kept closure must follow.
    ASSERT_TRUE(
        engine.SetObservations(Names(Joined(split.observations, split.extra)))
            .ok());
    const auto moved = engine.ComputeExtension();
    ++checked;

    std::string why;
    if (std::string m = Mismatch(theory, with_extra); !m.empty()) {
      why += "with the extra literals: " + m + "\n";
    }
    if (std::string m = Mismatch(kept, without); !m.empty()) {
      why += "without them: " + m + "\n";
    }
    if (std::string m = Mismatch(theory, again); !m.empty()) {
      why += "with them again: " + m + "\n";
    }
    if (std::string m = Mismatch(theory, moved); !m.empty()) {
      why += "extra literals moved to the observations: " + m + "\n";
    }
    if (whole.ok() && with_extra.ok() && !whole->inconsistency &&
        !with_extra->inconsistency &&
        testing::AppliedLabels(whole->extension) !=
            testing::AppliedLabels(with_extra->extension)) {
      why += "the applied defaults differ from those of W_obs whole\n";
    }
    if (!all.ok()) {
      why += "all extensions: " + all.error().message + "\n";
    } else {
      const bool consistent =
          ref::Consistent(ref::Closure(kept, ref::ObservationSet(kept)));
      std::set<Set> expected;
      for (ref::LiteralSet e : ref::AllExtensions(kept)) {
        expected.insert(ToSet(e));
      }
      std::set<Set> actual;
      for (const Extension& e : all->extensions) {
        actual.insert(testing::AsSet(e.literals));
      }
      if (consistent == all->inconsistency.has_value() || actual != expected) {
        why += "all extensions: expected\n" + Show(expected) + "engine's\n" +
               Show(actual);
      }
    }
    EXPECT_TRUE(why.empty()) << context.str() << why;
    if (!why.empty()) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  if (mismatches == 0) {
    EXPECT_EQ(checked, kTheories / 2);
  }
  ASSERT_TRUE(engine.SetStaticFacts({}).ok());
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

// The brute-force reference on its own: hand-checked theories, and
// properties doc/rule_language.md states for every theory.
#include "brute_force.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::reasoning::reference {
namespace {

constexpr int P(int atom) { return 2 * atom; }
constexpr int N(int atom) { return 2 * atom + 1; }

LiteralSet Set(std::initializer_list<int> literals) {
  LiteralSet set = 0;
  for (int literal : literals) set |= LiteralSet{1} << literal;
  return set;
}

TEST(BruteForceTest, ClosureAndConsistency) {
  Theory theory;
  theory.atoms = 3;
  theory.rules = {{{P(0)}, P(1)}, {{P(1), P(0)}, N(2)}, {{P(2)}, kFalse}};
  EXPECT_EQ(Closure(theory, Set({P(0)})), Set({P(0), P(1), N(2)}));
  EXPECT_EQ(Closure(theory, Set({P(2)})), Set({P(2), kFalse}));
  EXPECT_TRUE(Consistent(Set({P(0), N(1)})));
  EXPECT_FALSE(Consistent(Set({P(1), N(1)})));
  EXPECT_FALSE(Consistent(Set({kFalse})));
}

TEST(BruteForceTest, NixonDiamondHasTwoExtensions) {
  Theory theory;
  theory.atoms = 3;
  theory.observations = {P(0), P(1)};
  theory.defaults = {{{P(0)}, P(2)}, {{P(1)}, N(2)}};
  const std::set<LiteralSet> expected = {Set({P(0), P(1), P(2)}),
                                         Set({P(0), P(1), N(2)})};
  EXPECT_EQ(AllExtensions(theory), expected);
  EXPECT_EQ(PriorityExtension(theory), Set({P(0), P(1), P(2)}));
}

TEST(BruteForceTest, JustificationIsTestedAgainstTheClosure) {
  // d0 :: true :> p0.  w0 :: p0 -> p1.  W_obs = {~p1}.
  Theory theory;
  theory.atoms = 2;
  theory.observations = {N(1)};
  theory.rules = {{{P(0)}, P(1)}};
  theory.defaults = {{{}, P(0)}};
  EXPECT_EQ(AllExtensions(theory), std::set<LiteralSet>{Set({N(1)})});
  EXPECT_EQ(PriorityExtension(theory), Set({N(1)}));
}

TEST(BruteForceTest, ConstraintSplitsExtensions) {
  Theory theory;
  theory.atoms = 2;
  theory.rules = {{{P(0), P(1)}, kFalse}};
  theory.defaults = {{{}, P(0)}, {{}, P(1)}};
  const std::set<LiteralSet> expected = {Set({P(0)}), Set({P(1)})};
  EXPECT_EQ(AllExtensions(theory), expected);
  EXPECT_EQ(PriorityExtension(theory), Set({P(0)}));
}

TEST(BruteForceTest, InconsistentObservationsHaveNoExtension) {
  Theory theory;
  theory.atoms = 1;
  theory.observations = {P(0)};
  theory.rules = {{{P(0)}, N(0)}};
  theory.defaults = {{{}, P(0)}};
  EXPECT_TRUE(AllExtensions(theory).empty());
}

TEST(BruteForceTest, ExtensionsAreGrounded) {
  // d0 :: p0 :> p0 cannot support itself; d1 :: p1 :> p0 lacks p1.
  Theory theory;
  theory.atoms = 2;
  theory.defaults = {{{P(0)}, P(0)}, {{P(1)}, P(0)}};
  EXPECT_EQ(AllExtensions(theory), std::set<LiteralSet>{Set({})});
  EXPECT_EQ(Gamma(theory, Set({P(0)})), Set({}));
}

TEST(BruteForceTest, ChainOrderDecidesThePriorityExtension) {
  // d0 :: p0 :> p1.  d1 :: true :> p0.  d2 :: true :> ~p1.
  // The first applicable default in file order is taken at every step, so
  // d1 enables d0, which then goes before d2.
  Theory theory;
  theory.atoms = 2;
  theory.defaults = {{{P(0)}, P(1)}, {{}, P(0)}, {{}, N(1)}};
  EXPECT_EQ(PriorityExtension(theory), Set({P(0), P(1)}));
  const std::set<LiteralSet> expected = {Set({P(0), P(1)}), Set({P(0), N(1)})};
  EXPECT_EQ(AllExtensions(theory), expected);
}

TEST(BruteForceTest, RandomTheoriesSatisfyTheDesignProperties) {
  std::mt19937 random(20210);
  for (int i = 0; i < 3000; ++i) {
    const Theory theory = RandomTheory(random);
    const std::set<LiteralSet> all = AllExtensions(theory);
    const bool consistent_base =
        Consistent(Closure(theory, ObservationSet(theory)));
    SCOPED_TRACE(RuleFileText(theory));
    if (!consistent_base) {
      EXPECT_TRUE(all.empty());
      continue;
    }
    // At least one extension exists, and the priority one is among them.
    ASSERT_FALSE(all.empty());
    EXPECT_EQ(all.count(PriorityExtension(theory)), 1u);
    for (LiteralSet e : all) {
      EXPECT_TRUE(Consistent(e));
      EXPECT_EQ(Gamma(theory, e), e);
      EXPECT_EQ(Closure(theory, e), e);
    }
  }
}

TEST(BruteForceTest, GeneratorIsReproducibleAndWithinLimits) {
  std::mt19937 a(7);
  std::mt19937 b(7);
  for (int i = 0; i < 200; ++i) {
    const Theory x = RandomTheory(a);
    const Theory y = RandomTheory(b);
    EXPECT_EQ(RuleFileText(x), RuleFileText(y));
    EXPECT_GE(x.atoms, 1);
    EXPECT_LE(x.atoms, kMaxAtoms);
    EXPECT_LE(x.defaults.size(), std::size_t{kMaxDefaults});
    EXPECT_LE(x.rules.size(), 15u);
  }
}

TEST(BruteForceTest, RuleFileTextWritesLabelledRules) {
  Theory theory;
  theory.atoms = 2;
  theory.rules = {{{P(0), N(1)}, kFalse}, {{}, P(1)}};
  theory.defaults = {{{}, N(0)}};
  EXPECT_EQ(RuleFileText(theory),
            "% A random propositional theory over 2 atoms.\n"
            "d0 :: true :> ~p0.\n"
            "w0 :: p0, ~p1 -> false.\n"
            "w1 :: true -> p1.\n");
}

}  // namespace
}  // namespace nmr_deliberation::reasoning::reference

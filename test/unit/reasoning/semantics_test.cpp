// The extension semantics of doc/rule_language.md on small theories written
// inline: multiple extensions and the priority tie-break, blocking through the
// closure, constraints, inconsistent W, variables and arithmetic.
#include <gtest/gtest.h>

#include <string>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

using testing::AsSet;
using testing::Describe;
using testing::SharedEngine;
using testing::WriteRuleFile;
using Set = std::set<std::string>;

class SemanticsTest : public ::testing::Test {
 protected:
  void Load(const std::string& name, const std::string& text) {
    const auto loaded =
        SharedEngine().LoadTheory({WriteRuleFile(name + ".pl", text)});
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  }
  void Observe(const std::vector<Literal>& literals) {
    const auto observed = SharedEngine().SetObservations(literals);
    ASSERT_TRUE(observed.ok()) << observed.error().message;
  }
  ExtensionResult Priority() {
    auto result = SharedEngine().ComputeExtension();
    EXPECT_TRUE(result.ok()) << result.error().message;
    return result.ok() ? std::move(result).value() : ExtensionResult{};
  }
  AllExtensionsResult All(std::size_t bound = 100) {
    auto result = SharedEngine().ComputeAllExtensions(bound);
    EXPECT_TRUE(result.ok()) << result.error().message;
    return result.ok() ? std::move(result).value() : AllExtensionsResult{};
  }
  static std::set<Set> LiteralSets(const AllExtensionsResult& all) {
    std::set<Set> sets;
    for (const Extension& e : all.extensions) sets.insert(AsSet(e.literals));
    return sets;
  }
};

TEST_F(SemanticsTest, NixonDiamondHasTwoExtensionsAndPriorityPicksTheFirst) {
  Load("nixon", R"(
d_quaker     :: quaker(X) :> pacifist(X).
d_republican :: republican(X) :> ~pacifist(X).
)");
  Observe({"quaker(nixon)", "republican(nixon)"});
  const ExtensionResult priority = Priority();
  EXPECT_FALSE(priority.inconsistency);
  const Extension& e = priority.extension;
  EXPECT_EQ(AsSet(e.literals),
            (Set{"quaker(nixon)", "republican(nixon)", "pacifist(nixon)"}))
      << Describe(e);
  ASSERT_EQ(e.applied.size(), 1u);
  EXPECT_EQ(e.applied[0].label, "d_quaker");
  EXPECT_EQ(e.applied[0].consequent, "pacifist(nixon)");
  ASSERT_EQ(e.blocked.size(), 1u) << Describe(e);
  EXPECT_EQ(e.blocked[0].label, "d_republican");
  EXPECT_EQ(e.blocked[0].consequent, "~pacifist(nixon)");
  EXPECT_EQ(e.blocked[0].blocking_literal, "pacifist(nixon)");
  EXPECT_EQ(e.blocked[0].blocking_rule, "d_quaker");

  const AllExtensionsResult all = All();
  EXPECT_TRUE(all.multiple);
  EXPECT_FALSE(all.truncated);
  EXPECT_EQ(LiteralSets(all),
            (std::set<Set>{
                {"quaker(nixon)", "republican(nixon)", "pacifist(nixon)"},
                {"quaker(nixon)", "republican(nixon)", "~pacifist(nixon)"}}));
  ASSERT_FALSE(all.extensions.empty());
  EXPECT_EQ(AsSet(all.extensions.front().literals), AsSet(e.literals));
  // A bound of one stops the enumeration and says so.
  const AllExtensionsResult one = All(1);
  EXPECT_EQ(one.extensions.size(), 1u);
  EXPECT_TRUE(one.truncated);
}

TEST_F(SemanticsTest, FileOrderIsThePriority) {
  Load("nixon_swapped", R"(
d_republican :: republican(X) :> ~pacifist(X).
d_quaker     :: quaker(X) :> pacifist(X).
)");
  Observe({"quaker(nixon)", "republican(nixon)"});
  EXPECT_TRUE(Priority().extension.Contains("~pacifist(nixon)"));
}

TEST_F(SemanticsTest, LaterDefaultOfAChainIsBlockedByAnEarlierOne) {
  Load("chain", R"(
d_a  :: true :> a.
d_b  :: a :> b.
w_bc :: b -> ~c.
d_c  :: true :> c.
)");
  Observe({});
  const Extension e = Priority().extension;
  EXPECT_EQ(AsSet(e.literals), (Set{"a", "b", "~c"})) << Describe(e);
  EXPECT_EQ(testing::AppliedLabels(e),
            (std::vector<std::string>{"d_a", "d_b"}));
  ASSERT_EQ(e.blocked.size(), 1u) << Describe(e);
  EXPECT_EQ(e.blocked[0].label, "d_c");
  EXPECT_EQ(e.blocked[0].blocking_literal, "~c");
  EXPECT_EQ(e.blocked[0].blocking_rule, "w_bc");
  // Applying d_c first blocks d_b instead: {a, c} is the other extension.
  EXPECT_EQ(LiteralSets(All()), (std::set<Set>{{"a", "b", "~c"}, {"a", "c"}}));
}

TEST_F(SemanticsTest, DefaultBlockedBecauseItsClosureIsInconsistent) {
  // ~p is nowhere, yet p cannot be assumed: Cl(E + p) holds q and ~q.
  Load("closure_block", R"(
d_p  :: true :> p.
w_pq :: p -> q.
)");
  Observe({"~q"});
  const Extension e = Priority().extension;
  EXPECT_EQ(AsSet(e.literals), Set{"~q"}) << Describe(e);
  EXPECT_TRUE(e.applied.empty());
  ASSERT_EQ(e.blocked.size(), 1u) << Describe(e);
  EXPECT_EQ(e.blocked[0].label, "d_p");
  EXPECT_EQ(e.blocked[0].consequent, "p");
  EXPECT_TRUE(e.blocked[0].blocking_literal == "~q" ||
              e.blocked[0].blocking_literal == "q")
      << Describe(e);
  EXPECT_EQ(LiteralSets(All()), (std::set<Set>{{"~q"}}));
}

TEST_F(SemanticsTest, ConstraintSeparatesTwoDefaults) {
  Load("constraint", R"(
d_p :: true :> p.
d_q :: true :> q.
c_pq :: p, q -> false.
)");
  Observe({});
  const Extension e = Priority().extension;
  EXPECT_EQ(AsSet(e.literals), Set{"p"}) << Describe(e);
  ASSERT_EQ(e.blocked.size(), 1u) << Describe(e);
  EXPECT_EQ(e.blocked[0].label, "d_q");
  EXPECT_EQ(e.blocked[0].blocking_rule, "c_pq") << Describe(e);
  const AllExtensionsResult all = All();
  EXPECT_TRUE(all.multiple);
  EXPECT_EQ(LiteralSets(all), (std::set<Set>{{"p"}, {"q"}}));
  for (const Extension& x : all.extensions) {
    EXPECT_FALSE(x.Contains("false"));
  }
}

TEST_F(SemanticsTest, InconsistentObservationsAreReportedWithTheConflict) {
  Load("inconsistent", R"(
w_gps :: gps_captured -> localized.
w_bad :: precision(bad) -> ~localized.
d_x   :: true :> x.
)");
  Observe({"gps_captured", "precision(bad)"});
  const ExtensionResult result = Priority();
  ASSERT_TRUE(result.inconsistency.has_value());
  EXPECT_TRUE(result.extension.literals.empty());
  const Conflict& conflict = *result.inconsistency;
  EXPECT_EQ(conflict.positive.literal, "localized");
  EXPECT_EQ(conflict.positive.rule, "w_gps");
  ASSERT_EQ(conflict.positive.premises.size(), 1u);
  EXPECT_EQ(conflict.positive.premises[0].literal, "gps_captured");
  EXPECT_EQ(conflict.positive.premises[0].rule, "observation");
  EXPECT_EQ(conflict.negative.literal, "~localized");
  EXPECT_EQ(conflict.negative.rule, "w_bad");
  const AllExtensionsResult all = All();
  EXPECT_TRUE(all.inconsistency.has_value());
  EXPECT_TRUE(all.extensions.empty());
  // The theory answers again once the observations are consistent.
  Observe({"gps_captured"});
  const ExtensionResult again = Priority();
  EXPECT_FALSE(again.inconsistency);
  EXPECT_EQ(AsSet(again.extension.literals),
            (Set{"gps_captured", "localized", "x"}));
}

TEST_F(SemanticsTest, InconsistentStaticFactsAndConstraint) {
  Load("inconsistent_w", R"(
f_a :: true -> a.
c_a :: a -> false.
)");
  Observe({});
  const ExtensionResult result = Priority();
  ASSERT_TRUE(result.inconsistency.has_value());
  EXPECT_EQ(result.inconsistency->positive.literal, "false");
  EXPECT_EQ(result.inconsistency->positive.rule, "c_a");
}

TEST_F(SemanticsTest, VariablesAndArithmetic) {
  Load("arithmetic", R"(
d_ok      :: data(battery, B) :> battery_ok.
w_low     :: data(battery, B), B < 30 -> ~battery_ok.
w_level   :: data(battery, B), B =< 30, B >= 10 -> level(B).
w_same    :: pair(X, Y), X == Y -> same(X).
w_diff    :: pair(X, Y), X \== Y -> different(X, Y).
w_equal   :: data(battery, B), B =:= 20.0 -> twenty.
w_other   :: data(battery, B), B =\= 20 -> not_twenty.
w_dist    :: at(P), distance(P, Q, D), D > 100 -> far(Q).
)");
  Observe({"data(battery,20)", "pair(a,a)", "pair(a,b)", "at(home)",
           "distance(home,t1,150)", "distance(home,t2,50)"});
  const Extension low = Priority().extension;
  EXPECT_TRUE(low.Contains("~battery_ok")) << Describe(low);
  EXPECT_FALSE(low.Contains("battery_ok"));
  EXPECT_TRUE(low.Contains("level(20)"));
  EXPECT_TRUE(low.Contains("same(a)"));
  EXPECT_TRUE(low.Contains("different(a,b)"));
  EXPECT_FALSE(low.Contains("same(b)"));
  EXPECT_TRUE(low.Contains("twenty"));
  EXPECT_FALSE(low.Contains("not_twenty"));
  EXPECT_TRUE(low.Contains("far(t1)"));
  EXPECT_FALSE(low.Contains("far(t2)"));
  ASSERT_EQ(low.blocked.size(), 1u) << Describe(low);
  EXPECT_EQ(low.blocked[0].blocking_rule, "w_low");

  Observe({"data(battery,75)"});
  const Extension high = Priority().extension;
  EXPECT_EQ(AsSet(high.literals),
            (Set{"data(battery,75)", "battery_ok", "not_twenty"}))
      << Describe(high);
}

// `is` binds a body variable that a later comparison reads; the variable
// is not in the head, so the rule is range-restricted (doc/rule_language.md:
// only the variables of a head or consequent must occur in a body literal).
TEST_F(SemanticsTest, IsBindsAVariableForALaterComparison) {
  Load("is_binding", R"(
w_reserve :: data(battery, B), R is B - 10, R >= 50 -> reserve.
)");
  Observe({"data(battery,75)"});
  EXPECT_TRUE(Priority().extension.Contains("reserve"));
  Observe({"data(battery,55)"});
  EXPECT_FALSE(Priority().extension.Contains("reserve"));
}

TEST_F(SemanticsTest, ExplainGivesTheDerivationTree) {
  Load("explain", R"(
d_loc   :: true :> localized.
phi_loc :: ~usbl_was_captured, ~gps_was_captured -> ~localized.
w_home  :: ~localized -> goal(at(home)).
)");
  Observe({"~usbl_was_captured", "~gps_was_captured"});
  const auto why = SharedEngine().Explain("goal(at(home))");
  ASSERT_TRUE(why.ok()) << why.error().message;
  EXPECT_EQ(why->literal, "goal(at(home))");
  EXPECT_EQ(why->rule, "w_home");
  EXPECT_FALSE(why->by_default);
  ASSERT_EQ(why->premises.size(), 1u);
  const Derivation& loc = why->premises[0];
  EXPECT_EQ(loc.literal, "~localized");
  EXPECT_EQ(loc.rule, "phi_loc");
  ASSERT_EQ(loc.premises.size(), 2u);
  EXPECT_EQ(loc.premises[0].rule, "observation");
  EXPECT_EQ(loc.premises[1].rule, "observation");

  Observe({});
  const auto by_default = SharedEngine().Explain("localized");
  ASSERT_TRUE(by_default.ok()) << by_default.error().message;
  EXPECT_EQ(by_default->rule, "d_loc");
  EXPECT_TRUE(by_default->by_default);

  const auto missing = SharedEngine().Explain("~localized");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInvalidArgument);
}

// The cost follows the work: a longer chain of rules takes more
// inferences, and the time is measured (a zero would mean it was not).
TEST_F(SemanticsTest, CostIsReported) {
  Load("cost", "d_a :: true :> a.\nw_b :: a -> b.\n");
  Observe({});
  const ExtensionResult small = Priority();
  EXPECT_GT(small.cost.inferences, 0);
  EXPECT_GT(small.cost.time_ms, 0.0);

  std::string chain = "d_a :: true :> c0.\n";
  for (int i = 1; i <= 200; ++i) {
    chain += "w_" + std::to_string(i) + " :: c" + std::to_string(i - 1) +
             " -> c" + std::to_string(i) + ".\n";
  }
  Load("cost_chain", chain);
  Observe({});
  const ExtensionResult large = Priority();
  EXPECT_TRUE(large.extension.Contains("c200"));
  EXPECT_GT(large.cost.inferences, small.cost.inferences + 200);
  EXPECT_GT(large.cost.time_ms, 0.0);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

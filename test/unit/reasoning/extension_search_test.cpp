// The search for all extensions branches only where a choice exists: a
// theory whose defaults no extension can block is decided at once, and a
// theory of k independent conflicts has its 2^k extensions found without
// visiting the branches that lead to none. The engine's inference limit is
// lowered, so that a search that branched on every instance would exceed it
// (a count of inferences, not a time).
#include <gtest/gtest.h>

#include <sstream>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

Engine& LimitedEngine() {
  EngineOptions options = testing::DefaultTestEngineOptions();
  options.inference_limit = 20'000'000;
  return testing::SharedEngine(options);
}

// The engine benchmark's chain: stage i derives c<i> from c<i-1>, a default
// gives a<i> and an exception ~a<i> applies to the marked objects.
std::string ChainTheory(int stages) {
  std::ostringstream out;
  for (int i = 1; i <= stages; ++i) {
    out << "w" << i << " :: c" << i - 1 << "(X) -> c" << i << "(X).\n"
        << "d" << i << " :: c" << i << "(X) :> a" << i << "(X).\n"
        << "x" << i << " :: c" << i << "(X), mark" << i % 7 << "(X) -> ~a"
        << i << "(X).\n"
        << "v" << i << " :: a" << i << "(X), lim(X, L), L > " << i % 10
        << " -> b" << i << "(X).\n";
  }
  return out.str();
}

const std::vector<std::string> kChainObservations = {
    "c0(o1)",    "c0(o2)",    "c0(o3)",    "c0(o4)",
    "mark1(o1)", "mark0(o2)", "mark3(o3)", "mark5(o4)",
    "lim(o1,5)", "lim(o2,2)", "lim(o3,8)", "lim(o4,1)"};

TEST(ExtensionSearchTest, UnblockableDefaultsNeedNoChoice) {
  Engine& engine = LimitedEngine();
  ASSERT_TRUE(
      engine.LoadTheory({testing::WriteRuleFile("chain.pl", ChainTheory(100))})
          .ok());
  ASSERT_TRUE(engine.SetObservations(kChainObservations).ok());
  const auto all = engine.ComputeAllExtensions(2);
  ASSERT_TRUE(all.ok()) << all.error().message;
  EXPECT_EQ(all->extensions.size(), 1u);
  EXPECT_FALSE(all->multiple);
  EXPECT_FALSE(all->truncated);
  // The exceptions still block their defaults: a<i>(o2) for i = 7, 14, ...
  const std::set<std::string> literals =
      testing::AsSet(all->extensions.front().literals);
  EXPECT_EQ(literals.count("~a7(o2)"), 1u);
  EXPECT_EQ(literals.count("a7(o2)"), 0u);
  EXPECT_EQ(literals.count("a7(o1)"), 1u);
}

// k diamonds over one predicate pair: quaker(o<i>) and republican(o<i>).
TEST(ExtensionSearchTest, IndependentDiamondsHaveTwoToTheKExtensions) {
  Engine& engine = LimitedEngine();
  ASSERT_TRUE(engine
                  .LoadTheory({testing::WriteRuleFile(
                      "diamonds.pl",
                      "q :: quaker(X) :> pacifist(X).\n"
                      "r :: republican(X) :> ~pacifist(X).\n"
                      "w :: pacifist(X) -> dove(X).\n")})
                  .ok());
  std::vector<std::string> observed;
  for (int i = 0; i < 10; ++i) {
    observed.push_back("quaker(o" + std::to_string(i) + ")");
    observed.push_back("republican(o" + std::to_string(i) + ")");
  }
  ASSERT_TRUE(engine.SetObservations(observed).ok());
  const auto all = engine.ComputeAllExtensions(5000);
  ASSERT_TRUE(all.ok()) << all.error().message;
  EXPECT_EQ(all->extensions.size(), 1024u);
  EXPECT_FALSE(all->truncated);
  std::set<std::set<std::string>> distinct;
  for (const Extension& e : all->extensions) {
    distinct.insert(testing::AsSet(e.literals));
  }
  EXPECT_EQ(distinct.size(), 1024u);

  const auto some = engine.ComputeAllExtensions(7);
  ASSERT_TRUE(some.ok()) << some.error().message;
  EXPECT_EQ(some->extensions.size(), 7u);
  EXPECT_TRUE(some->truncated);
  EXPECT_TRUE(some->multiple);
}

// A default blocked only through a W rule that needs another default's
// consequent: the analysis must leave it a choice.
TEST(ExtensionSearchTest, BlockingThroughARuleIsAChoice) {
  Engine& engine = LimitedEngine();
  ASSERT_TRUE(engine
                  .LoadTheory({testing::WriteRuleFile(
                      "through.pl",
                      "d1 :: true :> a.\n"
                      "d2 :: true :> b.\n"
                      "w :: a, b -> c.\n"
                      "n :: e -> ~c.\n")})
                  .ok());
  ASSERT_TRUE(engine.SetObservations({"e"}).ok());
  const auto all = engine.ComputeAllExtensions(10);
  ASSERT_TRUE(all.ok()) << all.error().message;
  std::set<std::set<std::string>> sets;
  for (const Extension& e : all->extensions) {
    sets.insert(testing::AsSet(e.literals));
  }
  EXPECT_EQ(sets, (std::set<std::set<std::string>>{{"e", "~c", "a"}, {"e", "~c", "b"}}));
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

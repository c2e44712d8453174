// The search for all extensions branches only where a choice exists: a
// theory whose defaults no extension can block is decided at once, and a
// theory of k independent conflicts has its 2^k extensions found without
// visiting the branches that lead to none. The engine's inference limit is
// lowered, so that a search that branched on every instance would exceed it
// (a count of inferences, not a time).
#include <gtest/gtest.h>

#include "bench_theories.h"
#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

Engine& LimitedEngine() {
  EngineOptions options = testing::DefaultTestEngineOptions();
  options.inference_limit = 20'000'000;
  return testing::SharedEngine(options);
}

// Loads `text` as the theory in force of the limited engine.
Engine& Load(const std::string& name, const std::string& text) {
  Engine& engine = LimitedEngine();
  const auto loaded = engine.LoadTheory({testing::WriteRuleFile(name, text)});
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return engine;
}

// quaker(o<i>) and republican(o<i>) for i < k: k Nixon diamonds.
std::vector<std::string> DiamondObservations(int k) {
  std::vector<std::string> observed;
  for (int i = 0; i < k; ++i) {
    observed.push_back("quaker(o" + std::to_string(i) + ")");
    observed.push_back("republican(o" + std::to_string(i) + ")");
  }
  return observed;
}

TEST(ExtensionSearchTest, UnblockableDefaultsNeedNoChoice) {
  // The chain of the engine benchmark (bench_theories.h), 100 stages.
  Engine& engine = Load("chain.pl", SyntheticTheory(400));
  ASSERT_TRUE(engine.SetObservations(SyntheticObservations()).ok());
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
  Engine& engine = Load("diamonds.pl",
                        "q :: quaker(X) :> pacifist(X).\n"
                        "r :: republican(X) :> ~pacifist(X).\n"
                        "w :: pacifist(X) -> dove(X).\n");
  ASSERT_TRUE(engine.SetObservations(DiamondObservations(10)).ok());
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

// Twenty diamonds are twenty independent components of two extensions
// each: the search visits 40 final states and combines them, where a
// search of the whole took 2^20 branches (1,000 of them for the first
// thousand extensions: 2.2 million inferences; about 114,000 now).
TEST(ExtensionSearchTest, IndependentComponentsAreSearchedApart) {
  Engine& engine = Load("diamonds20.pl",
                        "q :: quaker(X) :> pacifist(X).\n"
                        "r :: republican(X) :> ~pacifist(X).\n"
                        "w :: pacifist(X) -> dove(X).\n"
                        "n :: ~pacifist(X) -> hawk(X).\n");
  ASSERT_TRUE(engine.SetObservations(DiamondObservations(20)).ok());
  const auto all = engine.ComputeAllExtensions(1000);
  ASSERT_TRUE(all.ok()) << all.error().message;
  EXPECT_EQ(all->extensions.size(), 1000u);
  EXPECT_TRUE(all->truncated);
  EXPECT_LT(all->cost.inferences, 400'000);
  std::set<std::set<std::string>> distinct;
  for (const Extension& e : all->extensions) {
    const std::set<std::string> literals = testing::AsSet(e.literals);
    EXPECT_EQ(literals.size(), e.literals.size());  // no literal twice
    EXPECT_EQ(literals.size(), 80u);  // 40 observed, 20 opinions, 20 birds
    for (int i = 0; i < 20; ++i) {
      const std::string o = "(o" + std::to_string(i) + ")";
      EXPECT_NE(literals.count("pacifist" + o),
                literals.count("~pacifist" + o));
      EXPECT_EQ(literals.count("dove" + o), literals.count("pacifist" + o));
      EXPECT_EQ(literals.count("hawk" + o), literals.count("~pacifist" + o));
    }
    distinct.insert(literals);
  }
  EXPECT_EQ(distinct.size(), 1000u);
  // The priority extension first: every quaker a pacifist.
  const std::set<std::string> first =
      testing::AsSet(all->extensions.front().literals);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(first.count("pacifist(o" + std::to_string(i) + ")"), 1u);
  }
}

// A default blocked only through a W rule that needs another default's
// consequent: the analysis must leave it a choice.
TEST(ExtensionSearchTest, BlockingThroughARuleIsAChoice) {
  Engine& engine = Load("through.pl",
                        "d1 :: true :> a.\n"
                        "d2 :: true :> b.\n"
                        "w :: a, b -> c.\n"
                        "n :: e -> ~c.\n");
  ASSERT_TRUE(engine.SetObservations({"e"}).ok());
  const auto all = engine.ComputeAllExtensions(10);
  ASSERT_TRUE(all.ok()) << all.error().message;
  std::set<std::set<std::string>> sets;
  for (const Extension& e : all->extensions) {
    sets.insert(testing::AsSet(e.literals));
  }
  EXPECT_EQ(sets, (std::set<std::set<std::string>>{{"e", "~c", "a"},
                                                   {"e", "~c", "b"}}));
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

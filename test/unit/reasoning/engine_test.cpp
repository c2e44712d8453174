// Basic checks of the Engine: creation, loading, observations, the priority
// extension, blocked defaults, all extensions, inconsistency, explanations,
// load errors and recovery after a runaway theory.
#include "nmr_deliberation/reasoning/engine.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace nmr_deliberation::reasoning {
namespace {

Engine& TheEngine() {
  static std::unique_ptr<Engine> engine = [] {
    EngineOptions options;
    options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
    options.inference_limit = 2'000'000;
    Expected<std::unique_ptr<Engine>> created = Engine::Create(options);
    if (!created) {
      ADD_FAILURE() << ToString(created.error());
      std::abort();
    }
    return std::move(created).value();
  }();
  return *engine;
}

std::string Folder() {
  static const std::string folder = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "nmr_engine_test.XXXXXX")
            .string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return folder;
}

std::string Write(const std::string& name, const std::string& text) {
  std::string path = Folder() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

Extension Priority(Engine& engine) {
  Expected<ExtensionResult> result = engine.ComputeExtension();
  EXPECT_TRUE(result.ok()) << (result ? "" : ToString(result.error()));
  if (!result) return {};
  EXPECT_FALSE(result->inconsistency.has_value());
  return result->extension;
}

TEST(EngineTest, SecondEngineIsRefused) {
  TheEngine();
  EngineOptions options;
  options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
  Expected<std::unique_ptr<Engine>> second = Engine::Create(options);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().code, ErrorCode::kInvalidArgument);
}

TEST(EngineTest, UseFromAnotherThreadIsRefused) {
  Engine& engine = TheEngine();
  Expected<ExtensionResult> result = Unexpected(ErrorCode::kInternal, "");
  std::thread other([&engine, &result] { result = engine.ComputeExtension(); });
  other.join();
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(engine.ComputeExtension().ok());
}

TEST(EngineTest, DefaultAppliesUnlessBlocked) {
  Engine& engine = TheEngine();
  const std::string file = Write("loc.pl", R"(
d_loc   :: true :> localized.
phi_loc :: ~usbl_was_captured, ~gps_was_captured -> ~localized.
)");
  Expected<TheoryInfo> info = engine.LoadTheory({file});
  ASSERT_TRUE(info.ok()) << ToString(info.error());
  EXPECT_EQ(info->defaults, 1u);
  EXPECT_EQ(info->w_rules, 1u);
  EXPECT_EQ(info->hash.size(), 64u);

  ASSERT_TRUE(engine.SetObservations({}).ok());
  Extension e = Priority(engine);
  EXPECT_EQ(e.literals, std::vector<Literal>{"localized"});
  ASSERT_EQ(e.applied.size(), 1u);
  EXPECT_EQ(e.applied[0].label, "d_loc");
  EXPECT_TRUE(e.blocked.empty());

  ASSERT_TRUE(
      engine.SetObservations({"~usbl_was_captured", "~gps_was_captured"}).ok());
  e = Priority(engine);
  EXPECT_TRUE(e.Contains("~localized"));
  EXPECT_FALSE(e.Contains("localized"));
  EXPECT_TRUE(e.applied.empty());
  ASSERT_EQ(e.blocked.size(), 1u);
  EXPECT_EQ(e.blocked[0].label, "d_loc");
  EXPECT_EQ(e.blocked[0].consequent, "localized");
  EXPECT_EQ(e.blocked[0].blocking_literal, "~localized");
  EXPECT_EQ(e.blocked[0].blocking_rule, "phi_loc");
}

TEST(EngineTest, FirstOrderRulesAndComparisons) {
  Engine& engine = TheEngine();
  const std::string file = Write("fo.pl", R"(
d_next   :: next_action(A) :> do_safe(A).
w_energy :: next_action(A), ~enough_energy(A) -> do_safe(go_boat).
w_low    :: data(battery, B), B < 20 -> low_battery.
w_enough :: next_action(A), low_battery -> ~enough_energy(A).
w_goal   :: true -> goal(at(home)).
)");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine
                  .SetObservations({"next_action(move_to(home,t1_start))",
                                    "data(battery, 15)"})
                  .ok());
  Extension e = Priority(engine);
  EXPECT_TRUE(e.Contains("low_battery"));
  EXPECT_TRUE(e.Contains("~enough_energy(move_to(home,t1_start))"));
  EXPECT_TRUE(e.Contains("do_safe(go_boat)"));
  EXPECT_TRUE(e.Contains("do_safe(move_to(home,t1_start))"));
  // do_safe(go_boat) is derived by a W rule before any default applies.
  ASSERT_FALSE(e.SafeActions().empty());
  EXPECT_EQ(e.SafeActions().front(), "go_boat");
  EXPECT_EQ(e.Goals(), std::vector<Literal>{"at(home)"});
  for (const Literal& l : e.State()) EXPECT_NE(l, "goal(at(home))");

  ASSERT_TRUE(engine.SetObservations({"data(battery, 50)"}).ok());
  e = Priority(engine);
  EXPECT_FALSE(e.Contains("low_battery"));
  EXPECT_TRUE(e.SafeActions().empty());
}

// Literal texts cross the interface as UTF-8, whether Prolog holds an atom
// as ASCII, as ISO Latin-1 or as wide characters.
TEST(EngineTest, LiteralTextsAreUtf8) {
  Engine& engine = TheEngine();
  const std::string file = Write("utf8.pl", R"(
w_latin1 :: seen(X) -> place('café', X).
w_wide   :: seen(X) -> place('δέλτα', X).
w_ascii  :: seen(X) -> place(cafe, X).
)");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine.SetObservations({"seen('Zürich')"}).ok());
  Extension e = Priority(engine);
  EXPECT_TRUE(e.Contains("seen('Zürich')"));
  EXPECT_TRUE(e.Contains("place(café,'Zürich')"));
  EXPECT_TRUE(e.Contains("place(δέλτα,'Zürich')"));
  EXPECT_TRUE(e.Contains("place(cafe,'Zürich')"));
}

TEST(EngineTest, PriorityIsFileOrderAndAllExtensionsAreFound) {
  Engine& engine = TheEngine();
  const std::string file = Write("nixon.pl", R"(
d_quaker :: quaker :> pacifist.
d_republican :: republican :> ~pacifist.
)");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine.SetObservations({"quaker", "republican"}).ok());
  Extension e = Priority(engine);
  EXPECT_TRUE(e.Contains("pacifist"));
  ASSERT_EQ(e.blocked.size(), 1u);
  EXPECT_EQ(e.blocked[0].label, "d_republican");
  EXPECT_EQ(e.blocked[0].blocking_literal, "pacifist");
  EXPECT_EQ(e.blocked[0].blocking_rule, "d_quaker");

  Expected<AllExtensionsResult> all = engine.ComputeAllExtensions(10);
  ASSERT_TRUE(all.ok()) << ToString(all.error());
  ASSERT_EQ(all->extensions.size(), 2u);
  EXPECT_TRUE(all->multiple);
  EXPECT_FALSE(all->truncated);
  EXPECT_TRUE(all->extensions[0].Contains("pacifist"));
  EXPECT_TRUE(all->extensions[1].Contains("~pacifist"));
  EXPECT_GT(all->cost.inferences, 0);

  all = engine.ComputeAllExtensions(1);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->extensions.size(), 1u);
  EXPECT_TRUE(all->multiple);
  EXPECT_TRUE(all->truncated);
}

TEST(EngineTest, InconsistentObservationsAreReported) {
  Engine& engine = TheEngine();
  const std::string file = Write("inc.pl", R"(
r1 :: a -> b.
r2 :: c -> ~b.
c1 :: d -> false.
)");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine.SetObservations({"a", "c"}).ok());
  Expected<ExtensionResult> result = engine.ComputeExtension();
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(result->inconsistency.has_value());
  EXPECT_TRUE(result->extension.literals.empty());
  EXPECT_EQ(result->inconsistency->positive.literal, "b");
  EXPECT_EQ(result->inconsistency->positive.rule, "r1");
  EXPECT_EQ(result->inconsistency->negative.literal, "~b");
  EXPECT_EQ(result->inconsistency->negative.rule, "r2");

  ASSERT_TRUE(engine.SetObservations({"d"}).ok());
  result = engine.ComputeExtension();
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(result->inconsistency.has_value());
  EXPECT_EQ(result->inconsistency->positive.literal, "false");
  EXPECT_EQ(result->inconsistency->positive.rule, "c1");
  EXPECT_TRUE(result->inconsistency->negative.literal.empty());
}

TEST(EngineTest, ExplainGivesTheDerivation) {
  Engine& engine = TheEngine();
  const std::string file = Write("explain.pl", R"(
d_p :: a :> p.
r_q :: p, b -> q.
)");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine.SetObservations({"a", "b"}).ok());
  Expected<Derivation> d = engine.Explain("q");
  ASSERT_TRUE(d.ok()) << ToString(d.error());
  EXPECT_EQ(d->rule, "r_q");
  EXPECT_FALSE(d->by_default);
  ASSERT_EQ(d->premises.size(), 2u);
  EXPECT_EQ(d->premises[0].literal, "p");
  EXPECT_EQ(d->premises[0].rule, "d_p");
  EXPECT_TRUE(d->premises[0].by_default);
  ASSERT_EQ(d->premises[0].premises.size(), 1u);
  EXPECT_EQ(d->premises[0].premises[0].rule, "observation");

  Expected<Derivation> missing = engine.Explain("zzz");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInvalidArgument);
}

TEST(EngineTest, LoadErrorsNameFileLineAndLabelAndKeepTheTheory) {
  Engine& engine = TheEngine();
  const std::string good = Write("good.pl", "d_p :: true :> p.\n");
  ASSERT_TRUE(engine.LoadTheory({good}).ok());
  const std::string bad = Write("bad.pl", R"(
ok_rule :: a -> b.
r_free :: a -> q(X).
)");
  Expected<TheoryInfo> info = engine.LoadTheory({bad});
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().code, ErrorCode::kSemantic);
  EXPECT_NE(info.error().message.find(bad + ":3: label r_free:"),
            std::string::npos)
      << info.error().message;
  EXPECT_NE(info.error().message.find("variable X"), std::string::npos);

  const std::string shell = Write("shell.pl",
                                  ":- initialization(shell(ls)).\n"
                                  "r :: shell(ls) -> p.\n");
  info = engine.LoadTheory({shell});
  ASSERT_FALSE(info.ok());
  EXPECT_NE(info.error().message.find(shell + ":1: directive"),
            std::string::npos)
      << info.error().message;
  EXPECT_NE(info.error().message.find("unknown builtin shell/1"),
            std::string::npos)
      << info.error().message;

  const std::string syntax = Write("syntax.pl", "r_s :: a :> b :> c.\n");
  info = engine.LoadTheory({syntax});
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().code, ErrorCode::kSyntax);
  EXPECT_NE(info.error().message.find(syntax + ":1: label r_s:"),
            std::string::npos)
      << info.error().message;

  info = engine.LoadTheory({good, Write("dup.pl", "d_p :: true :> q.\n")});
  ASSERT_FALSE(info.ok());
  EXPECT_NE(info.error().message.find("duplicate label"), std::string::npos);

  ASSERT_TRUE(engine.SetObservations({}).ok());
  EXPECT_TRUE(Priority(engine).Contains("p"));
}

TEST(EngineTest, BadObservationsAreRefused) {
  Engine& engine = TheEngine();
  Expected<void> set = engine.SetObservations({"p(X)"});
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().code, ErrorCode::kInvalidArgument);
  set = engine.SetObservations({"p(("});
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().code, ErrorCode::kSyntax);
  EXPECT_NE(set.error().message.find("p(("), std::string::npos);
}

TEST(EngineTest, RunawayTheoryIsAResourceErrorAndTheEngineRecovers) {
  Engine& engine = TheEngine();
  const std::string file = Write("loop.pl", "r :: p(X) -> p(s(X)).\n");
  ASSERT_TRUE(engine.LoadTheory({file}).ok());
  ASSERT_TRUE(engine.SetObservations({"p(a)"}).ok());
  Expected<ExtensionResult> result = engine.ComputeExtension();
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kResource);

  ASSERT_TRUE(engine.LoadTheory({Write("fine.pl", "d :: a :> b.\n")}).ok());
  ASSERT_TRUE(engine.SetObservations({"a"}).ok());
  EXPECT_TRUE(Priority(engine).Contains("b"));
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

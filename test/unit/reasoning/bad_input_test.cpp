// Bad input: rule files that must not load (each error naming file, line
// and label, the previous theory kept), rule files that try to run code
// (never executed), and a theory whose evaluation never ends (a clean
// resource error, after which the engine still answers).
#include <gtest/gtest.h>

#include <filesystem>

#include "engine_fixture.h"

namespace nmr_deliberation::reasoning {
namespace {

using testing::SharedEngine;
using testing::WriteRuleFile;

// A small stack bound, so that the runaway theory below exhausts it soon.
Engine& TheEngine() {
  EngineOptions options = testing::DefaultTestEngineOptions();
  options.stack_limit_bytes = std::size_t{64} << 20;
  return SharedEngine(options);
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class BadInputTest : public ::testing::Test {
 protected:
  // Loads the good theory every case falls back to.
  void SetUp() override {
    good_ = WriteRuleFile("good.pl", "d_good :: true :> good.\n");
    const auto loaded = TheEngine().LoadTheory({good_});
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_TRUE(TheEngine().SetObservations({}).ok());
  }

  // The good theory is still the one in force.
  void ExpectGoodTheoryIntact() {
    const auto result = TheEngine().ComputeExtension();
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->extension.literals, std::vector<std::string>{"good"});
  }

  // Loads `text` as file `name`, expects a failure whose message names the
  // file, `file:line` and every one of `parts`; returns the error.
  Error ExpectLoadError(const std::string& name, const std::string& text,
                        int line, const std::vector<std::string>& parts) {
    const std::string path = WriteRuleFile(name, text);
    const auto loaded = TheEngine().LoadTheory({path});
    EXPECT_FALSE(loaded.ok()) << name << " loaded";
    if (loaded.ok()) return Error{ErrorCode::kInternal, ""};
    const std::string& message = loaded.error().message;
    EXPECT_TRUE(Contains(message, path + ":" + std::to_string(line)))
        << name << ": " << message;
    for (const std::string& part : parts) {
      EXPECT_TRUE(Contains(message, part))
          << name << ": '" << part << "' missing in: " << message;
    }
    ExpectGoodTheoryIntact();
    return loaded.error();
  }

  std::string good_;
};

TEST_F(BadInputTest, SyntaxError) {
  const Error e = ExpectLoadError("syntax.pl",
                                  "d_ok :: true :> p.\n"
                                  "w_bad :: p -> q(.\n",
                                  2, {"w_bad"});
  EXPECT_EQ(e.code, ErrorCode::kSyntax);
  ExpectLoadError("unterminated.pl",
                  "d_ok :: true :> p.\n\n"
                  "w_end :: p -> q\n",
                  3, {"w_end"});
}

TEST_F(BadInputTest, UnknownBuiltins) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unify.pl", "d_ok :: true :> p(a).\nw_unify :: p(X), X = a -> q(X).\n"},
      {"type.pl", "d_ok :: true :> p(a).\nw_type :: p(X), atom(X) -> q(X).\n"},
      {"naf.pl", "d_ok :: true :> p(a).\nw_naf :: p(X), \\+ r(X) -> q(X).\n"},
      {"format.pl",
       "d_ok :: true :> p(a).\nw_format :: p(X), format(\"~w\", [X]) -> "
       "q(X).\n"},
      {"assert.pl",
       "d_ok :: true :> p(a).\nw_assert :: p(X), assertz(r(X)) -> q(X).\n"},
  };
  for (const auto& [name, text] : cases) {
    const std::string label = "w_" + name.substr(0, name.size() - 3);
    const Error e = ExpectLoadError(name, text, 2, {label});
    EXPECT_EQ(e.code, ErrorCode::kSemantic) << e.message;
  }
}

TEST_F(BadInputTest, DuplicateLabel) {
  const Error e = ExpectLoadError("duplicate.pl",
                                  "d_a :: true :> a.\n"
                                  "w_b :: a -> b.\n"
                                  "d_a :: true :> c.\n",
                                  3, {"d_a"});
  EXPECT_EQ(e.code, ErrorCode::kSemantic);
}

TEST_F(BadInputTest, DuplicateLabelAcrossFiles) {
  const std::string first = WriteRuleFile("first.pl", "d_a :: true :> a.\n");
  const std::string second =
      WriteRuleFile("second.pl", "w_b :: a -> b.\nd_a :: true :> c.\n");
  const auto loaded = TheEngine().LoadTheory({first, second});
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(Contains(loaded.error().message, second + ":2"))
      << loaded.error().message;
  EXPECT_TRUE(Contains(loaded.error().message, "d_a"));
  ExpectGoodTheoryIntact();
}

TEST_F(BadInputTest, RulesThatAreNotRangeRestricted) {
  ExpectLoadError("unbound_consequent.pl",
                  "d_ok :: true :> p.\n"
                  "d_at :: true :> at(Where).\n",
                  2, {"d_at", "Where"});
  ExpectLoadError("negated_consequent.pl", "\n\nd_neg :: true :> ~q(Thing).\n",
                  3, {"d_neg", "Thing"});
  ExpectLoadError("comparison_only.pl", "w_cmp :: p(Y), Big > Y -> q(Big).\n",
                  1, {"w_cmp", "Big"});
}

TEST_F(BadInputTest, OperatorMisuse) {
  ExpectLoadError("conjunction_consequent.pl",
                  "d_ok :: true :> p.\nd_conj :: true :> (p, q).\n", 2,
                  {"d_conj"});
  ExpectLoadError("comparison_head.pl", "w_head :: p(X) -> X > 3.\n", 1,
                  {"w_head"});
  ExpectLoadError("no_label.pl", "d_ok :: true :> p.\np -> q.\n", 2, {});
  ExpectLoadError("default_in_rule.pl", "w_mix :: (p :> q) -> r.\n", 1,
                  {"w_mix"});
}

TEST_F(BadInputTest, MissingFileIsAnIoError) {
  const auto loaded =
      TheEngine().LoadTheory({testing::ScratchPath() / "absent.pl"});
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kIo);
  EXPECT_TRUE(Contains(loaded.error().message, "absent.pl"));
  ExpectGoodTheoryIntact();
}

TEST_F(BadInputTest, DirectivesAreNeverExecuted) {
  const std::filesystem::path marker =
      testing::ScratchPath() / "initialization_marker";
  const std::filesystem::path shell_marker =
      testing::ScratchPath() / "directive_shell_marker";
  ExpectLoadError("initialization.pl",
                  "d_ok :: true :> p.\n"
                  ":- initialization((open('" +
                      marker.string() + "', write, S), close(S))).\n",
                  2, {});
  ExpectLoadError("directive.pl",
                  ":- shell('touch " + shell_marker.string() +
                      "').\n"
                      "d_ok :: true :> p.\n",
                  1, {});
  EXPECT_FALSE(std::filesystem::exists(marker));
  EXPECT_FALSE(std::filesystem::exists(shell_marker));
}

TEST_F(BadInputTest, ShellInABodyIsRejectedAndNeverRun) {
  const std::filesystem::path marker =
      testing::ScratchPath() / "body_shell_marker";
  ExpectLoadError("shell.pl",
                  "d_ok :: true :> p.\n"
                  "w_shell :: p, shell('touch " +
                      marker.string() + "') -> q.\n",
                  2, {"w_shell"});
  // Even with the body's literal observed, nothing runs.
  ASSERT_TRUE(TheEngine().SetObservations({"p"}).ok());
  const auto result = TheEngine().ComputeExtension();
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(testing::AsSet(result->extension.literals),
            (std::set<std::string>{"p", "good"}));
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST_F(BadInputTest, EndlessEvaluationIsAResourceErrorAndTheEngineSurvives) {
  const std::string path =
      WriteRuleFile("endless.pl", "w_grow :: n(X) -> n(s(X)).\n");
  ASSERT_TRUE(TheEngine().LoadTheory({path}).ok());
  ASSERT_TRUE(TheEngine().SetObservations({"n(0)"}).ok());
  const auto result = TheEngine().ComputeExtension();
  ASSERT_FALSE(result.ok()) << "an infinite closure was computed";
  EXPECT_EQ(result.error().code, ErrorCode::kResource)
      << ToString(result.error());
  // The engine answers the next call.
  ASSERT_TRUE(TheEngine().SetObservations({}).ok());
  const auto empty = TheEngine().ComputeExtension();
  ASSERT_TRUE(empty.ok()) << empty.error().message;
  EXPECT_TRUE(empty->extension.literals.empty());
  ASSERT_TRUE(TheEngine().LoadTheory({good_}).ok());
  ExpectGoodTheoryIntact();
}

TEST_F(BadInputTest, BadObservationsAreRejected) {
  EXPECT_FALSE(TheEngine().SetObservations({"at(X)"}).ok());
  EXPECT_FALSE(TheEngine().SetObservations({"at(home"}).ok());
  EXPECT_FALSE(TheEngine().SetObservations({"a :- b"}).ok());
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

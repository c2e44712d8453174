// Bad input: rule files that must not load (each error naming file, line
// and label, the previous theory kept), rule files that try to run code
// (never executed), and a theory whose evaluation never ends (a clean
// resource error, after which the engine still answers).
#include <gtest/gtest.h>

#include <algorithm>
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

TEST_F(BadInputTest, TwoTermsInOneObservationAreAnError) {
  // "p. q" was read as p, q dropped without a word.
  const auto set = TheEngine().SetObservations({"p. q"});
  ASSERT_FALSE(set.ok()) << "\"p. q\" was accepted";
  EXPECT_EQ(set.error().code, ErrorCode::kSyntax);
  EXPECT_TRUE(Contains(set.error().message, "text after the literal"))
      << set.error().message;
  // A final "." alone is still fine.
  EXPECT_TRUE(TheEngine().SetObservations({"p.", "q(a) . "}).ok());
}

// Texts from the skill layer may hold any bytes: SWI-Prolog read a stray
// byte as a Latin-1 character without a word.
TEST_F(BadInputTest, LiteralsThatAreNotUtf8AreAnError) {
  for (const std::string bad : {"p('\xff')", "p('\xed\xa0\x80')", "p(a\xc3)"}) {
    const auto set = TheEngine().SetObservations({"ok", bad});
    ASSERT_FALSE(set.ok()) << bad << " was accepted";
    EXPECT_EQ(set.error().code, ErrorCode::kSyntax);
    EXPECT_TRUE(Contains(set.error().message, "not UTF-8"))
        << set.error().message;
    EXPECT_FALSE(TheEngine().ComputeExtensionWith({bad}).ok());
    EXPECT_FALSE(TheEngine().Explain(bad).ok());
  }
  ExpectGoodTheoryIntact();
  EXPECT_TRUE(TheEngine().SetObservations({"p('\xc3\xa9t\xc3\xa9')"}).ok());
}

TEST_F(BadInputTest, DirectoryIsNotReportedAsMissing) {
  const std::string folder =
      std::filesystem::path(good_).parent_path().string();
  const auto loaded = TheEngine().LoadTheory({folder});
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(Contains(loaded.error().message, "a directory"))
      << loaded.error().message;
  ExpectGoodTheoryIntact();
}

std::string Repeat(const std::string& part, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += part;
  return out;
}

// Terms nested this deep crashed the process (SIGSEGV in the recursive
// reader or writer of SWI-Prolog, whose C-stack guard was off).
constexpr int kCrashingDepth = 20000;

// Each shape of a term nested kCrashingDepth deep: compound arguments,
// lists, parentheses, prefix operators.
std::vector<std::pair<std::string, std::string>> DeepTerms(int depth) {
  return {
      {"f", "p(" + Repeat("f(", depth) + "a" + Repeat(")", depth) + ")"},
      {"list", "p(" + Repeat("[", depth) + "a" + Repeat("]", depth) + ")"},
      {"parens", "p(" + Repeat("(", depth) + "a" + Repeat(")", depth) + ")"},
      {"prefix", "p(" + Repeat("- ", depth) + "a)"},
  };
}

TEST_F(BadInputTest, DeeplyNestedRuleIsAnErrorWithItsLine) {
  for (const auto& [shape, term] : DeepTerms(kCrashingDepth)) {
    const Error e = ExpectLoadError("deep_" + shape + ".pl",
                                    "d_ok :: true :> p.\n\n"
                                    "w_deep :: " +
                                        term + " -> q.\n",
                                    3, {"nest"});
    EXPECT_EQ(e.code, ErrorCode::kSyntax) << shape << ": " << e.message;
  }
  // The bound is 1000 levels: just beyond it is an error, at it a rule.
  ExpectLoadError("deep_1001.pl",
                  "w_deep :: true -> p(" + Repeat("f(", 1000) + "a" +
                      Repeat(")", 1000) + ").\n",
                  1, {"nested deeper than 1,000 levels"});
  const std::string at_bound =
      WriteRuleFile("deep_1000.pl", "w_deep :: true -> p(" + Repeat("f(", 999) +
                                        "a" + Repeat(")", 999) + ").\n");
  const auto loaded = TheEngine().LoadTheory({at_bound});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const auto result = TheEngine().ComputeExtension();
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->extension.literals.size(), 1u);
  EXPECT_EQ(result->extension.literals[0].size(), 2u + 3 * 999 + 1 + 1);
}

TEST_F(BadInputTest, DeeplyNestedObservationIsAnErrorAndTheEngineAnswers) {
  for (const auto& [shape, term] : DeepTerms(kCrashingDepth)) {
    const auto set = TheEngine().SetObservations({"ok", term});
    ASSERT_FALSE(set.ok()) << shape << " was accepted";
    EXPECT_EQ(set.error().code, ErrorCode::kSyntax) << set.error().message;
    EXPECT_TRUE(Contains(set.error().message, "nest")) << set.error().message;
    // The message shows the start of the literal, not all of it.
    EXPECT_LT(set.error().message.size(), 400u) << shape;
    ExpectGoodTheoryIntact();
  }
  const auto why = TheEngine().Explain(DeepTerms(kCrashingDepth)[0].second);
  EXPECT_FALSE(why.ok());
  const auto with =
      TheEngine().ComputeExtensionWith({DeepTerms(kCrashingDepth)[1].second});
  EXPECT_FALSE(with.ok());
  ExpectGoodTheoryIntact();
}

TEST_F(BadInputTest, LongIntegersAreAnErrorWithTheirLine) {
  // Reading an integer of 10^6 digits took minutes.
  const std::string digits = Repeat("7", 1000000);
  ExpectLoadError("long_integer.pl",
                  "d_ok :: true :> p.\nw_big :: n(" + digits + ") -> q.\n", 2,
                  {"more than 1,000 digits"});
  // Digit groups make one integer.
  ExpectLoadError(
      "grouped_integer.pl",
      "w_big :: n(" + Repeat("7", 600) + "_\n" + Repeat("7", 600) + ") -> q.\n",
      2, {"more than 1,000 digits"});
  const auto set = TheEngine().SetObservations({"n(" + digits + ")"});
  ASSERT_FALSE(set.ok());
  EXPECT_TRUE(Contains(set.error().message, "more than 1,000 digits"))
      << set.error().message;
  EXPECT_TRUE(
      TheEngine().SetObservations({"n(" + Repeat("7", 1000) + ")"}).ok());
}

// Arithmetic is not counted by the inference limit: 7 ^ 1000000000 ran
// for minutes and took a gigabyte.
TEST_F(BadInputTest, HugeArithmeticIsAResourceErrorNamingTheRule) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"w_pow", "w_pow :: data(b, B), X is B ^ 1000000000, X > 0 -> big.\n"},
      {"w_starstar", "w_starstar :: data(b, B), B ** 1000000000 > 0 -> big.\n"},
      {"w_shift",
       "w_shift :: data(b, B), X is B << 100000000, X > 0 -> big.\n"},
      {"w_nested",
       "w_nested :: data(b, B), X is 1 + (B ^ (B ^ 20)), X > 0 -> big.\n"},
      // The result of `is` is bounded too, as it can be an operand next.
      {"w_product",
       "w_product :: data(b, B), X is B * 10 ^ 999 * 10, Y is X * X, "
       "Y > 0 -> big.\n"},
  };
  for (const auto& [label, text] : cases) {
    const std::string path = WriteRuleFile(label + ".pl", text);
    ASSERT_TRUE(TheEngine().LoadTheory({path}).ok()) << label;
    ASSERT_TRUE(TheEngine().SetObservations({"data(b, 7)"}).ok());
    const auto result = TheEngine().ComputeExtension();
    ASSERT_FALSE(result.ok()) << label << " was computed";
    EXPECT_EQ(result.error().code, ErrorCode::kResource) << label;
    EXPECT_TRUE(Contains(result.error().message, "rule " + label))
        << result.error().message;
    EXPECT_TRUE(Contains(result.error().message, "1,000 digits"))
        << result.error().message;
  }
  // Within the bound, the same operators compute as before.
  const std::string path = WriteRuleFile(
      "small_pow.pl",
      "w_pow :: data(b, B), X is B ^ 3 + (1 << 4) + 2 ** 2, X =:= 363 -> "
      "ok.\n");
  ASSERT_TRUE(TheEngine().LoadTheory({path}).ok());
  ASSERT_TRUE(TheEngine().SetObservations({"data(b, 7)"}).ok());
  const auto result = TheEngine().ComputeExtension();
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->extension.Contains("ok"));
  ASSERT_TRUE(TheEngine().SetObservations({}).ok());
}

// A body of 1,000 literals took half a minute and 350 MB to load (the
// compiled triggers grow with the square of the body).
TEST_F(BadInputTest, LongBodiesAreAnError) {
  auto body = [](int n) {
    std::string text;
    for (int i = 0; i < n; ++i) {
      text += (i > 0 ? ", a" : "a") + std::to_string(i);
    }
    return text;
  };
  ExpectLoadError("long_body.pl",
                  "d_ok :: true :> p.\nw_long :: " + body(1000) + " -> c.\n", 2,
                  {"w_long", "a body of 1,000 literals and comparisons"});
  const std::string at_bound =
      WriteRuleFile("body_64.pl", "w_64 :: " + body(64) + " -> c.\n");
  EXPECT_TRUE(TheEngine().LoadTheory({at_bound}).ok());
}

// The deepest chain of premises and the number of derivations in a tree.
void Measure(const Derivation& d, int depth, int* deepest, int* nodes,
             bool* truncated) {
  *deepest = std::max(*deepest, depth);
  ++*nodes;
  *truncated = *truncated || d.truncated;
  for (const Derivation& p : d.premises) {
    Measure(p, depth + 1, deepest, nodes, truncated);
  }
}

// A chain of 100,000 rules gave a derivation as deep, which the recursive
// reader of the wrapper could not take (SIGSEGV); premises shared along a
// chain made a tree exponentially large.
TEST_F(BadInputTest, DerivationsAreCutDeepOrLarge) {
  std::string chain = "w_0 :: true -> p0.\n";
  for (int i = 0; i < 1500; ++i) {
    chain += "w_" + std::to_string(i + 1) + " :: p" + std::to_string(i) +
             " -> p" + std::to_string(i + 1) + ".\n";
  }
  chain += "w_bad :: p1500, x -> ~p0.\n";
  ASSERT_TRUE(TheEngine().LoadTheory({WriteRuleFile("chain.pl", chain)}).ok());
  auto why = TheEngine().Explain("p1500");
  ASSERT_TRUE(why.ok()) << why.error().message;
  int deepest = 0, nodes = 0;
  bool truncated = false;
  Measure(*why, 0, &deepest, &nodes, &truncated);
  EXPECT_EQ(deepest, 1000);
  EXPECT_TRUE(truncated);
  // The same bound holds for the derivations of a conflict.
  ASSERT_TRUE(TheEngine().SetObservations({"x"}).ok());
  auto conflict = TheEngine().ComputeExtension();
  ASSERT_TRUE(conflict.ok()) << conflict.error().message;
  ASSERT_TRUE(conflict->inconsistency.has_value());
  deepest = 0;
  nodes = 0;
  truncated = false;
  Measure(conflict->inconsistency->negative, 0, &deepest, &nodes, &truncated);
  EXPECT_LE(deepest, 1000);
  EXPECT_TRUE(truncated);
  ASSERT_TRUE(TheEngine().SetObservations({}).ok());

  // p(i+1) <- p(i), q(i) and q(i) <- p(i): the tree of p40 has some 10^8
  // nodes.
  std::string shared = "w_0 :: true -> p0.\n";
  for (int i = 0; i < 40; ++i) {
    const std::string n = std::to_string(i);
    const std::string next = std::to_string(i + 1);
    shared += "w_p" + next + " :: p" + n + ", q" + n + " -> p" + next + ".\n";
    shared += "w_q" + n + " :: p" + n + " -> q" + n + ".\n";
  }
  ASSERT_TRUE(
      TheEngine().LoadTheory({WriteRuleFile("shared.pl", shared)}).ok());
  auto wide = TheEngine().Explain("p40");
  ASSERT_TRUE(wide.ok()) << wide.error().message;
  deepest = 0;
  nodes = 0;
  truncated = false;
  Measure(*wide, 0, &deepest, &nodes, &truncated);
  EXPECT_LE(nodes, 10000 * 2 + 1);
  EXPECT_TRUE(truncated);
}

TEST_F(BadInputTest, HugeArithmeticInARuleWithoutLiteralsFailsTheLoad) {
  const std::string path = WriteRuleFile(
      "load_pow.pl", "w_now :: X is 7 ^ 1000000000, X > 0 -> big.\n");
  const auto loaded = TheEngine().LoadTheory({path});
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().code, ErrorCode::kResource);
  EXPECT_TRUE(Contains(loaded.error().message, "rule w_now"))
      << loaded.error().message;
  ExpectGoodTheoryIntact();
}

}  // namespace
}  // namespace nmr_deliberation::reasoning

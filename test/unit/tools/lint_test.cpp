// nmr_lint's checks (rules/nmr/lint.pl through Engine::Lint): for each
// check, one theory that triggers it and a corrected one that does not;
// the shipped AUV theory lints clean, every remaining finding allowed by a
// comment at its rule.
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/reasoning/engine.h"
#include "vocabulary.h"

namespace nmr_deliberation::tools {
namespace {

namespace fs = std::filesystem;
using reasoning::LintFinding;

const std::string kRoot = NMR_SOURCE_DIR;

class LintTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reasoning::EngineOptions options;
    options.nmr_dir = kRoot + "/rules/nmr";
    auto engine = reasoning::Engine::Create(options);
    ASSERT_TRUE(engine.ok()) << engine.error().message;
    engine_ = std::move(*engine).release();
    auto contract = contract::LoadContract(kRoot + "/config/contract/auv.yaml");
    ASSERT_TRUE(contract.ok()) << contract.error().message;
    auto domain = planning::ParseDomainFile(kRoot + "/pddl/auv_domain.pddl");
    ASSERT_TRUE(domain.ok()) << domain.error().message;
    vocabulary_ = ContractVocabulary(*contract);
    for (auto& term : DomainVocabulary(*domain)) vocabulary_.push_back(term);
  }
  static void TearDownTestSuite() {
    delete engine_;
    engine_ = nullptr;
  }

  // The findings for one theory written to a file of its own.
  std::vector<LintFinding> Lint(const std::string& text) {
    const fs::path file = fs::temp_directory_path() /
                          ("nmr_lint_test_" + std::to_string(::getpid()) + "_" +
                           std::to_string(counter_++) + ".pl");
    std::ofstream(file) << text;
    auto findings = engine_->Lint({file.string()}, vocabulary_);
    fs::remove(file);
    if (!findings.ok()) {
      ADD_FAILURE() << findings.error().message;
      return {};
    }
    return *findings;
  }

  // The checks that found something (not allowed ones).
  std::vector<std::string> Checks(const std::string& text) {
    std::vector<std::string> checks;
    for (const auto& f : Lint(text)) {
      if (f.severity != "allowed") checks.push_back(f.check);
    }
    return checks;
  }

  static reasoning::Engine* engine_;
  static std::vector<std::string> vocabulary_;
  int counter_ = 0;
};

reasoning::Engine* LintTest::engine_ = nullptr;
std::vector<std::string> LintTest::vocabulary_;

using Found = std::vector<std::string>;

TEST_F(LintTest, UnproducibleBodyLiteral) {
  const auto findings = Lint(
      "d_loc :: true :> localized.\n"
      "g_far :: ~localised -> ~goal(at(home)).\n");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].check, "unproducible");
  EXPECT_EQ(findings[0].severity, "error");
  EXPECT_EQ(findings[0].line, 2);
  EXPECT_EQ(findings[0].label, "g_far");
  EXPECT_NE(findings[0].message.find("~localised/0"), std::string::npos)
      << findings[0].message;
  EXPECT_EQ(Checks("d_loc :: true :> localized.\n"
                   "phi :: resource(gps, not_captured) -> ~localized.\n"
                   "g_far :: ~localized -> ~goal(at(home)).\n"),
            Found{});
}

TEST_F(LintTest, ResourceStateOutsideTheContract) {
  EXPECT_EQ(Checks("o_gps :: resource(gps, captued) -> do_safe(hold).\n"),
            Found{"unknown_state"});
  EXPECT_EQ(Checks("o_gps :: resource(gpss, captured) -> do_safe(hold).\n"),
            Found{"unknown_resource"});
  EXPECT_EQ(Checks("o_cam :: was(camera, broken) -> do_safe(hold).\n"),
            Found{"unknown_state"});
  EXPECT_EQ(Checks("o_gps :: resource(gps, captured) -> do_safe(hold).\n"
                   "o_place :: resource(place, t1_start) -> do_safe(hold).\n"
                   "o_any :: was(R, failure) -> do_safe(hold).\n"),
            Found{});
}

TEST_F(LintTest, SkillDatumStatusAndCauseOutsideTheContract) {
  EXPECT_EQ(Checks("a :: skill(fly, running) -> do_safe(hold).\n"),
            Found{"unknown_skill"});
  EXPECT_EQ(Checks("a :: succeeded(move_to(x)) -> do_safe(hold).\n"),
            Found{"unknown_skill"});
  EXPECT_EQ(Checks("a :: skill(dive, done) -> do_safe(hold).\n"),
            Found{"unknown_status"});
  EXPECT_EQ(Checks("a :: data(charge, B), B < 5 -> do_safe(hold).\n"),
            Found{"unknown_datum"});
  EXPECT_EQ(Checks("a :: data(battery, X, Y, Z) -> do_safe(hold).\n"),
            Found{"unknown_datum"});
  EXPECT_EQ(Checks("a :: decision_failure(crash) -> do_safe(hold).\n"),
            Found{"unknown_cause"});
  EXPECT_EQ(Checks("a :: skill(dive, running) -> do_safe(hold).\n"
                   "b :: failed(move_to(A, B)) -> do_safe(hold).\n"
                   "c :: data(battery, B), B < 5 -> do_safe(hold).\n"
                   "d :: data(position, X, Y, Z) -> do_safe(hold).\n"
                   "e :: decision_failure(unsolvable) -> do_safe(hold).\n"),
            Found{});
}

TEST_F(LintTest, ActionsAndGoals) {
  EXPECT_EQ(Checks("a :: resource(gps, captured) -> do_safe(fly).\n"),
            Found{"not_a_skill"});
  EXPECT_EQ(Checks("v :: next_action(dive(deep)) :> do_safe(dive).\n"),
            Found{"not_a_skill"});
  EXPECT_EQ(Checks("g :: true :> goal(at_home).\n"),
            Found{"goal_not_in_domain"});
  EXPECT_EQ(Checks("g :: true :> goal(at(home)).\n"
                   "v :: next_action(A) :> do_safe(A).\n"),
            Found{});
}

TEST_F(LintTest, ConclusionNobodyReads) {
  const auto findings = Lint("o :: resource(usbl, captured) -> usbl_fix.\n");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].check, "unread");
  EXPECT_EQ(findings[0].severity, "warning");
  // Read by a rule, an output of the cycle, a predicate of the domain.
  EXPECT_EQ(Checks("o :: resource(usbl, captured) -> usbl_fix.\n"
                   "s :: usbl_fix -> do_safe(hold).\n"
                   "p :: resource(vertical_mode, surface) -> on_surface.\n"),
            Found{});
}

TEST_F(LintTest, DefaultThatNeverApplies) {
  EXPECT_EQ(Checks("o :: resource(gps, captured) -> fix.\n"
                   "n :: resource(gps, not_captured) -> ~fix.\n"
                   "d :: fix, ~fix :> do_safe(hold).\n"),
            Found{"never_applies"});
  EXPECT_EQ(Checks("d :: data(battery, B), 1 > 2 :> do_safe(hold).\n"),
            Found{"never_applies"});
  EXPECT_EQ(Checks("o :: resource(gps, captured) -> fix.\n"
                   "d :: fix, data(battery, B), B > 2 :> do_safe(hold).\n"),
            Found{});
}

TEST_F(LintTest, DefaultThatIsAlwaysBlocked) {
  const auto findings = Lint(
      "d :: resource(camera, on), resource(gps, captured) :> "
      "do_safe(hold).\n"
      "w :: resource(camera, on) -> ~do_safe(hold).\n");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].check, "always_blocked");
  EXPECT_EQ(findings[0].label, "d");
  // The exception needs more than the default: it blocks some cases only.
  EXPECT_EQ(Checks("d :: resource(camera, on) :> do_safe(hold).\n"
                   "w :: resource(camera, on), resource(gps, captured) "
                   "-> ~do_safe(hold).\n"),
            Found{});
  // A fact that denies the consequent blocks it always.
  EXPECT_EQ(Checks("d :: resource(camera, on) :> do_safe(hold).\n"
                   "w :: true -> ~do_safe(hold).\n"),
            Found{"always_blocked"});
}

TEST_F(LintTest, TwoOrdersWithoutPrecedence) {
  EXPECT_EQ(Checks("a :: resource(motors, failure) -> do_safe(surface).\n"
                   "b :: resource(camera, failure) -> do_safe(go_home).\n"),
            Found{"do_safe_conflict"});
  // A precedence between them, or bodies that exclude each other.
  EXPECT_EQ(Checks("f :: true -> outranks(surface, go_home).\n"
                   "p :: do_safe(A), outranks(A, B) -> ~do_safe(B).\n"
                   "a :: resource(motors, failure) -> do_safe(surface).\n"
                   "b :: resource(camera, failure) -> do_safe(go_home).\n"),
            Found{});
  EXPECT_EQ(Checks("a :: resource(camera, on) -> do_safe(surface).\n"
                   "b :: resource(camera, failure) -> do_safe(go_home).\n"),
            Found{});
}

TEST_F(LintTest, CommentAllowsAFinding) {
  const auto findings = Lint(
      "% nmr_lint: allow(unread) shown by nmr_eval to the designer\n"
      "o :: resource(usbl, captured) -> usbl_fix.\n");
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].severity, "allowed");
  EXPECT_NE(findings[0].message.find("shown by nmr_eval to the designer"),
            std::string::npos)
      << findings[0].message;
  // An allowance names its check: it does not cover another one.
  EXPECT_EQ(Checks("% nmr_lint: allow(unread) no\n"
                   "o :: resource(usbl, captued) -> do_safe(hold).\n"),
            Found{"unknown_state"});
}

TEST_F(LintTest, ShippedTheoryLintsClean) {
  auto files = fs::directory_iterator(kRoot + "/rules/auv");
  std::vector<std::string> rules;
  for (const auto& entry : files) {
    if (entry.path().extension() == ".pl") rules.push_back(entry.path());
  }
  std::sort(rules.begin(), rules.end());
  auto findings = engine_->Lint(rules, vocabulary_);
  ASSERT_TRUE(findings.ok()) << findings.error().message;
  for (const auto& f : *findings) {
    EXPECT_EQ(f.severity, "allowed")
        << f.file << ":" << f.line << ": " << f.message;
  }
}

TEST_F(LintTest, FileThatDoesNotLoadIsAnError) {
  auto findings = engine_->Lint({kRoot + "/no/such/file.pl"}, vocabulary_);
  ASSERT_FALSE(findings.ok());
  EXPECT_EQ(findings.error().code, ErrorCode::kIo);
  EXPECT_NE(findings.error().message.find("no/such/file.pl"),
            std::string::npos);
}

}  // namespace
}  // namespace nmr_deliberation::tools

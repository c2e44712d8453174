// The PDDL parser: valid files, every error kind with its location, every
// ADL construct.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/pddl_writer.h"

namespace nmr_deliberation::planning {
namespace {

const std::string kData = std::string(NMR_SOURCE_DIR) + "/test/data/pddl/";

constexpr const char* kDomain = R"(
(define (domain d)
  (:requirements :strips :typing)
  (:types block - thing place)
  (:constants table - place)
  (:predicates (on ?b - block ?p - (either block place)) (clear ?x - thing))
  (:action put
    :parameters (?b - block ?p - place)
    :precondition (and (clear ?b))
    :effect (and (on ?b ?p) (not (clear ?b)))))
)";

Domain ParseOk(const std::string& text) {
  auto d = ParseDomain(text, "d.pddl");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.ok() ? *d : Domain{};
}

// The error of parsing `text` as a domain (or as a problem of kDomain).
Error DomainError(const std::string& text) {
  auto d = ParseDomain(text, "d.pddl");
  EXPECT_FALSE(d.ok());
  return d.ok() ? Error{ErrorCode::kInternal, ""} : d.error();
}
Error ProblemError(const std::string& text) {
  const Domain domain = ParseOk(kDomain);
  auto p = ParseProblem(text, "p.pddl", domain);
  EXPECT_FALSE(p.ok());
  return p.ok() ? Error{ErrorCode::kInternal, ""} : p.error();
}

TEST(PddlParserTest, ReadsTypesConstantsPredicatesAndActions) {
  const Domain d = ParseOk(kDomain);
  EXPECT_EQ(d.name, "d");
  // "thing" is declared implicitly, as the parent of "block".
  ASSERT_EQ(d.types.size(), 3u);
  for (const TypeDecl& t : d.types) {
    if (t.name == "block") {
      EXPECT_EQ(t.parents, std::vector<std::string>{"thing"});
    } else {
      EXPECT_TRUE(t.name == "thing" || t.name == "place") << t.name;
      EXPECT_EQ(t.parents, std::vector<std::string>{"object"});
    }
  }
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].types, std::vector<std::string>{"place"});
  const Predicate* on = d.FindPredicate("on");
  ASSERT_NE(on, nullptr);
  ASSERT_EQ(on->parameters.size(), 2u);
  EXPECT_EQ(on->parameters[0].name, "?b");
  EXPECT_EQ(on->parameters[1].types,
            (std::vector<std::string>{"block", "place"}));
  ASSERT_EQ(d.actions.size(), 1u);
  EXPECT_EQ(d.actions[0].effect.kind, EffectKind::kAnd);
  ASSERT_EQ(d.actions[0].effect.children.size(), 2u);
  EXPECT_EQ(d.actions[0].effect.children[1].kind, EffectKind::kDelete);
  EXPECT_EQ(d.actions[0].location.line, 7);
}

TEST(PddlParserTest, IsCaseInsensitiveAndSkipsCommentsInAnyLayout) {
  const Domain d = ParseOk(
      "; comment\n(DEFINE(DOMAIN Mixed);x\n(:PREDICATES(P ?X)(q))"
      "(:ACTION Act :PARAMETERS(?Y) :PRECONDITION(P ?y) :EFFECT(Q)))");
  EXPECT_EQ(d.name, "mixed");
  EXPECT_NE(d.FindPredicate("p"), nullptr);
  ASSERT_NE(d.FindAction("act"), nullptr);
  EXPECT_EQ(d.FindAction("act")->precondition.terms[0].name, "?y");
}

TEST(PddlParserTest, ReadsEveryAdlConstruct) {
  auto d = ParseDomainFile(kData + "adl/domain.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  const Action* toggle = d->FindAction("toggle-all");
  ASSERT_NE(toggle, nullptr);
  const Formula& pre = toggle->precondition;
  ASSERT_EQ(pre.kind, FormulaKind::kAnd);
  EXPECT_EQ(pre.children[1].kind, FormulaKind::kOr);
  EXPECT_EQ(pre.children[1].children[1].kind, FormulaKind::kExists);
  EXPECT_EQ(toggle->effect.kind, EffectKind::kForall);
  EXPECT_EQ(toggle->effect.children[0].kind, EffectKind::kWhen);
  EXPECT_EQ(toggle->effect.children[0].condition.children[1].kind,
            FormulaKind::kNot);
  const Formula& go = d->FindAction("go")->precondition;
  EXPECT_EQ(go.children[1].kind, FormulaKind::kNot);
  EXPECT_EQ(go.children[1].children[0].kind, FormulaKind::kEquals);
  EXPECT_EQ(go.children[2].kind, FormulaKind::kImply);
  auto p = ParseProblemFile(kData + "adl/problem.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->goal.children[2].kind, FormulaKind::kForall);
  EXPECT_EQ(p->init.size(), 8u);
  EXPECT_EQ(AllObjects(*d, *p).size(), 8u);  // main and seven objects
}

TEST(PddlParserTest, ParsesEveryShippedAndBenchmarkFile) {
  std::vector<std::string> domains = {"adl", "fork", "line"};
  for (const char* ipc :
       {"blocks", "childsnack-sat14-strips", "depot", "driverlog", "freecell",
        "grid", "gripper", "logistics00", "miconic", "rovers", "satellite",
        "zenotravel"}) {
    domains.push_back(std::string("ipc/") + ipc);
  }
  for (const std::string& dir : domains) {
    auto d = ParseDomainFile(kData + dir + "/domain.pddl");
    ASSERT_TRUE(d.ok()) << d.error().message;
  }
  auto auv =
      ParseDomainFile(std::string(NMR_SOURCE_DIR) + "/pddl/auv_domain.pddl");
  ASSERT_TRUE(auv.ok()) << auv.error().message;
  EXPECT_NE(auv->FindPredicate("at"), nullptr);
}

TEST(PddlParserTest, SyntaxErrorNamesFileLineColumnAndWhatWasExpected) {
  auto d = ParseDomainFile(kData + "errors/syntax_domain.pddl");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kSyntax);
  EXPECT_EQ(d.error().message,
            kData +
                "errors/syntax_domain.pddl:6:1: syntax error: expected ')' "
                "closing the list opened at line 3, column 3, found end of "
                "file");
  const Error e = DomainError(
      "(define (domain d)\n  (:predicates (p))\n"
      "  (:action a :parameters (?x)\n"
      "    :precondition (p) :effekt (p)))");
  EXPECT_EQ(e.code, ErrorCode::kSyntax);
  EXPECT_EQ(e.message,
            "d.pddl:4:23: syntax error: expected ':parameters', "
            "':precondition' or ':effect', found ':effekt'");
  EXPECT_EQ(DomainError("(define (problem d))").message,
            "d.pddl:1:9: syntax error: expected '(domain NAME)'");
}

TEST(PddlParserTest, UndeclaredPredicateTypeObjectAndParameter) {
  Error e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n"
      "(:action a :parameters (?x) :precondition (q ?x) :effect (p ?x)))");
  EXPECT_EQ(e.code, ErrorCode::kSemantic);
  EXPECT_EQ(e.message, "d.pddl:2:44: undeclared predicate 'q'");
  e = DomainError("(define (domain d) (:types a)\n(:predicates (p ?x - b)))");
  EXPECT_EQ(e.message, "d.pddl:2:22: undeclared type 'b'");
  e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n"
      "(:action a :parameters (?x) :precondition (p ?y) :effect (p ?x)))");
  EXPECT_EQ(e.message, "d.pddl:2:46: undeclared parameter '?y'");
  e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n"
      "(:action a :parameters () :precondition (p k) :effect (p k)))");
  EXPECT_EQ(e.message, "d.pddl:2:44: undeclared constant 'k'");
  auto p = ParseDomainFile(kData + "line/domain.pddl");
  ASSERT_TRUE(p.ok());
  auto bad = ParseProblemFile(kData + "errors/undeclared_problem.pddl", *p);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            kData +
                "errors/undeclared_problem.pddl:5:14: undeclared object "
                "'p9'");
  EXPECT_EQ(ProblemError("(define (problem p) (:domain d)\n"
                         "(:objects b1 - brick) (:init) (:goal (and)))")
                .message,
            "p.pddl:2:16: undeclared type 'brick'");
}

TEST(PddlParserTest, WrongArityUnsupportedRequirementAndWrongDomain) {
  Error e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n"
      "(:action a :parameters (?x) :precondition (p ?x ?x) :effect (p ?x)))");
  EXPECT_EQ(e.message,
            "d.pddl:2:43: predicate 'p' takes 1 argument(s), found 2");
  e = DomainError("(define (domain d)\n  (:requirements :strips :fluents))");
  EXPECT_EQ(e.code, ErrorCode::kSemantic);
  EXPECT_EQ(e.message, "d.pddl:2:26: unsupported requirement ':fluents'");
  e = DomainError("(define (domain d) (:functions (f)))");
  EXPECT_EQ(e.message, "d.pddl:1:20: unsupported domain section ':functions'");
  e = ProblemError("(define (problem p) (:domain other) (:goal (and)))");
  EXPECT_EQ(e.message,
            "p.pddl:1:30: problem is for domain 'other' but the domain file "
            "defines 'd'");
  e = ProblemError(
      "(define (problem p) (:domain d) (:objects b - block)\n"
      "(:init (clear b b)) (:goal (and)))");
  EXPECT_EQ(e.message,
            "p.pddl:2:8: predicate 'clear' takes 1 argument(s), found 2");
  e = ProblemError(
      "(define (problem p) (:domain d) (:init) (:goal (and))\n"
      " (:metric minimize (total-cost)))");
  EXPECT_EQ(e.message, "p.pddl:2:2: unsupported problem section ':metric'");
}

TEST(PddlParserTest, MissingFileIsAnIoError) {
  auto d = ParseDomainFile(kData + "no_such_file.pddl");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kIo);
  EXPECT_NE(d.error().message.find("no_such_file.pddl"), std::string::npos);
}

TEST(PddlParserTest, ToPddlPrintsFormulas) {
  auto d = ParseDomainFile(kData + "adl/domain.pddl");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(ToPddl(d->FindAction("go")->precondition),
            "(and (at ?from) (not (= ?from ?to)) (imply (not (connected ?from "
            "?to)) (connected ?to ?from)))");
}

}  // namespace
}  // namespace nmr_deliberation::planning

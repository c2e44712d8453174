// Hostile PDDL and plans: deep nesting, runaway groundings and
// validations, and declarations that used to be accepted without a word.
// Each must end with an error naming file and line, or within its bound.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/pddl_writer.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::planning {
namespace {

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string Objects(int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += " o" + std::to_string(i);
  return out;
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

constexpr const char* kLine = R"((define (domain line)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place))
  (:action move :parameters (?from ?to - place)
    :precondition (and (at ?from) (link ?from ?to))
    :effect (and (not (at ?from)) (at ?to))))
)";

// The walk problem of kLine with `goal` (on line 3).
std::string Walk(const std::string& goal) {
  return "(define (problem walk) (:domain line)\n"
         "  (:objects p0 p1 p2 - place) (:init (at p0) (link p0 p1))\n"
         "  (:goal " +
         goal + "))\n";
}

Error DomainError(const std::string& text) {
  auto d = ParseDomain(text, "d.pddl");
  EXPECT_FALSE(d.ok());
  return d.ok() ? Error{ErrorCode::kInternal, ""} : d.error();
}

Error ProblemError(const std::string& domain_text, const std::string& text) {
  auto d = ParseDomain(domain_text, "d.pddl");
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (!d.ok()) return Error{ErrorCode::kInternal, ""};
  auto p = ParseProblem(text, "p.pddl", *d);
  EXPECT_FALSE(p.ok());
  return p.ok() ? Error{ErrorCode::kInternal, ""} : p.error();
}

TEST(HostileInputTest, DeepNestingIsASyntaxErrorWithItsLine) {
  const std::string deep_and =
      Repeat("(and ", 20000) + "(at p1)" + Repeat(")", 20000);
  Error e = ProblemError(kLine, Walk(deep_and));
  EXPECT_EQ(e.code, ErrorCode::kSyntax);
  EXPECT_TRUE(Has(e.message, "p.pddl:3:"));
  EXPECT_TRUE(Has(e.message, "lists nested deeper than 1000 levels"));

  e = ProblemError(
      kLine, Walk(Repeat("(not ", 20001) + "(at p1)" + Repeat(")", 20001)));
  EXPECT_TRUE(Has(e.message, "p.pddl:3:")) << e.message;

  for (const char* part : {":precondition", ":effect"}) {
    const std::string domain =
        "(define (domain d) (:predicates (p))\n (:action a " +
        std::string(part) + " " + Repeat("(and ", 20000) + "(p)" +
        Repeat(")", 20000) + "))";
    e = DomainError(domain);
    EXPECT_TRUE(Has(e.message, "d.pddl:2:")) << e.message;
    EXPECT_TRUE(Has(e.message, "nested deeper")) << e.message;
  }

  // Bare lists, as deep as the s-expression tree's destructor failed on.
  for (int depth : {200000, 400000}) {
    e = DomainError(Repeat("(", depth) + Repeat(")", depth));
    EXPECT_EQ(e.message,
              "d.pddl:1:1001: syntax error: lists nested deeper than 1000 "
              "levels");
  }
}

TEST(HostileInputTest, NestingAtTheLimitIsParsedGroundedAndValidated) {
  // "(define" and "(:goal" are levels 1 and 2: 997 connectives and the atom
  // make 1000.
  const std::string goal = Repeat("(or ", 997) + "(at p1)" + Repeat(")", 997);
  auto d = ParseDomain(kLine, "d.pddl");
  ASSERT_TRUE(d.ok());
  auto p = ParseProblem(Walk(goal), "p.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto g = Ground(*d, *p);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(g->task.goal.size(), 1u);
  auto plan = ParsePlan("(move p0 p1)\n", "plan");
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(ValidatePlan(*d, *p, *plan).valid);
  EXPECT_EQ(ToPddl(p->goal).size(), 4 * 997 + 7 + 997);
  // One level more is an error.
  const Error e = ProblemError(
      kLine, Walk(Repeat("(or ", 998) + "(at p1)" + Repeat(")", 998)));
  EXPECT_TRUE(Has(e.message, "nested deeper than 1000")) << e.message;
}

TEST(HostileInputTest, TooManyVariablesInScopeAreAnError) {
  std::string params;
  for (int i = 0; i < 300; ++i) params += " ?x" + std::to_string(i);
  Error e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (" +
      params + ") :effect (p ?x0)))");
  EXPECT_EQ(e.message, "d.pddl:2:25: more than 256 variables in scope");
  // Nested quantifiers, one variable each.
  std::string goal;
  for (int i = 0; i < 300; ++i)
    goal += "(forall (?y" + std::to_string(i) + ") ";
  goal += "(at p0)" + Repeat(")", 300);
  e = ProblemError(kLine, Walk(goal));
  EXPECT_TRUE(Has(e.message, "p.pddl:3:")) << e.message;
  EXPECT_TRUE(Has(e.message, "more than 256 variables in scope"));
}

TEST(HostileInputTest, CyclicTypesAreAnError) {
  Error e = DomainError("(define (domain d)\n (:types a - b\n b - a))");
  EXPECT_EQ(e.code, ErrorCode::kSemantic);
  EXPECT_EQ(e.message, "d.pddl:3:2: cyclic types: a - b - a");
  e = DomainError("(define (domain d) (:types a - a))");
  EXPECT_EQ(e.message, "d.pddl:1:28: cyclic types: a - a");
  e = DomainError(
      "(define (domain d) (:types t - object a - b b - c c - (either t a)))");
  EXPECT_TRUE(Has(e.message, "cyclic types: a - b - c - a")) << e.message;
  // A deep but acyclic hierarchy is fine.
  std::string chain;
  for (int i = 0; i < 5000; ++i) {
    chain += " t" + std::to_string(i) + " - t" + std::to_string(i + 1);
  }
  EXPECT_TRUE(
      ParseDomain("(define (domain d) (:types" + chain + "))", "d").ok());
}

TEST(HostileInputTest, DuplicateDeclarationsAreAnError) {
  Error e = DomainError("(define (domain d)\n (:types t\n t))");
  EXPECT_EQ(e.message, "d.pddl:3:2: type 't' declared twice (first at line 2)");
  e = DomainError("(define (domain d) (:types a - b a - c))");
  EXPECT_TRUE(Has(e.message, "type 'a' declared twice")) << e.message;
  e = DomainError("(define (domain d) (:types a) (:types a))");
  EXPECT_TRUE(Has(e.message, "type 'a' declared twice")) << e.message;
  e = DomainError("(define (domain d) (:constants c\n c))");
  EXPECT_EQ(e.message,
            "d.pddl:2:2: constant 'c' declared twice (first at line 1)");
  e = DomainError(
      "(define (domain d) (:predicates (p ?x ?y))\n (:action a :parameters "
      "(?x\n ?x) :effect (p ?x ?x)))");
  EXPECT_EQ(e.message,
            "d.pddl:3:2: parameter '?x' declared twice (first at line 2)");
  e = ProblemError(kLine, Walk("(forall (?a ?a) (at ?a))"));
  EXPECT_TRUE(Has(e.message, "p.pddl:3:"));
  EXPECT_TRUE(Has(e.message, "variable '?a' declared twice")) << e.message;
  e = DomainError(
      "(define (domain d) (:predicates (p ?x))\n (:action a :effect "
      "(forall (?y ?y) (p ?y))))");
  EXPECT_TRUE(Has(e.message, "variable '?y' declared twice")) << e.message;

  e = ProblemError(kLine,
                   "(define (problem walk) (:domain line)\n (:objects p0 - "
                   "place\n p0 - place) (:goal (at p0)))");
  EXPECT_EQ(e.message,
            "p.pddl:3:2: object 'p0' declared twice (first at line 2)");
  e = ProblemError(kLine,
                   "(define (problem walk) (:domain line)\n (:objects p0 - "
                   "place)\n (:objects p0) (:goal (at p0)))");
  EXPECT_TRUE(Has(e.message, "p.pddl:3:12: object 'p0' declared twice"))
      << e.message;
  // A predicate's parameters are only counted: IPC's logistics declares
  // "(in ?obj ?obj)".
  EXPECT_TRUE(
      ParseDomain("(define (domain d) (:predicates (in ?o ?o)))", "d").ok());
}

TEST(HostileInputTest, PlanLinesThatAreNotOneStepAreAnError) {
  auto plan = ParsePlan("(move p0 p1)\ngarbage here\n(move p1 p2)\n", "plan");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().message,
            "plan:2: expected a plan step '(ACTION ARG ...)', found 'garbage "
            "here'");
  plan = ParsePlan("(move p0 p1) (move p1 p2)\n", "plan");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().message,
            "plan:1: expected one plan step a line, found '(move p1 p2)' "
            "after it");
  plan = ParsePlan("; a comment\n\n(move (p0) p1)\n", "plan");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().message,
            "plan:3: expected names in the plan step, found '('");
  plan = ParsePlan("0: move p0 p1\n", "plan");
  ASSERT_FALSE(plan.ok());
  EXPECT_TRUE(Has(plan.error().message, "plan:1:")) << plan.error().message;
  // Numbered steps and comments are steps and comments.
  plan = ParsePlan("0: (move p0 p1) ; first\n1: (MOVE p1 p2)\n", "plan");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan->size(), 2u);
  EXPECT_EQ((*plan)[1].action, "move");
  EXPECT_EQ((*plan)[1].line, 2);
  // In FF's output, FF's other lines are no steps.
  plan = ParsePlan(
      "ff: found legal plan as follows\n\nstep    0: MOVE P0 P1\n        1: "
      "MOVE P1 P2\n     \n\ntime spent:    0.00 seconds\n",
      "plan");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->size(), 2u);
}

// One action of two parameters over 10,000 objects: 10^8 ground actions.
constexpr const char* kPairs = R"((define (domain d)
  (:predicates (p ?x ?y) (q))
  (:action a :parameters (?x ?y) :precondition (q) :effect (p ?x ?y))))";

// A goal of 100^6 cases, each TRUE: no normal form grows, only time.
std::string ForallProblem() {
  return "(define (problem q) (:domain d) (:objects" + Objects(100) +
         ")\n (:init (q)) (:goal (forall (?a ?b ?c ?d ?e ?f) (or (= ?a ?b) "
         "(not (= ?a ?b))))))";
}

TEST(HostileInputTest, GroundingStopsAtItsMemoryBound) {
  auto d = ParseDomain(kPairs, "d.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = ParseProblem("(define (problem r) (:domain d) (:objects" +
                            Objects(10000) + ") (:init (q)) (:goal (p o1 o2)))",
                        "p.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  GroundingLimits limits;
  limits.max_bytes = size_t{32} << 20;
  auto g = Ground(*d, *p, limits);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().code, ErrorCode::kResource);
  EXPECT_TRUE(Has(g.error().message,
                  "p.pddl: grounding needs more than 32 MiB of memory"))
      << g.error().message;
}

TEST(HostileInputTest, GroundingAndValidationStopAtTheirTimeLimit) {
  auto d = ParseDomain(kPairs, "d.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = ParseProblem(ForallProblem(), "p.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  GroundingLimits limits;
  limits.time_limit_seconds = 0.05;
  auto g = Ground(*d, *p, limits);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().code, ErrorCode::kTimeout);
  EXPECT_TRUE(
      Has(g.error().message, "p.pddl: time limit reached while grounding"))
      << g.error().message;

  ValidationLimits validation;
  validation.time_limit_seconds = 0.05;
  const PlanCheck check = ValidatePlan(*d, *p, {}, validation);
  EXPECT_FALSE(check.valid);
  EXPECT_TRUE(check.timed_out);
  EXPECT_EQ(check.message,
            "validation stopped at the goal: time limit reached");
}

TEST(HostileInputTest, ValidationBoundsTheAtomsOfOneStep) {
  auto d = ParseDomain(
      "(define (domain d) (:predicates (p ?a ?b ?c))\n (:action a :effect "
      "(forall (?a ?b ?c) (p ?a ?b ?c))))",
      "d.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = ParseProblem("(define (problem q) (:domain d) (:objects" +
                            Objects(20) + ") (:goal (p o1 o2 o3)))",
                        "p.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto plan = ParsePlan("(a)\n", "plan");
  ASSERT_TRUE(plan.ok());
  ValidationLimits limits;
  limits.max_effect_atoms = 1000;
  PlanCheck check = ValidatePlan(*d, *p, *plan, limits);
  EXPECT_FALSE(check.valid);
  EXPECT_FALSE(check.timed_out);
  EXPECT_EQ(check.message,
            "step 0 (a) (line 1): effects of more than 1000 atoms");
  // 8000 atoms are within the default bound.
  EXPECT_TRUE(ValidatePlan(*d, *p, *plan).valid);
}

}  // namespace
}  // namespace nmr_deliberation::planning

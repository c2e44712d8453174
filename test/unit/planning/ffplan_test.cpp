// The plan validator and the ffplan command line: output texts and exit
// codes of every case.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/ffplan.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::planning {
namespace {

const std::string kData = std::string(NMR_SOURCE_DIR) + "/test/data/pddl/";

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string ReadAll(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0)
    s.append(buffer, n);
  std::fclose(f);
  return s;
}

Outcome Ffplan(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"ffplan"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  Outcome r;
  r.code = RunFfplan(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = ReadAll(out);
  r.err = ReadAll(err);
  return r;
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ValidatorTest, ReadsFfOutputAndChecksIt) {
  // FF 2.3's own output on gripper p01 (test/data/pddl/ff-output).
  auto text = ReadTextFile(kData + "ff-output/found_plan.txt");
  ASSERT_TRUE(text.ok());
  auto plan = ParsePlan(*text, "found_plan.txt");
  ASSERT_TRUE(plan.ok());
  ASSERT_EQ(plan->size(), 11u);
  EXPECT_EQ((*plan)[0].action, "pick");
  EXPECT_EQ((*plan)[0].args,
            (std::vector<std::string>{"ball4", "rooma", "left"}));
  EXPECT_EQ((*plan)[10].line, 34);
  auto d = ParseDomainFile(kData + "ipc/gripper/domain.pddl");
  auto p = ParseProblemFile(kData + "ipc/gripper/p01.pddl", *d);
  ASSERT_TRUE(d.ok() && p.ok());
  EXPECT_TRUE(ValidatePlan(*d, *p, *plan).valid);
  plan->pop_back();
  const PlanCheck short_plan = ValidatePlan(*d, *p, *plan);
  EXPECT_FALSE(short_plan.valid);
  EXPECT_EQ(short_plan.failed_step, 10);
  EXPECT_EQ(short_plan.message,
            "after the last step (10 steps): goal not satisfied: (at ball1 "
            "roomb)");
  // FF's empty plan ("step " and nothing else).
  auto empty = ParsePlan(*ReadTextFile(kData + "ff-output/true.txt"), "t");
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
}

TEST(ValidatorTest, NamesTheFailingStepAndPrecondition) {
  auto d = ParseDomainFile(kData + "line/domain.pddl");
  auto p = ParseProblemFile(kData + "line/walk.pddl", *d);
  ASSERT_TRUE(d.ok() && p.ok());
  auto plan = ParsePlan("(move p0 p1)\n(move p2 p3)\n", "plan");
  ASSERT_TRUE(plan.ok());
  PlanCheck c = ValidatePlan(*d, *p, *plan);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.failed_step, 1);
  EXPECT_EQ(c.message,
            "step 1 (move p2 p3) (line 2): precondition not satisfied: (at "
            "p2)");
  c = ValidatePlan(*d, *p, *ParsePlan("(fly p0 p3)", "plan"));
  EXPECT_EQ(c.message,
            "step 0 (fly p0 p3) (line 1): no action 'fly' in the "
            "domain");
  c = ValidatePlan(*d, *p, *ParsePlan("(move p0)", "plan"));
  EXPECT_EQ(c.message,
            "step 0 (move p0) (line 1): action 'move' takes 2 "
            "argument(s), found 1");
  c = ValidatePlan(*d, *p, *ParsePlan("0: (MOVE P0 P7)", "plan"));
  EXPECT_EQ(c.message, "step 0 (move p0 p7) (line 1): no object 'p7'");
  auto bad = ParsePlan("(move p0 p1\n", "plan");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "plan:1: expected ')' closing the plan step");
}

TEST(ValidatorTest, EvaluatesAdlSemantics) {
  auto d = ParseDomainFile(kData + "adl/domain.pddl");
  auto p = ParseProblemFile(kData + "adl/problem.pddl", *d);
  ASSERT_TRUE(d.ok() && p.ok());
  auto plan = ParsePlan("(go r1 r2)\n(flip s2 r2)\n(toggle-all r2)\n", "p");
  EXPECT_TRUE(ValidatePlan(*d, *p, *plan).valid);
  // Without the switch on, neither (on main) nor (exists ...) holds.
  plan = ParsePlan("(go r1 r2)\n(toggle-all r2)\n", "p");
  const PlanCheck c = ValidatePlan(*d, *p, *plan);
  EXPECT_EQ(c.message,
            "step 1 (toggle-all r2) (line 2): precondition not satisfied: (or "
            "(on main) (exists (?s - switch) (and (in ?s r2) (on ?s))))");
  // (imply (not (connected r1 r3)) (connected r3 r1)) is false.
  plan = ParsePlan("(go r1 r3)\n", "p");
  EXPECT_EQ(ValidatePlan(*d, *p, *plan).failed_step, 0);
}

// ValidatePlan on the plan of `text`, one "(action arg ...)" a line.
PlanCheck ValidatePlanText(const Domain& domain, const Problem& problem,
                           const std::string& text) {
  auto steps = ParsePlan(text, "plan");
  EXPECT_TRUE(steps.ok()) << steps.error().message;
  if (!steps.ok()) return {};
  return ValidatePlan(domain, problem, *steps);
}

// A diamond (e is a d, d is a b and a c, both are an a) and a chain of 70
// types (more types than one 64-bit word of the validator's type sets).
TEST(ValidatorTest, ChecksTypesThroughADiamondAndADeepHierarchy) {
  std::string chain = "t0 - object";
  for (int i = 1; i <= 70; ++i) {
    chain += " t" + std::to_string(i) + " - t" + std::to_string(i - 1);
  }
  auto d = ParseDomain(
      "(define (domain types) (:requirements :typing)\n"
      " (:types a - object b c - a d - (either b c) e - d other " +
          chain +
          ")\n"
          " (:predicates (used ?x - object))\n"
          " (:action use :parameters (?x - a) :effect (used ?x))\n"
          " (:action pick :parameters (?y - c) :effect (used ?y))\n"
          " (:action top :parameters (?t - t0) :effect (used ?t))\n"
          " (:action bottom :parameters (?t - t70) :effect (used ?t)))",
      "types.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = ParseProblem(
      "(define (problem p) (:domain types)\n"
      " (:objects o1 - e o2 - b o3 - other deep - t70 shallow - t0)\n"
      " (:goal (and (forall (?v - d) (used ?v))"
      " (exists (?w - c) (used ?w)))))",
      "p.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto check = [&](const std::string& plan) {
    return ValidatePlanText(*d, *p, plan);
  };
  EXPECT_TRUE(check("(use o1)").valid);
  EXPECT_TRUE(check("(pick o1)").valid);
  EXPECT_TRUE(check("(use o2)\n(pick o1)\n(top deep)\n(bottom deep)").valid);
  EXPECT_EQ(check("(pick o2)").message,
            "step 0 (pick o2) (line 1): object 'o2' is not of the type of "
            "parameter ?y");
  EXPECT_EQ(check("(use o3)").message,
            "step 0 (use o3) (line 1): object 'o3' is not of the type of "
            "parameter ?x");
  EXPECT_EQ(check("(bottom shallow)").message,
            "step 0 (bottom shallow) (line 1): object 'shallow' is not of "
            "the type of parameter ?t");
  EXPECT_EQ(check("(top o1)").message,
            "step 0 (top o1) (line 1): object 'o1' is not of the type of "
            "parameter ?t");
  // o2 is an a but not a d: the forall holds without it.
  EXPECT_EQ(check("(use o2)").message,
            "after the last step (1 steps): goal not satisfied: (used o1)");
}

// The same plans over a state of a few facts among 8^4 possible ones and
// among 40^4 (the validator's bitset, then its set of tuples).
TEST(ValidatorTest, SameVerdictsOnFewAndOnManyPossibleFacts) {
  auto d = ParseDomain(
      "(define (domain quad) (:requirements :negative-preconditions)\n"
      " (:predicates (p ?a ?b ?c ?d))\n"
      " (:action set :parameters (?a ?b ?c ?d)\n"
      "  :precondition (not (p ?a ?b ?c ?d)) :effect (p ?a ?b ?c ?d))\n"
      " (:action unset :parameters (?a ?b ?c ?d)\n"
      "  :precondition (p ?a ?b ?c ?d) :effect (not (p ?a ?b ?c ?d))))",
      "quad.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  for (int objects : {8, 40}) {
    SCOPED_TRACE(objects);
    std::string names;
    for (int i = 1; i <= objects; ++i) names += " o" + std::to_string(i);
    auto p =
        ParseProblem("(define (problem q) (:domain quad) (:objects" + names +
                         ") (:init (p o8 o7 o6 o5))\n"
                         " (:goal (and (p o1 o2 o3 o4) (p o4 o3 o2 o1)"
                         " (not (p o8 o7 o6 o5)))))",
                     "q.pddl", *d);
    ASSERT_TRUE(p.ok()) << p.error().message;
    auto check = [&](const std::string& plan) {
      return ValidatePlanText(*d, *p, plan);
    };
    EXPECT_TRUE(check("(set o1 o2 o3 o4)\n(set o4 o3 o2 o1)\n"
                      "(unset o8 o7 o6 o5)")
                    .valid);
    EXPECT_EQ(check("(set o1 o2 o3 o4)\n(set o1 o2 o3 o4)").message,
              "step 1 (set o1 o2 o3 o4) (line 2): precondition not "
              "satisfied: (not (p o1 o2 o3 o4))");
    EXPECT_EQ(check("(unset o5 o6 o7 o8)").message,
              "step 0 (unset o5 o6 o7 o8) (line 1): precondition not "
              "satisfied: (p o5 o6 o7 o8)");
    EXPECT_EQ(check("(set o1 o2 o3 o4)\n(set o4 o3 o2 o1)").message,
              "after the last step (2 steps): goal not satisfied: (not (p o8 "
              "o7 o6 o5))");
  }
}

// One validator checks many problems of its domain; a problem's objects,
// state and goal do not leak into the next check.
TEST(ValidatorTest, APreparedDomainChecksProblemAfterProblem) {
  auto d = ParseDomainFile(kData + "line/domain.pddl");
  ASSERT_TRUE(d.ok());
  auto p = ParseProblemFile(kData + "line/walk.pddl", *d);
  ASSERT_TRUE(p.ok());
  const PlanValidator validator(std::make_shared<const Domain>(*d));
  auto plan = ParsePlan("(move p0 p1)\n(move p1 p2)\n(move p2 p3)\n", "plan");
  ASSERT_TRUE(plan.ok());
  const PlanCheck first = validator.Check(*p, *plan);
  EXPECT_TRUE(first.valid) << first.message;
  Problem other = *p;
  other.init.clear();
  other.objects.pop_back();  // island
  const PlanCheck second = validator.Check(other, *plan);
  EXPECT_EQ(second.message,
            "step 0 (move p0 p1) (line 1): precondition not satisfied: (at "
            "p0)");
  EXPECT_EQ(
      validator.Check(other, *ParsePlan("(plant island)", "plan")).message,
      "step 0 (plant island) (line 1): no object 'island'");
  EXPECT_TRUE(validator.Check(*p, *plan).valid);
}

TEST(FfplanTest, PrintsAPlanAsFfDoes) {
  const Outcome r = Ffplan({"-o", kData + "ipc/gripper/domain.pddl", "-f",
                            kData + "ipc/gripper/p01.pddl"});
  EXPECT_EQ(r.code, kExitPlan);
  // Eleven steps as FF finds them (FF moves the balls in another order).
  EXPECT_TRUE(Has(r.out,
                  "\n\nCueing down from goal distance:    9 into "
                  "depth [1]\n                                   8 "));
  EXPECT_TRUE(Has(r.out,
                  "\nff: found legal plan as follows\n\nstep    0: "
                  "PICK BALL1 ROOMA LEFT\n        1: PICK BALL2 ROOMA "
                  "RIGHT\n        2: MOVE ROOMA ROOMB\n"));
  EXPECT_TRUE(Has(r.out,
                  "\n       10: DROP BALL4 ROOMB RIGHT\n     \n\n"
                  "time spent: "));
  EXPECT_TRUE(Has(r.out, "yielding 20 facts and 36 actions"));
  EXPECT_TRUE(Has(r.out, "seconds searching, evaluating "));
  EXPECT_TRUE(Has(r.out, "seconds total time"));
  EXPECT_TRUE(r.err.empty());
}

TEST(FfplanTest, TrivialGoals) {
  Outcome r = Ffplan({"-o", kData + "line/domain.pddl", "-f",
                      kData + "line/static_true.pddl"});
  EXPECT_EQ(r.code, kExitPlan);
  EXPECT_TRUE(Has(r.out,
                  "ff: goal can be simplified to TRUE. The empty plan "
                  "solves it\n"));
  r = Ffplan({"-o", kData + "fork/domain.pddl", "-f",
              kData + "fork/initially_true.pddl"});
  EXPECT_EQ(r.code, kExitPlan);
  EXPECT_TRUE(Has(r.out, "ff: found legal plan as follows\n\nstep \n\ntime"));
}

TEST(FfplanTest, UnsolvableProblems) {
  Outcome r = Ffplan({"-o", kData + "fork/domain.pddl", "-f",
                      kData + "fork/unreachable.pddl"});
  EXPECT_EQ(r.code, kExitUnsolvable);
  EXPECT_TRUE(Has(r.out,
                  "ff: goal can be simplified to FALSE. No plan will "
                  "solve it\n"));
  r = Ffplan(
      {"-o", kData + "fork/domain.pddl", "-f", kData + "fork/unsolvable.pddl"});
  EXPECT_EQ(r.code, kExitUnsolvable);
  EXPECT_TRUE(Has(r.out, "Enforced Hill-climbing failed !"));
  EXPECT_TRUE(Has(r.out,
                  "best first search space empty! problem proven "
                  "unsolvable.\n"));
  EXPECT_FALSE(Has(r.out, "found legal plan"));
  r = Ffplan({"-P", "0", "-o", kData + "fork/domain.pddl", "-f",
              kData + "fork/unsolvable.pddl", "-B", "wastar"});
  EXPECT_EQ(r.code, kExitUnsolvable);
  r = Ffplan({"-E", "-o", kData + "fork/domain.pddl", "-f",
              kData + "fork/unsolvable.pddl"});
  EXPECT_EQ(r.code, kExitUnsolvable);
  EXPECT_FALSE(Has(r.out, "Hill-climbing"));
}

TEST(FfplanTest, SearchFlags) {
  // -G keeps the state added-goal deletion drops: painting first, then again
  // (paint/domain.pddl; all goals at once, -A, or the agenda hides it).
  const std::string paint = kData + "paint/";
  Outcome r =
      Ffplan({"-A", "-o", paint + "domain.pddl", "-f", paint + "chair.pddl"});
  EXPECT_EQ(r.code, kExitPlan);
  EXPECT_TRUE(Has(r.out, "step    0: SAND\n")) << r.out;
  EXPECT_TRUE(Has(r.out, "        3: PAINT\n")) << r.out;
  r = Ffplan(
      {"-A", "-G", "-o", paint + "domain.pddl", "-f", paint + "chair.pddl"});
  EXPECT_EQ(r.code, kExitPlan);
  EXPECT_TRUE(Has(r.out, "step    0: PAINT\n")) << r.out;
  EXPECT_TRUE(Has(r.out, "        4: PAINT\n")) << r.out;

  // -S: best-first search without symmetry pruning evaluates more states on
  // gripper p01, whose balls are interchangeable.
  const auto evaluated = [](const std::string& out) {
    const std::string key = "seconds searching, evaluating ";
    const std::size_t at = out.find(key);
    return at == std::string::npos
               ? -1L
               : std::strtol(out.c_str() + at + key.size(), nullptr, 10);
  };
  const std::vector<std::string> gripper = {"-E",
                                            "-B",
                                            "wastar",
                                            "-o",
                                            kData + "ipc/gripper/domain.pddl",
                                            "-f",
                                            kData + "ipc/gripper/p01.pddl"};
  const Outcome pruned = Ffplan(gripper);
  std::vector<std::string> plain_args = gripper;
  plain_args.push_back("-S");
  const Outcome plain = Ffplan(plain_args);
  EXPECT_EQ(pruned.code, kExitPlan);
  EXPECT_EQ(plain.code, kExitPlan);
  EXPECT_GT(evaluated(pruned.out), 0) << pruned.out;
  EXPECT_GT(evaluated(plain.out), evaluated(pruned.out)) << plain.out;
}

TEST(FfplanTest, TimeLimit) {
  const Outcome r =
      Ffplan({"-o", kData + "ipc/childsnack-sat14-strips/domain.pddl", "-f",
              kData + "ipc/childsnack-sat14-strips/p01.pddl", "-t", "1e-6"});
  EXPECT_EQ(r.code, kExitTimeout);
  EXPECT_TRUE(Has(r.out, "ff: time limit of 1e-06 seconds reached"));
}

TEST(FfplanTest, ParseErrorsGoToStderrWithTheirLocation) {
  Outcome r = Ffplan({"-o", kData + "errors/syntax_domain.pddl", "-f",
                      kData + "line/walk.pddl"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_EQ(r.err, kData +
                       "errors/syntax_domain.pddl:6:1: syntax error: "
                       "expected ')' closing the list opened at line 3, "
                       "column 3, found end of file\n");
  r = Ffplan({"-o", kData + "line/domain.pddl", "-f",
              kData + "errors/undeclared_problem.pddl"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_TRUE(Has(r.err,
                  "undeclared_problem.pddl:5:14: undeclared object "
                  "'p9'"));
  r = Ffplan({"-o", kData + "missing.pddl", "-f", kData + "line/walk.pddl"});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_TRUE(Has(r.err, "cannot open file"));
}

TEST(FfplanTest, UsageErrors) {
  EXPECT_EQ(Ffplan({}).code, kExitUsage);
  EXPECT_EQ(Ffplan({"-o", "d.pddl"}).code, kExitUsage);
  EXPECT_EQ(Ffplan({"-o", "d", "-f", "p", "-t", "soon"}).code, kExitUsage);
  EXPECT_EQ(Ffplan({"-o", "d", "-f", "p", "-x"}).code, kExitUsage);
  EXPECT_EQ(Ffplan({"--validate", "d", "p"}).code, kExitUsage);
  EXPECT_EQ(Ffplan({"-o", "d", "-f", "p", "-P", "-1"}).code, kExitUsage);
  const Outcome r = Ffplan({"-B", "dfs"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_TRUE(Has(r.err, "usage: ffplan -o DOMAIN -f PROBLEM"));
}

TEST(FfplanTest, ValidateExitCodes) {
  Outcome r = Ffplan({"--validate", kData + "ipc/gripper/domain.pddl",
                      kData + "ipc/gripper/p01.pddl",
                      kData + "ff-output/found_plan.txt"});
  EXPECT_EQ(r.code, kExitPlan);
  EXPECT_EQ(r.out, "plan valid: 11 steps\n");
  r = Ffplan({"--validate", kData + "line/domain.pddl",
              kData + "line/walk.pddl", kData + "errors/walk_bad_plan.txt"});
  EXPECT_EQ(r.code, kExitPlanInvalid);
  EXPECT_EQ(r.out,
            "plan invalid: step 1 (move p2 p3) (line 3): precondition "
            "not satisfied: (at p2)\n");
  r = Ffplan({"--validate", kData + "line/domain.pddl",
              kData + "line/walk.pddl", kData + "errors/walk_short_plan.txt"});
  EXPECT_EQ(r.code, kExitPlanInvalid);
  EXPECT_TRUE(Has(r.out, "goal not satisfied: (at p3)"));
  r = Ffplan({"--validate", kData + "line/domain.pddl",
              kData + "line/walk.pddl", kData + "no_plan.txt"});
  EXPECT_EQ(r.code, kExitInputError);
}

// A file in a fresh folder of its own under $TMPDIR or /tmp.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmp != nullptr ? tmp : "/tmp") + "/ffplan_test.XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) return "";
  std::string path = pattern + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return "";
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  return path;
}

std::string Objects(int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += " o" + std::to_string(i);
  return out;
}

constexpr const char* kPairsDomain =
    "(define (domain d) (:predicates (p ?x ?y) (q))\n"
    " (:action a :parameters (?x ?y) :precondition (q) :effect (p ?x ?y)))\n";

TEST(FfplanTest, TimeLimitBoundsGroundingAndValidation) {
  const std::string domain = WriteTemp("d.pddl", kPairsDomain);
  // 100^6 cases of a goal that is always TRUE: only time grows.
  const std::string problem = WriteTemp(
      "p.pddl", "(define (problem q) (:domain d) (:objects" + Objects(100) +
                    ")\n (:init (q)) (:goal (forall (?a ?b ?c ?d ?e ?f) (or "
                    "(= ?a ?b) (not (= ?a ?b))))))\n");
  Outcome r = Ffplan({"-o", domain, "-f", problem, "-t", "0.1"});
  EXPECT_EQ(r.code, kExitTimeout);
  EXPECT_TRUE(Has(r.out, "ff: time limit of 0.1 seconds reached")) << r.out;
  EXPECT_TRUE(Has(r.err, problem + ": time limit reached while grounding"))
      << r.err;
  const std::string plan = WriteTemp("plan", "(a o1 o2)\n");
  r = Ffplan({"-t", "0.1", "--validate", domain, problem, plan});
  EXPECT_EQ(r.code, kExitTimeout);
  EXPECT_EQ(r.err, "ff: validation stopped at the goal: time limit reached\n");
}

TEST(FfplanTest, GroundingMemoryBound) {
  const std::string domain = WriteTemp("d.pddl", kPairsDomain);
  const std::string problem = WriteTemp(
      "p.pddl", "(define (problem r) (:domain d) (:objects" + Objects(10000) +
                    ") (:init (q)) (:goal (p o1 o2)))\n");
  const Outcome r = Ffplan({"-o", domain, "-f", problem, "-M", "16"});
  EXPECT_EQ(r.code, kExitInternal);
  EXPECT_TRUE(Has(r.err, problem + ": grounding needs more than 16 MiB"))
      << r.err;
  EXPECT_EQ(Ffplan({"-o", domain, "-f", problem, "-M", "0"}).code, kExitUsage);
}

TEST(FfplanTest, ValidateNamesALineItCannotRead) {
  for (const char* text : {"(move p0 p1)\ngarbage\n(move p1 p2)\n",
                           "(move p0 p1) (move p1 p2)\n(move p2 p3)\n"}) {
    const std::string plan = WriteTemp("plan.txt", text);
    const Outcome r = Ffplan({"--validate", kData + "line/domain.pddl",
                              kData + "line/walk.pddl", plan});
    EXPECT_EQ(r.code, kExitInputError);
    EXPECT_TRUE(Has(r.err, plan + ":")) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
}  // namespace nmr_deliberation::planning

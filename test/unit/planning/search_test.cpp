// Search: the two smallest problems of every IPC domain, each plan checked
// by the independent validator; unsolvable problems recognised; symmetry
// pruning; added-goal deletion and plans without repeated states in
// hill-climbing.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/search.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::planning {
namespace {

const std::string kData = std::string(NMR_SOURCE_DIR) + "/test/data/pddl/";

struct Solved {
  GroundingOutcome outcome = GroundingOutcome::kTask;
  Task task;
  SearchResult result;
  PlanCheck check;
  std::vector<std::string> steps;  // the plan's action names, in order
};

Solved SolveParsed(const Expected<Domain>& d, const Expected<Problem>& p,
                   const SearchOptions& options) {
  Solved s;
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (!d.ok()) return s;
  EXPECT_TRUE(p.ok()) << p.error().message;
  if (!p.ok()) return s;
  auto g = Ground(*d, *p);
  EXPECT_TRUE(g.ok()) << g.error().message;
  if (!g.ok()) return s;
  s.outcome = g->outcome;
  if (g->outcome != GroundingOutcome::kTask) return s;
  s.task = std::move(g->task);
  s.result = Search(s.task, options);
  if (s.result.outcome == SearchOutcome::kPlan) {
    std::vector<PlanStep> plan;
    for (int a : s.result.plan) {
      if (s.task.IsArtificial(a)) continue;
      const GroundAction& ga = s.task.actions[a];
      PlanStep step;
      step.action = s.task.schema_names[ga.schema];
      for (int o : ga.args) step.args.push_back(s.task.objects[o]);
      plan.push_back(step);
      s.steps.push_back(s.task.ActionPddl(a));
    }
    s.check = ValidatePlan(*d, *p, plan);
  }
  return s;
}

Solved Solve(const std::string& domain_file, const std::string& problem_file,
             const SearchOptions& options) {
  const Expected<Domain> d = ParseDomainFile(kData + domain_file);
  if (!d.ok()) return SolveParsed(d, Unexpected(d.error()), options);
  return SolveParsed(d, ParseProblemFile(kData + problem_file, *d), options);
}

// The number of states the plan visits twice, the initial state included.
int RepeatedStates(const Task& task, const std::vector<int>& plan) {
  std::vector<int> state = task.init;
  std::set<std::vector<int>> seen{state};
  int repeated = 0;
  for (int a : plan) {
    EXPECT_TRUE(ApplyAction(task, a, &state)) << task.ActionPddl(a);
    repeated += !seen.insert(state).second;
  }
  return repeated;
}

class IpcTest : public ::testing::TestWithParam<std::string> {};

TEST_P(IpcTest, SolvesTheTwoSmallestProblemsWithValidPlans) {
  for (const char* problem : {"p01", "p02"}) {
    const std::string dir = "ipc/" + GetParam() + "/";
    const Solved s =
        Solve(dir + "domain.pddl", dir + problem + ".pddl", SearchOptions{});
    ASSERT_EQ(s.outcome, GroundingOutcome::kTask);
    ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan) << problem;
    EXPECT_TRUE(s.check.valid) << problem << ": " << s.check.message;
    EXPECT_GT(s.result.evaluated_states, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Domains, IpcTest,
                         // childsnack: hill-climbing fails and best-first
                         // search needs its symmetry pruning (FF 2.3 solves
                         // none of these).
                         ::testing::Values("blocks", "childsnack-sat14-strips",
                                           "depot", "driverlog", "freecell",
                                           "grid", "gripper", "logistics00",
                                           "miconic", "rovers", "satellite",
                                           "zenotravel"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(SearchTest, SymmetryPruningSavesStatesAndCanBeTurnedOff) {
  // Best-first search only, on problems with interchangeable objects (the
  // balls of gripper, three directions of satellite p02): pruning symmetric
  // states evaluates fewer of them; without pruning the search is FF's and
  // finds a plan too.
  struct Case {
    BestFirstKind kind;
    const char* domain;
    const char* problem;
  };
  for (const Case& c :
       {Case{BestFirstKind::kWeightedAStar, "gripper", "p01"},
        Case{BestFirstKind::kGreedyHelpful, "satellite", "p02"}}) {
    SearchOptions pruned;
    pruned.hill_climbing = false;
    pruned.best_first = c.kind;
    SearchOptions plain = pruned;
    plain.symmetry_pruning = false;
    const std::string dir = std::string("ipc/") + c.domain + "/";
    const std::string problem = dir + c.problem + ".pddl";
    const Solved with = Solve(dir + "domain.pddl", problem, pruned);
    const Solved without = Solve(dir + "domain.pddl", problem, plain);
    ASSERT_EQ(with.result.outcome, SearchOutcome::kPlan) << problem;
    ASSERT_EQ(without.result.outcome, SearchOutcome::kPlan) << problem;
    EXPECT_TRUE(with.check.valid) << with.check.message;
    EXPECT_TRUE(without.check.valid) << without.check.message;
    EXPECT_LT(with.result.evaluated_states, without.result.evaluated_states)
        << problem;
  }
}

TEST(SearchTest, ChildsnackNeedsTheCompleteSearch) {
  // What the IPC test relies on: hill-climbing runs into a dead end (a
  // gluten-free portion spent on a sandwich for a child who needs none),
  // and the best-first search with symmetry pruning solves the problem,
  // also when it runs alone (FF's -E).
  const std::string dir = "ipc/childsnack-sat14-strips/";
  const Solved s =
      Solve(dir + "domain.pddl", dir + "p01.pddl", SearchOptions{});
  ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.result.hill_climbing_failed);
  EXPECT_TRUE(s.check.valid) << s.check.message;
  SearchOptions best_first_only;
  best_first_only.hill_climbing = false;
  for (const char* problem : {"p01", "p02"}) {
    const Solved b =
        Solve(dir + "domain.pddl", dir + problem + ".pddl", best_first_only);
    ASSERT_EQ(b.result.outcome, SearchOutcome::kPlan) << problem;
    EXPECT_TRUE(b.check.valid) << problem << ": " << b.check.message;
  }
}

TEST(SearchTest, BestFirstOnlyAndFfsWeightedAStarAlsoSolve) {
  SearchOptions best_first_only;
  best_first_only.hill_climbing = false;
  Solved s =
      Solve("ipc/gripper/domain.pddl", "ipc/gripper/p02.pddl", best_first_only);
  EXPECT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.check.valid) << s.check.message;
  best_first_only.best_first = BestFirstKind::kWeightedAStar;
  s = Solve("ipc/blocks/domain.pddl", "ipc/blocks/p02.pddl", best_first_only);
  EXPECT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.check.valid) << s.check.message;
  SearchOptions no_agenda;
  no_agenda.goal_agenda = false;
  s = Solve("ipc/logistics00/domain.pddl", "ipc/logistics00/p01.pddl",
            no_agenda);
  EXPECT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.check.valid) << s.check.message;
}

TEST(SearchTest, PlateauLimitHandsWidePlateausToBestFirstSearch) {
  // blocks p02: hill-climbing meets plateaus; with a limit of one state it
  // gives up at the first and best-first search finds the plan.
  SearchOptions options;
  options.plateau_limit = 1;
  const Solved s =
      Solve("ipc/blocks/domain.pddl", "ipc/blocks/p02.pddl", options);
  ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.result.hill_climbing_failed);
  EXPECT_TRUE(s.check.valid) << s.check.message;
}

// Paint a chair and finish it: finishing needs it sanded, and sanding
// removes the paint (and leaves it wet). Painting first brings h_FF from 3 to
// 2, but the relaxed plan from there sands, deleting the goal just painted.
// The files are in test/data/pddl/paint/.
const char kPaintDomain[] = "paint/domain.pddl";
const char kPaintProblem[] = "paint/chair.pddl";

TEST(SearchTest, AddedGoalDeletionDropsAGoalAchievedTooEarly) {
  // All goals at once (FF's goal agenda would put finishing first and hide
  // the case). Hill-climbing with added-goal deletion drops the painted
  // state and climbs through sanding instead: 4 steps, paint last. Without
  // it, hill-climbing paints first and must paint again: 5 steps.
  SearchOptions options;
  options.goal_agenda = false;
  const Solved with = Solve(kPaintDomain, kPaintProblem, options);
  ASSERT_EQ(with.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(with.check.valid) << with.check.message;
  EXPECT_FALSE(with.result.hill_climbing_failed);
  EXPECT_GE(with.result.added_goal_pruned, 1);
  EXPECT_EQ(with.steps, (std::vector<std::string>{"(sand)", "(dry-off)",
                                                  "(finish)", "(paint)"}));

  options.added_goal_deletion = false;
  const Solved without = Solve(kPaintDomain, kPaintProblem, options);
  ASSERT_EQ(without.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(without.check.valid) << without.check.message;
  EXPECT_FALSE(without.result.hill_climbing_failed);
  EXPECT_EQ(without.result.added_goal_pruned, 0);
  ASSERT_FALSE(without.steps.empty());
  EXPECT_EQ(without.steps.front(), "(paint)");
  EXPECT_EQ(without.steps.size(), 5u);
  EXPECT_GT(without.result.evaluated_states, with.result.evaluated_states);

  // The agenda orders the goals itself; nothing to drop, the same plan.
  const Solved agenda = Solve(kPaintDomain, kPaintProblem, SearchOptions{});
  ASSERT_EQ(agenda.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(agenda.check.valid) << agenda.check.message;
  EXPECT_EQ(agenda.steps.size(), 4u);
}

TEST(SearchTest, HillClimbingPlansVisitNoStateTwice) {
  // blocks p02: a climb can lead back to a state the plan passed before
  // (its first four steps used to be pick-up d, stack d c, unstack d c,
  // put-down d); as FF, the plan is cut back to that state. FF 2.3's plans
  // for p01 and p02 have 6 and 12 steps, and so have these.
  for (const auto& [problem, length] :
       {std::pair<const char*, size_t>{"p01", 6}, {"p02", 12}}) {
    for (bool added_goal_deletion : {true, false}) {
      SearchOptions options;
      options.added_goal_deletion = added_goal_deletion;
      const Solved s =
          Solve("ipc/blocks/domain.pddl",
                std::string("ipc/blocks/") + problem + ".pddl", options);
      ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan) << problem;
      EXPECT_FALSE(s.result.hill_climbing_failed) << problem;
      EXPECT_TRUE(s.check.valid) << problem << ": " << s.check.message;
      EXPECT_EQ(RepeatedStates(s.task, s.result.plan), 0) << problem;
      if (added_goal_deletion) {
        EXPECT_EQ(s.steps.size(), length) << problem;
      }
    }
  }
}

TEST(SearchTest, AdlProblemSolvedAndValidated) {
  const Solved s =
      Solve("adl/domain.pddl", "adl/problem.pddl", SearchOptions{});
  ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.check.valid) << s.check.message;
}

TEST(SearchTest, OnlyCompleteSearchProvesTheForkUnsolvable) {
  for (BestFirstKind kind :
       {BestFirstKind::kGreedyHelpful, BestFirstKind::kWeightedAStar}) {
    SearchOptions options;
    options.best_first = kind;
    const Solved s = Solve("fork/domain.pddl", "fork/unsolvable.pddl", options);
    ASSERT_EQ(s.outcome, GroundingOutcome::kTask);  // relaxed solvable
    EXPECT_EQ(s.result.outcome, SearchOutcome::kUnsolvable);
    EXPECT_TRUE(s.result.hill_climbing_failed);
  }
  EXPECT_EQ(Solve("fork/domain.pddl", "fork/unreachable.pddl", SearchOptions{})
                .outcome,
            GroundingOutcome::kGoalFalse);
}

TEST(SearchTest, GoalTrueInTheInitialStateGivesTheEmptyPlan) {
  const Solved s =
      Solve("fork/domain.pddl", "fork/initially_true.pddl", SearchOptions{});
  ASSERT_EQ(s.result.outcome, SearchOutcome::kPlan);
  EXPECT_TRUE(s.result.plan.empty());
  EXPECT_TRUE(s.check.valid);
}

TEST(SearchTest, TimeLimitStopsTheSearch) {
  SearchOptions options;
  options.time_limit_seconds = 1e-6;
  const Solved s = Solve("ipc/childsnack-sat14-strips/domain.pddl",
                         "ipc/childsnack-sat14-strips/p01.pddl", options);
  EXPECT_EQ(s.result.outcome, SearchOutcome::kTimeout);
}

}  // namespace
}  // namespace nmr_deliberation::planning

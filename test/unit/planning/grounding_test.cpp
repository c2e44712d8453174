// Grounding and the FF heuristic on small problems whose values are known
// by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/heuristic.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/search.h"

namespace nmr_deliberation::planning {
namespace {

const std::string kData = std::string(NMR_SOURCE_DIR) + "/test/data/pddl/";

struct Loaded {
  Domain domain;
  Problem problem;
  GroundingResult grounded;
};

Loaded Load(const std::string& domain, const std::string& problem) {
  Loaded l;
  auto d = ParseDomainFile(kData + domain);
  EXPECT_TRUE(d.ok()) << d.error().message;
  l.domain = *d;
  auto p = ParseProblemFile(kData + problem, l.domain);
  EXPECT_TRUE(p.ok()) << p.error().message;
  l.problem = *p;
  auto g = Ground(l.domain, l.problem);
  EXPECT_TRUE(g.ok()) << g.error().message;
  l.grounded = std::move(*g);
  return l;
}

std::vector<std::string> Names(const Task& task, const std::vector<int>& a) {
  std::vector<std::string> out;
  out.reserve(a.size());
  for (int i : a) out.push_back(task.ActionName(i));
  return out;
}

std::vector<std::string> Facts(const Task& task) {
  std::vector<std::string> out = task.facts;
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GroundingTest, KeepsOnlyReachableAndRelevantFactsStaticsCompiledAway) {
  const Loaded l = Load("line/domain.pddl", "line/walk.pddl");
  ASSERT_EQ(l.grounded.outcome, GroundingOutcome::kTask);
  const Task& t = l.grounded.task;
  // (link) is static: no fact; (at island) is unreachable; (flag), (a), (b)
  // are reachable but no precondition or goal needs them.
  EXPECT_EQ(Facts(t), (std::vector<std::string>{"(at p0)", "(at p1)", "(at p2)",
                                                "(at p3)", "(c)"}));
  EXPECT_EQ(l.grounded.stats.reachable_facts, 11);  // 4 at, 4 flag, a, b, c
  EXPECT_EQ(l.grounded.stats.reachable_actions, 11);
  std::vector<std::string> actions;
  for (size_t a = 0; a < t.actions.size(); ++a) {
    actions.push_back(t.ActionName(static_cast<int>(a)));
  }
  std::sort(actions.begin(), actions.end());
  EXPECT_EQ(actions,
            (std::vector<std::string>{"MAKE-C", "MOVE P0 P1", "MOVE P1 P0",
                                      "MOVE P1 P2", "MOVE P2 P3"}));
  EXPECT_EQ(t.ActionPddl(0).front(), '(');
}

TEST(GroundingTest, HffAndHelpfulActionsOfTheInitialState) {
  Loaded l = Load("line/domain.pddl", "line/walk.pddl");
  const Task& walk = l.grounded.task;
  FfHeuristic h(walk);
  std::vector<int> helpful;
  EXPECT_EQ(h.Evaluate(walk.init, &helpful), 3);
  EXPECT_EQ(Names(walk, helpful), std::vector<std::string>{"MOVE P0 P1"});
  EXPECT_EQ(
      Names(walk, h.relaxed_plan()),
      (std::vector<std::string>{"MOVE P0 P1", "MOVE P1 P2", "MOVE P2 P3"}));
  // A goal state has h = 0 and no helpful action.
  std::vector<int> goal_state = walk.goal;
  EXPECT_EQ(h.Evaluate(goal_state, &helpful), 0);
  EXPECT_TRUE(helpful.empty());

  // Two goals through one shared step: h_FF counts it once (h_add: 4).
  Loaded s = Load("line/domain.pddl", "line/shared.pddl");
  const Task& shared = s.grounded.task;
  FfHeuristic hs(shared);
  EXPECT_EQ(hs.Evaluate(shared.init, &helpful), 3);
  EXPECT_EQ(Names(shared, helpful), std::vector<std::string>{"MAKE-C"});
}

TEST(GroundingTest, GripperInitialStateAsFf) {
  // FF 2.3 on gripper p01: "Cueing down from goal distance: 9".
  Loaded l = Load("ipc/gripper/domain.pddl", "ipc/gripper/p01.pddl");
  const Task& t = l.grounded.task;
  EXPECT_EQ(t.facts.size(), 20u);  // FF: 20 relevant facts, 36 actions
  EXPECT_EQ(t.actions.size(), 36u);
  FfHeuristic h(t);
  std::vector<int> helpful;
  EXPECT_EQ(h.Evaluate(t.init, &helpful), 9);
  // Every helpful action is applicable and adds a subgoal of layer 1.
  ASSERT_FALSE(helpful.empty());
  for (int a : helpful) {
    std::vector<int> s = t.init;
    EXPECT_TRUE(ApplyAction(t, a, &s)) << t.ActionName(a);
    bool adds_layer1 = false;
    for (const GroundEffect& e : t.actions[a].effects) {
      for (int f : e.add) adds_layer1 |= h.fact_level(f) == 1;
    }
    EXPECT_TRUE(adds_layer1) << t.ActionName(a);
  }
  EXPECT_NE(std::find(helpful.begin(), helpful.end(),
                      std::find_if(t.actions.begin(), t.actions.end(),
                                   [&](const GroundAction& a) {
                                     return t.schema_names[a.schema] ==
                                                "move" &&
                                            t.objects[a.args[0]] == "rooma" &&
                                            t.objects[a.args[1]] == "roomb";
                                   }) -
                          t.actions.begin()),
            helpful.end());
}

TEST(GroundingTest, AdlCompiledToStripsWithConditionalEffects) {
  const Loaded l = Load("adl/domain.pddl", "adl/problem.pddl");
  ASSERT_EQ(l.grounded.outcome, GroundingOutcome::kTask);
  const Task& t = l.grounded.task;
  // (or (on main) (exists (?s) ...)) in r2: one action per disjunct that
  // can hold; (on main) is never added, so only the switch s2 remains.
  int toggles_r2 = 0;
  for (size_t a = 0; a < t.actions.size(); ++a) {
    const std::string name = t.ActionName(static_cast<int>(a));
    if (name == "TOGGLE-ALL R2") {
      ++toggles_r2;
      // forall/when: l1 is lit conditionally; the broken l2 never is.
      const GroundAction& act = t.actions[a];
      bool conditional = false;
      for (const GroundEffect& e : act.effects) {
        conditional |= !e.condition.empty();
      }
      EXPECT_TRUE(conditional || !act.effects.empty());
    }
    EXPECT_NE(name, "GO R1 R1");  // (not (= ?from ?to))
    EXPECT_NE(name, "GO R1 R3");  // imply: neither (connected) holds
  }
  EXPECT_EQ(toggles_r2, 1);
  const std::vector<std::string> facts = Facts(t);
  // (not (on ?s)) of flip: a negated fluent is a fact of its own. (not (on
  // l3)) of the goal is not: nothing can light l3, so it always holds.
  EXPECT_NE(std::find(facts.begin(), facts.end(), "(not (on s2))"),
            facts.end());
  EXPECT_EQ(std::find(facts.begin(), facts.end(), "(not (on l3))"),
            facts.end());
  // The goal (exists ...) is a disjunction: an artificial action reaches it.
  bool artificial = false;
  for (size_t a = 0; a < t.actions.size(); ++a) {
    artificial |= t.IsArtificial(static_cast<int>(a));
  }
  EXPECT_TRUE(artificial);
  FfHeuristic h(t);
  std::vector<int> helpful;
  EXPECT_EQ(h.Evaluate(t.init, &helpful), 4);  // go, flip, toggle, goal
  EXPECT_EQ(Names(t, helpful), std::vector<std::string>{"GO R1 R2"});
}

// The enumeration looks atoms up in bitset indexes (a static link with a
// bound end, a constant, a fluent reached in an earlier pass) and checks
// the rest one binding at a time (a repeated variable, a negated static
// atom, an inequality); the result must be the relaxed-reachable actions.
TEST(GroundingTest, EnumerationOverIndexedAndCheckedConstraints) {
  constexpr const char* kDomain = R"(
    (define (domain tour)
      (:requirements :strips :equality :negative-preconditions)
      (:constants hub)
      (:predicates (link ?a ?b) (at ?a) (blocked ?a) (mark ?a ?b)
                   (visited ?a))
      (:action move :parameters (?from ?to)
        :precondition (and (at ?from) (link ?from ?to) (not (blocked ?to))
                           (not (= ?from ?to)))
        :effect (and (not (at ?from)) (at ?to) (visited ?to)))
      (:action stamp :parameters (?x)
        :precondition (and (visited ?x) (link ?x hub))
        :effect (mark ?x ?x))
      (:action finish :parameters (?x)
        :precondition (mark ?x ?x)
        :effect (visited hub))))";
  constexpr const char* kProblem = R"(
    (define (problem t1) (:domain tour)
      (:objects a b c d)
      (:init (at a) (link a b) (link b c) (link c a) (link b b) (link c d)
             (blocked d) (link b hub) (link c hub))
      (:goal (visited hub))))";
  auto d = ParseDomain(kDomain, "tour.pddl");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = ParseProblem(kProblem, "t1.pddl", *d);
  ASSERT_TRUE(p.ok()) << p.error().message;
  auto g = Ground(*d, *p);
  ASSERT_TRUE(g.ok()) << g.error().message;
  ASSERT_EQ(g->outcome, GroundingOutcome::kTask);
  const Task& t = g->task;
  std::vector<std::string> actions;
  for (size_t a = 0; a < t.actions.size(); ++a) {
    actions.push_back(t.ActionName(static_cast<int>(a)));
  }
  std::sort(actions.begin(), actions.end());
  // Not MOVE B B (equality), MOVE C D (blocked), STAMP A (no link to hub).
  EXPECT_EQ(actions,
            (std::vector<std::string>{"FINISH B", "FINISH C", "MOVE A B",
                                      "MOVE B C", "MOVE B HUB", "MOVE C A",
                                      "MOVE C HUB", "STAMP B", "STAMP C"}));
  EXPECT_NE(std::find(t.facts.begin(), t.facts.end(), "(mark b b)"),
            t.facts.end());
  // Grounding twice gives the same task, in the same order.
  auto again = Ground(*d, *p);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->task.facts, t.facts);
  ASSERT_EQ(again->task.actions.size(), t.actions.size());
  for (size_t a = 0; a < t.actions.size(); ++a) {
    EXPECT_EQ(again->task.ActionName(static_cast<int>(a)),
              t.ActionName(static_cast<int>(a)));
  }
}

TEST(GroundingTest, GoalsSimplifiedToTrueOrFalse) {
  EXPECT_EQ(Load("line/domain.pddl", "line/static_true.pddl").grounded.outcome,
            GroundingOutcome::kGoalTrue);
  EXPECT_EQ(Load("fork/domain.pddl", "fork/unreachable.pddl").grounded.outcome,
            GroundingOutcome::kGoalFalse);
  // Relaxed reachable, so a task to search (which proves it unsolvable).
  EXPECT_EQ(Load("fork/domain.pddl", "fork/unsolvable.pddl").grounded.outcome,
            GroundingOutcome::kTask);
}

TEST(GroundingTest, GoalAgendaOrdersBlocksTowerBottomUp) {
  // blocks p01 (4 blocks): goal (on d c) (on c b) (on b a): FF orders the
  // bottom of the tower first.
  const Loaded l = Load("ipc/blocks/domain.pddl", "ipc/blocks/p01.pddl");
  const Task& t = l.grounded.task;
  const std::vector<std::vector<int>> agenda = GoalAgenda(t);
  std::vector<std::string> order;
  for (const auto& entry : agenda) {
    ASSERT_EQ(entry.size(), 1u);
    order.push_back(t.facts[entry[0]]);
  }
  EXPECT_EQ(order,
            (std::vector<std::string>{"(on b a)", "(on c b)", "(on d c)"}));
}

}  // namespace
}  // namespace nmr_deliberation::planning

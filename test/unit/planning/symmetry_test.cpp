// Object symmetry: the classes found on small hand-made tasks (including
// objects that look alike but are not interchangeable), canonical states,
// pruning of symmetric actions, and the classes of the childsnack problems
// the search relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/symmetry.h"

namespace nmr_deliberation::planning {
namespace {

// A gripper with typed balls, rooms and grippers; `rest` names a constant.
constexpr const char* kDomain = R"(
(define (domain grip)
  (:requirements :typing)
  (:types ball room gripper)
  (:constants home - room)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room)
               (free ?g - gripper) (carry ?b - ball ?g - gripper)
               (rested))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g))))
  (:action drop :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g))))
  (:action rest :parameters ()
    :precondition (at-robby home)
    :effect (rested)))
)";

// Paths s -> u1 -> v1 and s -> u2 -> v2: u1 and u2 occur alike (one road
// in, one out), and so do v1 and v2, but neither pair can be swapped alone.
constexpr const char* kRoadsDomain = R"(
(define (domain roads)
  (:requirements :typing)
  (:types node)
  (:predicates (road ?a ?b - node) (at ?n - node))
  (:action go :parameters (?a ?b - node)
    :precondition (and (road ?a ?b) (at ?a))
    :effect (and (at ?b) (not (at ?a)))))
)";

struct Grounded {
  Task task;
  bool ok = false;
};

Grounded GroundText(const char* domain_text, const std::string& problem_text) {
  Grounded g;
  auto d = ParseDomain(domain_text, "domain.pddl");
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (!d.ok()) return g;
  auto p = ParseProblem(problem_text, "problem.pddl", *d);
  EXPECT_TRUE(p.ok()) << p.error().message;
  if (!p.ok()) return g;
  auto r = Ground(*d, *p);
  EXPECT_TRUE(r.ok()) << r.error().message;
  if (!r.ok()) return g;
  EXPECT_EQ(r->outcome, GroundingOutcome::kTask);
  g.task = r->task;
  g.ok = r->outcome == GroundingOutcome::kTask;
  return g;
}

// A gripper problem with three balls in room a; `goal` is its goal.
std::string GripperProblem(const std::string& goal) {
  return R"(
(define (problem p) (:domain grip)
  (:objects b1 b2 b3 - ball a b c - room left right - gripper)
  (:init (at-robby a) (at b1 a) (at b2 a) (at b3 a)
         (free left) (free right))
  (:goal )" +
         goal + "))";
}

// The state given by fact names, as a bitset over the task's facts.
std::vector<uint64_t> State(const Task& task,
                            const std::vector<std::string>& facts) {
  std::vector<uint64_t> bits((task.facts.size() + 63) / 64, 0);
  for (const std::string& name : facts) {
    const auto it = std::find(task.facts.begin(), task.facts.end(), name);
    EXPECT_NE(it, task.facts.end()) << name;
    if (it == task.facts.end()) continue;
    const size_t f = static_cast<size_t>(it - task.facts.begin());
    bits[f >> 6] |= uint64_t{1} << (f & 63);
  }
  return bits;
}

std::vector<uint64_t> Key(ObjectSymmetry* symmetry, const Task& task,
                          const std::vector<std::string>& facts) {
  const std::vector<uint64_t> bits = State(task, facts);
  std::vector<uint64_t> key(bits.size(), 0);
  symmetry->Canonical(bits.data(), key.data());
  return key;
}

int Count(const std::vector<uint64_t>& bits) {
  int n = 0;
  for (uint64_t w : bits) n += __builtin_popcountll(w);
  return n;
}

TEST(SymmetryTest, BallsAndGrippersAreInterchangeableTheGoalRoomIsNot) {
  const Grounded g = GroundText(
      kDomain, GripperProblem("(and (at b1 b) (at b2 b) (at b3 b))"));
  ASSERT_TRUE(g.ok);
  // b is in the goal, a holds the robot and the balls. `rest` is of no use
  // for this goal, so the grounding drops it: in the task searched, the
  // constant home is a room like c.
  EXPECT_EQ(ObjectSymmetry(g.task).Describe(),
            "{home c} {b1 b2 b3} {left right}");
}

TEST(SymmetryTest, EmptyRoomsAreInterchangeableButNotWithAConstant) {
  // With (rested) the goal, `rest` matters and names home.
  const Grounded g = GroundText(kDomain, GripperProblem("(rested)"));
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(ObjectSymmetry(g.task).Describe(), "{b1 b2 b3} {b c} {left right}");
}

TEST(SymmetryTest, ABallNamedInTheGoalKeepsItsName) {
  const Grounded g = GroundText(kDomain, GripperProblem("(at b1 b)"));
  ASSERT_TRUE(g.ok);
  EXPECT_EQ(ObjectSymmetry(g.task).Describe(), "{home c} {b2 b3} {left right}");
}

TEST(SymmetryTest, ObjectsThatOccurAlikeAreNotSwappedUnlessTheTaskAllows) {
  // u1 and u2 each have a road in and a road out, as do v1 and v2, but
  // swapping u1 with u2 alone would need a road u2 -> v1.
  const Grounded g = GroundText(kRoadsDomain, R"(
(define (problem p) (:domain roads)
  (:objects s u1 u2 v1 v2 w - node)
  (:init (at s) (road s u1) (road u1 v1) (road v1 w)
                (road s u2) (road u2 v2) (road v2 w))
  (:goal (at w))))");
  ASSERT_TRUE(g.ok);
  EXPECT_TRUE(ObjectSymmetry(g.task).classes().empty())
      << ObjectSymmetry(g.task).Describe();
}

TEST(SymmetryTest, SymmetricStatesShareTheirCanonicalKeyOthersDoNot) {
  const Grounded g = GroundText(
      kDomain, GripperProblem("(and (at b1 b) (at b2 b) (at b3 b))"));
  ASSERT_TRUE(g.ok);
  const Task& t = g.task;
  ObjectSymmetry symmetry(t);
  ASSERT_EQ(symmetry.classes().size(), 3u);
  const std::vector<uint64_t> one_moved =
      Key(&symmetry, t,
          {"(at-robby a)", "(at b1 b)", "(at b2 a)", "(at b3 a)", "(free left)",
           "(free right)"});
  EXPECT_EQ(one_moved, Key(&symmetry, t,
                           {"(at-robby a)", "(at b3 b)", "(at b1 a)",
                            "(at b2 a)", "(free left)", "(free right)"}));
  const std::vector<uint64_t> one_carried =
      Key(&symmetry, t,
          {"(at-robby a)", "(carry b1 left)", "(at b2 a)", "(at b3 a)",
           "(free right)"});
  EXPECT_EQ(one_carried, Key(&symmetry, t,
                             {"(at-robby a)", "(carry b3 right)", "(at b1 a)",
                              "(at b2 a)", "(free left)"}));
  // Which ball is in which hand does not matter either.
  EXPECT_EQ(
      Key(&symmetry, t,
          {"(at-robby b)", "(carry b1 left)", "(carry b2 right)", "(at b3 b)"}),
      Key(&symmetry, t,
          {"(at-robby b)", "(carry b3 left)", "(carry b1 right)",
           "(at b2 b)"}));
  EXPECT_NE(one_moved, one_carried);
  EXPECT_NE(one_moved, Key(&symmetry, t,
                           {"(at-robby b)", "(at b1 b)", "(at b2 a)",
                            "(at b3 a)", "(free left)", "(free right)"}));
  // The key is a state of the orbit: as many facts, and its own key.
  EXPECT_EQ(Count(one_carried), 5);
  std::vector<uint64_t> again(one_carried.size(), 0);
  symmetry.Canonical(one_carried.data(), again.data());
  EXPECT_EQ(again, one_carried);
}

// The actions applicable in `bits`, by name, in task order.
std::vector<int> ApplicableActions(const Task& task,
                                   const std::vector<uint64_t>& bits) {
  std::vector<int> actions;
  for (size_t a = 0; a < task.actions.size(); ++a) {
    bool holds = true;
    for (int f : task.actions[a].pre) {
      holds = holds && ((bits[f >> 6] >> (f & 63)) & 1);
    }
    if (holds) actions.push_back(static_cast<int>(a));
  }
  return actions;
}

std::string Names(const Task& task, const std::vector<int>& actions) {
  std::string names;
  for (int a : actions) names += task.ActionPddl(a) + " ";
  return names;
}

TEST(SymmetryTest, ActionsWithSymmetricSuccessorsArePrunedOnePerOrbit) {
  const Grounded g = GroundText(
      kDomain, GripperProblem("(and (at b1 b) (at b2 b) (at b3 b))"));
  ASSERT_TRUE(g.ok);
  const Task& t = g.task;
  ObjectSymmetry symmetry(t);
  // Start: any ball with any gripper is the same pick; the empty rooms c
  // and home are the same destination.
  std::vector<uint64_t> bits =
      State(t, {"(at-robby a)", "(at b1 a)", "(at b2 a)", "(at b3 a)",
                "(free left)", "(free right)"});
  std::vector<int> actions = ApplicableActions(t, bits);
  ASSERT_EQ(actions.size(), 6u + 4u) << Names(t, actions);  // move a a too
  symmetry.PruneSymmetricActions(bits.data(), {&actions});
  std::vector<std::string> kept;
  kept.reserve(actions.size());
  for (int a : actions) kept.push_back(t.ActionPddl(a));
  std::sort(kept.begin(), kept.end());
  ASSERT_EQ(kept.size(), 4u) << Names(t, actions);
  EXPECT_EQ(kept[0], "(move a a)");
  EXPECT_EQ(kept[1], "(move a b)");
  EXPECT_TRUE(kept[2] == "(move a c)" || kept[2] == "(move a home)") << kept[2];
  EXPECT_EQ(kept[3].rfind("(pick ", 0), 0u) << kept[3];
  // b1 in the left hand: dropping it, and one pick with the right hand, no
  // longer symmetric to each other; the order of the kept ones stays.
  bits = State(t, {"(at-robby a)", "(carry b1 left)", "(at b2 a)", "(at b3 a)",
                   "(free right)"});
  actions = ApplicableActions(t, bits);
  const std::vector<int> all = actions;
  symmetry.PruneSymmetricActions(bits.data(), {&actions});
  int picks = 0, drops = 0;
  for (int a : actions) {
    picks += t.ActionPddl(a).rfind("(pick ", 0) == 0;
    drops += t.ActionPddl(a) == "(drop b1 a left)";
  }
  EXPECT_EQ(picks, 1) << Names(t, actions);
  EXPECT_EQ(drops, 1) << Names(t, actions);
  EXPECT_TRUE(
      std::includes(all.begin(), all.end(), actions.begin(), actions.end()));
}

TEST(SymmetryTest, ChildsnackSandwichesTraysIngredientsAndLikeChildren) {
  // p01: children alike when they have the same allergy and table; bread
  // and content split into gluten-free and not; all trays, all sandwiches.
  const std::string dir = std::string(NMR_SOURCE_DIR) +
                          "/test/data/pddl/ipc/childsnack-sat14-strips/";
  auto d = ParseDomainFile(dir + "domain.pddl");
  ASSERT_TRUE(d.ok());
  auto p = ParseProblemFile(dir + "p01.pddl", *d);
  ASSERT_TRUE(p.ok());
  auto r = Ground(*d, *p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(ObjectSymmetry(r->task).Describe(),
            "{child1 child10} {child2 child3 child7} {child5 child6 child8} "
            "{bread1 bread3 bread4 bread5 bread9 bread10} "
            "{bread2 bread6 bread7 bread8} "
            "{content1 content3 content4 content7 content9 content10} "
            "{content2 content5 content6 content8} {tray1 tray2 tray3} "
            "{sandw1 sandw2 sandw3 sandw4 sandw5 sandw6 sandw7 sandw8 sandw9 "
            "sandw10 sandw11 sandw12 sandw13}");
}

}  // namespace
}  // namespace nmr_deliberation::planning

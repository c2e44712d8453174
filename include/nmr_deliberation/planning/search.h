// FF's search (Hoffmann & Nebel 2001, sections 4.3-4.5 and 7.2): enforced
// hill-climbing on h_FF, each step a breadth-first search over the helpful
// actions' successors until a strictly better state appears, pruning the
// states whose relaxed plan would delete a goal just achieved; if it fails, a
// complete best-first search with the same heuristic from the initial state,
// which by default also prunes states symmetric to states seen before.
// States are bitsets over the task's facts, kept once in a hashed pool.
#ifndef NMR_DELIBERATION_PLANNING_SEARCH_H_
#define NMR_DELIBERATION_PLANNING_SEARCH_H_

#include <cstdio>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"

namespace nmr_deliberation::planning {

enum class BestFirstKind {
  // Greedy best-first search on h_FF with deferred evaluation and two open
  // lists, one of them for the successors through helpful actions
  // (preferred when the search makes progress). Complete; the default.
  kGreedyHelpful,
  // FF 2.3's own: f = g + 5 h, every successor evaluated.
  kWeightedAStar,
};

struct SearchOptions {
  bool hill_climbing = true;  // false: best-first search only (FF's -E)
  // Hill-climb to the goals in the order of FF's goal agenda (Koehler &
  // Hoffmann 2000): each entry's goals added to those reached before.
  bool goal_agenda = true;
  BestFirstKind best_first = BestFirstKind::kGreedyHelpful;
  // Hill-climbing gives up when one breadth-first plateau search evaluates
  // more states than this (0: never, as FF 2.3), and best-first search
  // takes over: FF's weak spot, huge plateaus (blocks, depot), costs it
  // minutes where best-first search needs a fraction of a second.
  long long plateau_limit = 10000;
  // FF's added-goal deletion (JAIR 14, section 7.2): in hill-climbing, a
  // state reached by an action that makes a top-level goal true is dropped
  // when its relaxed plan contains an action deleting that goal (the goal
  // was achieved too early). false: every such state is kept.
  bool added_goal_deletion = true;
  // Prune, in the best-first search, every state symmetric to one seen
  // before under a permutation of interchangeable objects (symmetry.h).
  // false: FF's duplicate check on identical states only.
  bool symmetry_pruning = true;
  double time_limit_seconds = 0;  // 0: none
  std::FILE* trace = nullptr;     // FF-style progress lines, if not null
};

enum class SearchOutcome { kPlan, kUnsolvable, kTimeout };

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kUnsolvable;
  std::vector<int> plan;  // actions of the task, artificial ones included
  long long evaluated_states = 0;
  // States hill-climbing evaluated and dropped by added-goal deletion.
  long long added_goal_pruned = 0;
  int max_depth = 0;
  bool hill_climbing_failed = false;
};

SearchResult Search(const Task& task, const SearchOptions& options);

// FF's goal agenda: the task's goals grouped into entries, to be achieved in
// this order. Goal B comes before goal A when, with A just achieved, no
// achiever of B is possibly applicable without destroying A (every achiever
// of B deletes A, or needs a fact that all achievers of A delete, or needs
// a fact none of whose achievers is usable) -- the approximation of FF's
// orderings.c. Entries follow the number of goals ordered before each goal.
std::vector<std::vector<int>> GoalAgenda(const Task& task);

// The state reached by applying `action` in `state` (sorted facts), or
// false if its precondition does not hold.
bool ApplyAction(const Task& task, int action, std::vector<int>* state);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_SEARCH_H_

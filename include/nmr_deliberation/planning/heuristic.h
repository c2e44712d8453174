// The FF heuristic (Hoffmann & Nebel 2001, section 4): a relaxed planning
// graph built from a state with delete lists ignored, a relaxed plan
// extracted backwards from the goals, h_FF = its number of (effect) steps,
// and the helpful actions: those applicable in the state that add a subgoal
// of the relaxed plan's first layer.
//
// Conditional effects are handled as FF does: each effect is a node of its
// own, whose preconditions are the action's precondition and the effect's
// condition.
#ifndef NMR_DELIBERATION_PLANNING_HEURISTIC_H_
#define NMR_DELIBERATION_PLANNING_HEURISTIC_H_

#include <cstdint>
#include <limits>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"

namespace nmr_deliberation::planning {

class FfHeuristic {
 public:
  static constexpr int kInfinity = std::numeric_limits<int>::max();

  explicit FfHeuristic(const Task& task);

  // The goal the next evaluations aim at (the task's by default): a subset
  // of it when following a goal agenda.
  void SetGoal(const std::vector<int>& goal);

  // h_FF of the state given as its sorted facts, or kInfinity if the goal is
  // unreachable even when deletes are ignored. If `helpful` is not null it
  // receives the helpful actions (no duplicates, in the order found).
  int Evaluate(const std::vector<int>& facts, std::vector<int>* helpful);

  // The same for a state given as a bitset over the task's facts.
  int EvaluateBits(const uint64_t* bits, std::vector<int>* helpful);

  // Helpful actions are listed by the layer-1 subgoals they achieve, the
  // latest-found subgoal first (FF's order, the default) or the earliest.
  void set_latest_subgoals_first(bool latest) { latest_first_ = latest; }

  // The actions of the last relaxed plan, one per selected effect, ordered
  // by layer (earliest first).
  const std::vector<int>& relaxed_plan() const { return relaxed_plan_; }

  // Relaxed planning graph layer of a fact in the last evaluation
  // (kInfinity when unreached).
  int fact_level(int fact) const { return fact_level_[fact]; }

 private:
  int Run(int frontier_size, std::vector<int>* helpful);
  int Extract(int max_level, std::vector<int>* helpful);

  // Relaxed effects ("units"): action plus one of its effects.
  std::vector<int> unit_action_;
  std::vector<int> unit_pre_begin_, unit_pre_count_;  // into unit_pre_
  std::vector<int> unit_pre_;
  std::vector<int> unit_add_begin_, unit_add_;    // CSR: adds of each unit
  std::vector<int> users_begin_, users_;          // CSR: units needing a fact
  std::vector<int> achievers_begin_, achievers_;  // CSR: units adding a fact
  std::vector<int> zero_pre_units_;
  std::vector<int> goal_;
  std::vector<char> is_goal_;

  // Per evaluation.
  std::vector<int> fact_level_;
  std::vector<int> unit_level_;
  std::vector<int> counter_;
  // Layer buffers, sized once: the facts of a layer and of the next.
  std::vector<int> frontier_, next_;
  std::vector<std::vector<int>> buckets_;
  std::vector<int> goal_mark_, true_low_, true_stamp_, action_mark_;
  int stamp_ = 0;
  bool latest_first_ = true;
  std::vector<int> relaxed_plan_, reversed_plan_;
};

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_HEURISTIC_H_

// FF's relaxed planning graph, relaxed plan extraction and helpful actions.
#include "nmr_deliberation/planning/heuristic.h"

#include <algorithm>

namespace nmr_deliberation::planning {

namespace {

// Turns per-key counts in begin[1..n] into CSR offsets.
void Offsets(std::vector<int>* begin) {
  for (size_t i = 1; i < begin->size(); ++i) (*begin)[i] += (*begin)[i - 1];
}

}  // namespace

FfHeuristic::FfHeuristic(const Task& task) {
  const size_t nf = task.facts.size();
  size_t units = 0, pre_total = 0, add_total = 0;
  for (const GroundAction& action : task.actions) {
    for (const GroundEffect& e : action.effects) {
      if (e.add.empty()) continue;
      ++units;
      pre_total += action.pre.size() + e.condition.size();
      add_total += e.add.size();
    }
  }
  unit_action_.reserve(units);
  unit_pre_begin_.reserve(units);
  unit_pre_count_.reserve(units);
  unit_add_begin_.reserve(units + 1);
  unit_pre_.reserve(pre_total);
  unit_add_.reserve(add_total);
  users_begin_.assign(nf + 1, 0);
  achievers_begin_.assign(nf + 1, 0);
  for (size_t a = 0; a < task.actions.size(); ++a) {
    const GroundAction& action = task.actions[a];
    for (const GroundEffect& e : action.effects) {
      if (e.add.empty()) continue;  // adds nothing in the relaxation
      const int u = static_cast<int>(unit_action_.size());
      unit_action_.push_back(static_cast<int>(a));
      const size_t begin = unit_pre_.size();
      unit_pre_begin_.push_back(static_cast<int>(begin));
      std::set_union(action.pre.begin(), action.pre.end(), e.condition.begin(),
                     e.condition.end(), std::back_inserter(unit_pre_));
      unit_pre_count_.push_back(static_cast<int>(unit_pre_.size() - begin));
      unit_add_begin_.push_back(static_cast<int>(unit_add_.size()));
      unit_add_.insert(unit_add_.end(), e.add.begin(), e.add.end());
      for (size_t k = begin; k < unit_pre_.size(); ++k) {
        ++users_begin_[unit_pre_[k] + 1];
      }
      for (int f : e.add) ++achievers_begin_[f + 1];
      if (unit_pre_.size() == begin) zero_pre_units_.push_back(u);
    }
  }
  unit_add_begin_.push_back(static_cast<int>(unit_add_.size()));
  Offsets(&users_begin_);
  Offsets(&achievers_begin_);
  // Filled in unit order: each fact's users and achievers ascending.
  users_.resize(users_begin_[nf]);
  achievers_.resize(achievers_begin_[nf]);
  {
    std::vector<int> user_fill(users_begin_.begin(), users_begin_.end() - 1);
    std::vector<int> achiever_fill(achievers_begin_.begin(),
                                   achievers_begin_.end() - 1);
    for (size_t u = 0; u < unit_action_.size(); ++u) {
      const int* pre = &unit_pre_[unit_pre_begin_[u]];
      for (int j = 0; j < unit_pre_count_[u]; ++j) {
        users_[user_fill[pre[j]]++] = static_cast<int>(u);
      }
      for (int k = unit_add_begin_[u]; k < unit_add_begin_[u + 1]; ++k) {
        achievers_[achiever_fill[unit_add_[k]]++] = static_cast<int>(u);
      }
    }
  }
  is_goal_.assign(nf, 0);
  SetGoal(task.goal);
  fact_level_.assign(nf, kInfinity);
  unit_level_.assign(unit_action_.size(), kInfinity);
  counter_.resize(unit_action_.size());
  // Each fact enters one layer once.
  frontier_.resize(nf);
  next_.resize(nf);
  goal_mark_.assign(nf, 0);
  true_low_.assign(nf, -2);
  true_stamp_.assign(nf, 0);
  action_mark_.assign(task.actions.size(), 0);
}

void FfHeuristic::SetGoal(const std::vector<int>& goal) {
  for (int g : goal_) is_goal_[g] = 0;
  goal_ = goal;
  for (int g : goal_) is_goal_[g] = 1;
}

int FfHeuristic::Evaluate(const std::vector<int>& facts,
                          std::vector<int>* helpful) {
  std::fill(fact_level_.begin(), fact_level_.end(), kInfinity);
  int n = 0;
  for (int f : facts) {
    if (fact_level_[f] != 0) {
      fact_level_[f] = 0;
      frontier_[n++] = f;
    }
  }
  return Run(n, helpful);
}

int FfHeuristic::EvaluateBits(const uint64_t* bits, std::vector<int>* helpful) {
  std::fill(fact_level_.begin(), fact_level_.end(), kInfinity);
  const size_t nf = fact_level_.size();
  const size_t words = (nf + 63) / 64;
  int* frontier = frontier_.data();
  int* fact_level = fact_level_.data();
  int n = 0;
  for (size_t w = 0; w < words; ++w) {
    uint64_t x = bits[w];
    while (x != 0) {
      const int f = static_cast<int>(w * 64 + __builtin_ctzll(x));
      x &= x - 1;
      fact_level[f] = 0;
      frontier[n++] = f;
    }
  }
  return Run(n, helpful);
}

// The relaxed planning graph, layer by layer from the `frontier_size` facts
// of layer 0 in frontier_. The inner loops use local pointers and bounds:
// through the int pointers they write, the compiler could not otherwise keep
// the CSR offsets in registers.
int FfHeuristic::Run(int frontier_size, std::vector<int>* helpful) {
  relaxed_plan_.clear();
  if (helpful != nullptr) helpful->clear();
  int* fact_level = fact_level_.data();
  int open_goals = 0;
  for (int g : goal_) open_goals += fact_level[g] != 0;
  if (open_goals == 0) return 0;
  std::fill(unit_level_.begin(), unit_level_.end(), kInfinity);
  std::copy(unit_pre_count_.begin(), unit_pre_count_.end(), counter_.begin());
  int* counter = counter_.data();
  int* unit_level = unit_level_.data();
  const int* users = users_.data();
  const int* users_begin = users_begin_.data();
  const int* adds = unit_add_.data();
  const int* add_begin = unit_add_begin_.data();
  const char* is_goal = is_goal_.data();
  int* frontier = frontier_.data();
  int* next = next_.data();
  int num_next = 0;
  // A unit's adds are taken as soon as it becomes applicable: the facts of
  // the next layer come in the same order as if the layer's units were
  // listed first, and nothing of this layer reads them.
  auto apply = [&](int u, int next_level) {
    for (const int *k = adds + add_begin[u], *end = adds + add_begin[u + 1];
         k != end; ++k) {
      const int f = *k;
      if (fact_level[f] == kInfinity) {
        fact_level[f] = next_level;
        next[num_next++] = f;
        open_goals -= is_goal[f];
      }
    }
  };
  for (int u : zero_pre_units_) {
    unit_level[u] = 0;
    apply(u, 1);
  }
  int level = 0;
  while (true) {
    for (int i = 0; i < frontier_size; ++i) {
      const int f = frontier[i];
      for (const int *k = users + users_begin[f],
                     *end = users + users_begin[f + 1];
           k != end; ++k) {
        const int u = *k;
        if (--counter[u] == 0) {
          unit_level[u] = level;
          apply(u, level + 1);
        }
      }
    }
    ++level;
    if (open_goals == 0) break;
    if (num_next == 0) return kInfinity;
    std::swap(frontier, next);
    frontier_size = num_next;
    num_next = 0;
  }
  return Extract(level, helpful);
}

// Cognitive complexity 61: FF's relaxed-plan extraction, layer by layer, in one
// loop nest.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
int FfHeuristic::Extract(int max_level, std::vector<int>* helpful) {
  ++stamp_;
  if (buckets_.size() < static_cast<size_t>(max_level) + 1) {
    buckets_.resize(max_level + 1);
  }
  for (int i = 0; i <= max_level; ++i) buckets_[i].clear();
  for (int g : goal_) {
    const int l = fact_level_[g];
    if (l > 0 && goal_mark_[g] != stamp_) {
      goal_mark_[g] = stamp_;
      buckets_[l].push_back(g);
    }
  }
  // true_low_[f] = i: f counts as achieved at layers i and i + 1 (FF marks
  // the adds of an effect selected at layer i-1 true at i-1 and i).
  int h = 0;
  std::vector<int>& reversed = reversed_plan_;
  reversed.clear();
  for (int i = max_level; i > 0; --i) {
    for (size_t k = 0; k < buckets_[i].size(); ++k) {
      const int g = buckets_[i][k];
      if (true_stamp_[g] == stamp_ &&
          (true_low_[g] == i || true_low_[g] == i - 1)) {
        continue;  // added by an effect already selected
      }
      int best = -1;
      long best_difficulty = 0;
      for (int k = achievers_begin_[g]; k < achievers_begin_[g + 1]; ++k) {
        const int u = achievers_[k];
        if (unit_level_[u] != i - 1) continue;
        long difficulty = 0;
        const int* pre = &unit_pre_[unit_pre_begin_[u]];
        for (int j = 0; j < unit_pre_count_[u]; ++j) {
          difficulty += fact_level_[pre[j]];
        }
        if (best < 0 || difficulty < best_difficulty) {
          best = u;
          best_difficulty = difficulty;
        }
      }
      ++h;
      reversed.push_back(unit_action_[best]);
      const int* pre = &unit_pre_[unit_pre_begin_[best]];
      for (int j = 0; j < unit_pre_count_[best]; ++j) {
        const int p = pre[j];
        const int l = fact_level_[p];
        const bool true_before =
            true_stamp_[p] == stamp_ &&
            (true_low_[p] == i - 1 || true_low_[p] == i - 2);
        if (l != 0 && goal_mark_[p] != stamp_ && !true_before) {
          goal_mark_[p] = stamp_;
          buckets_[l].push_back(p);
        }
      }
      for (int k = unit_add_begin_[best]; k < unit_add_begin_[best + 1]; ++k) {
        const int f = unit_add_[k];
        true_stamp_[f] = stamp_;
        true_low_[f] = i - 1;
      }
    }
  }
  relaxed_plan_.assign(reversed.rbegin(), reversed.rend());
  if (helpful != nullptr && max_level >= 1) {
    // The first layer's subgoals latest-found first, which is the order FF
    // tries its helpful actions in (and gives FF's plans on the benchmarks).
    const std::vector<int>& g1 = buckets_[1];
    for (size_t k = 0; k < g1.size(); ++k) {
      const int g = latest_first_ ? g1[g1.size() - 1 - k] : g1[k];
      for (int k = achievers_begin_[g]; k < achievers_begin_[g + 1]; ++k) {
        const int u = achievers_[k];
        if (unit_level_[u] != 0) continue;
        const int a = unit_action_[u];
        if (action_mark_[a] != stamp_) {
          action_mark_[a] = stamp_;
          helpful->push_back(a);
        }
      }
    }
  }
  return h;
}

}  // namespace nmr_deliberation::planning

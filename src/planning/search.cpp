// Enforced hill-climbing with helpful actions and added-goal deletion, then
// best-first search.
#include "nmr_deliberation/planning/search.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "nmr_deliberation/planning/heuristic.h"
#include "nmr_deliberation/planning/symmetry.h"

namespace nmr_deliberation::planning {

namespace {

constexpr int kInf = FfHeuristic::kInfinity;

// How a phase of the search ended: with a plan, without one (enforced
// hill-climbing then hands over to best-first search; best-first search
// has explored every state), or when the time was up.
enum class PhaseEnd { kPlan, kFailed, kTimeUp };

// Every state once: bitsets in one array, an open-addressing hash table of
// their indices.
class StatePool {
 public:
  explicit StatePool(size_t words) : words_(words == 0 ? 1 : words) {
    table_.assign(1 << 12, -1);
  }

  size_t words() const { return words_; }
  const uint64_t* Get(int id) const { return &data_[id * words_]; }
  int size() const { return static_cast<int>(hashes_.size()); }

  // The state's index, and whether it is new.
  std::pair<int, bool> Insert(const uint64_t* bits) {
    const uint64_t h = Hash(bits);
    size_t mask = table_.size() - 1;
    size_t slot = h & mask;
    while (table_[slot] >= 0) {
      const int id = table_[slot];
      if (hashes_[id] == h &&
          std::memcmp(Get(id), bits, words_ * sizeof(uint64_t)) == 0) {
        return {id, false};
      }
      slot = (slot + 1) & mask;
    }
    const int id = size();
    data_.insert(data_.end(), bits, bits + words_);
    hashes_.push_back(h);
    table_[slot] = id;
    if (hashes_.size() * 2 > table_.size()) Grow();
    return {id, true};
  }

 private:
  uint64_t Hash(const uint64_t* bits) const {
    uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (size_t i = 0; i < words_; ++i) {
      h ^= bits[i];
      h *= 0xBF58476D1CE4E5B9ULL;
      h ^= h >> 31;
    }
    return h;
  }

  void Grow() {
    std::vector<int> table(table_.size() * 2, -1);
    const size_t mask = table.size() - 1;
    for (int id = 0; id < size(); ++id) {
      size_t slot = hashes_[id] & mask;
      while (table[slot] >= 0) slot = (slot + 1) & mask;
      table[slot] = id;
    }
    table_.swap(table);
  }

  size_t words_;
  std::vector<uint64_t> data_;
  std::vector<uint64_t> hashes_;
  std::vector<int> table_;
};

inline bool Test(const uint64_t* bits, int f) {
  return (bits[f >> 6] >> (f & 63)) & 1;
}

// A FIFO queue per integer key; pops the smallest key.
template <typename T>
class BucketQueue {
 public:
  void Push(int key, const T& value) {
    if (static_cast<size_t>(key) >= buckets_.size()) buckets_.resize(key + 1);
    buckets_[key].push_back(value);
    if (key < min_) min_ = key;
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  T Pop() {
    while (buckets_[min_].empty()) ++min_;
    T v = buckets_[min_].front();
    buckets_[min_].pop_front();
    --size_;
    return v;
  }

 private:
  std::vector<std::deque<T>> buckets_;
  int min_ = 0;
  size_t size_ = 0;
};

class Searcher {
 public:
  Searcher(const Task& task, const SearchOptions& options)
      : task_(task),
        options_(options),
        heuristic_(task),
        words_((task.facts.size() + 63) / 64 == 0
                   ? 1
                   : (task.facts.size() + 63) / 64),
        start_(std::chrono::steady_clock::now()) {
    watch_.resize(task.facts.size());
    for (size_t a = 0; a < task.actions.size(); ++a) {
      const std::vector<int>& pre = task.actions[a].pre;
      if (pre.empty()) {
        no_pre_.push_back(static_cast<int>(a));
      } else {
        watch_[pre[0]].push_back(static_cast<int>(a));
      }
    }
    // Added-goal deletion reads, per action, the top-level goals its
    // effects add and those they delete (CSR lists, usually empty).
    std::vector<char> is_goal(task.facts.size(), 0);
    for (int g : task.goal) is_goal[g] = 1;
    goal_adds_begin_.push_back(0);
    goal_dels_begin_.push_back(0);
    for (const GroundAction& action : task.actions) {
      for (const GroundEffect& e : action.effects) {
        for (int f : e.add) {
          if (is_goal[f]) goal_adds_.push_back(f);
        }
        for (int f : e.del) {
          if (is_goal[f]) goal_dels_.push_back(f);
        }
      }
      SortSegment(&goal_adds_, goal_adds_begin_.back());
      SortSegment(&goal_dels_, goal_dels_begin_.back());
      goal_adds_begin_.push_back(static_cast<int>(goal_adds_.size()));
      goal_dels_begin_.push_back(static_cast<int>(goal_dels_.size()));
    }
    buffer_.resize(words_);
    init_.assign(words_, 0);
    for (int f : task.init) init_[f >> 6] |= uint64_t{1} << (f & 63);
  }

  SearchResult Run() {
    if (options_.hill_climbing) {
      const PhaseEnd outcome = HillClimbing();
      if (outcome == PhaseEnd::kPlan) {
        result_.outcome = SearchOutcome::kPlan;
        return result_;
      }
      if (outcome == PhaseEnd::kTimeUp) {
        result_.outcome = SearchOutcome::kTimeout;
        return result_;
      }
      result_.hill_climbing_failed = true;
      Trace("\n\nEnforced Hill-climbing failed !\n");
      Trace("switching to Best-first Search now.\n");
      result_.plan.clear();
    }
    const PhaseEnd outcome =
        options_.best_first == BestFirstKind::kWeightedAStar ? WeightedAStar()
                                                             : GreedyHelpful();
    result_.outcome = outcome == PhaseEnd::kPlan ? SearchOutcome::kPlan
                      : outcome == PhaseEnd::kTimeUp
                          ? SearchOutcome::kTimeout
                          : SearchOutcome::kUnsolvable;
    return result_;
  }

 private:
  template <typename... Args>
  void Trace(const char* format, Args... args) {
    if (options_.trace != nullptr)
      std::fprintf(options_.trace, format, args...);
  }
  // Text without conversions (clang's -Wformat-security rejects a
  // non-literal format without arguments).
  void Trace(const char* text) {
    if (options_.trace != nullptr) std::fputs(text, options_.trace);
  }

  bool TimeUp() {
    if (options_.time_limit_seconds <= 0) return false;
    if ((++clock_checks_ & 31) != 0) return false;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    return elapsed >= options_.time_limit_seconds;
  }

  // Sorts and deduplicates the elements of *list from `begin` on.
  static void SortSegment(std::vector<int>* list, int begin) {
    std::sort(list->begin() + begin, list->end());
    list->erase(std::unique(list->begin() + begin, list->end()), list->end());
  }

  // FF's added-goal deletion test (JAIR 14, section 7.2): whether `action`,
  // leading from state `parent` to state `child`, made a top-level goal true
  // that an action of the relaxed plan of the last evaluation (the child's)
  // deletes. FF remembers one such goal per state, the last its effects add;
  // every goal the action makes true is checked here. The relaxed plan names
  // actions, not effects: any effect of its action deleting the goal counts
  // (the same for STRIPS actions, a superset with conditional effects).
  bool DeletesAddedGoal(const uint64_t* parent, const uint64_t* child,
                        int action) const {
    for (int k = goal_adds_begin_[action]; k < goal_adds_begin_[action + 1];
         ++k) {
      const int g = goal_adds_[k];
      if (Test(parent, g) || !Test(child, g)) continue;
      for (int b : heuristic_.relaxed_plan()) {
        const auto begin = goal_dels_.begin() + goal_dels_begin_[b];
        const auto end = goal_dels_.begin() + goal_dels_begin_[b + 1];
        if (std::find(begin, end, g) != end) return true;
      }
    }
    return false;
  }

  int Evaluate(const uint64_t* bits, std::vector<int>* helpful) {
    ++result_.evaluated_states;
    return heuristic_.EvaluateBits(bits, helpful);
  }

  // Writes the successor into buffer_.
  void Apply(const uint64_t* bits, int action) {
    std::memcpy(buffer_.data(), bits, words_ * sizeof(uint64_t));
    const GroundAction& a = task_.actions[action];
    firing_.clear();
    for (size_t e = 0; e < a.effects.size(); ++e) {
      bool holds = true;
      for (int f : a.effects[e].condition) {
        if (!Test(bits, f)) {
          holds = false;
          break;
        }
      }
      if (holds) firing_.push_back(static_cast<int>(e));
    }
    for (int e : firing_) {
      for (int f : a.effects[e].del) {
        buffer_[f >> 6] &= ~(uint64_t{1} << (f & 63));
      }
    }
    for (int e : firing_) {
      for (int f : a.effects[e].add) buffer_[f >> 6] |= uint64_t{1} << (f & 63);
    }
  }

  void Applicable(const uint64_t* bits, std::vector<int>* out) {
    out->clear();
    out->insert(out->end(), no_pre_.begin(), no_pre_.end());
    for (size_t w = 0; w < words_; ++w) {
      uint64_t x = bits[w];
      while (x != 0) {
        const int f = static_cast<int>(w * 64 + __builtin_ctzll(x));
        x &= x - 1;
        for (int a : watch_[f]) {
          bool ok = true;
          for (int p : task_.actions[a].pre) {
            if (!Test(bits, p)) {
              ok = false;
              break;
            }
          }
          if (ok) out->push_back(a);
        }
      }
    }
  }

  // The pool of canonical states for symmetry pruning, or null when it is
  // off or the task has no interchangeable objects. The classes are found
  // on the first call, so a task hill-climbing solves never pays for them.
  std::unique_ptr<StatePool> CanonicalPool() {
    if (!options_.symmetry_pruning) return nullptr;
    if (symmetry_ == nullptr) {
      symmetry_ = std::make_unique<ObjectSymmetry>(task_);
      canonical_.resize(words_);
      Trace("\npruning symmetric states: %zu classes of objects",
            symmetry_->classes().size());
    }
    if (symmetry_->classes().empty()) return nullptr;
    return std::make_unique<StatePool>(words_);
  }

  PhaseEnd HillClimbing() {
    StatePool pool(words_);
    int current = pool.Insert(init_.data()).first;
    plan_states_.assign(1, current);
    plan_step_.assign(current + 1, -1);
    plan_step_[current] = 0;
    const std::vector<std::vector<int>> agenda =
        options_.goal_agenda ? GoalAgenda(task_)
                             : std::vector<std::vector<int>>{task_.goal};
    std::vector<int> goal;
    PhaseEnd outcome = PhaseEnd::kPlan;
    for (const std::vector<int>& entry : agenda) {
      goal.insert(goal.end(), entry.begin(), entry.end());
      std::sort(goal.begin(), goal.end());
      heuristic_.SetGoal(goal);
      outcome = ClimbTo(&pool, &current);
      if (outcome != PhaseEnd::kPlan) break;
    }
    heuristic_.SetGoal(task_.goal);
    return outcome;
  }

  // Hill-climbs from *current to a state satisfying the heuristic's goal.
  PhaseEnd ClimbTo(StatePool* pool_ptr, int* current_ptr) {
    StatePool& pool = *pool_ptr;
    int& current = *current_ptr;
    std::vector<int> helpful;
    int h = Evaluate(pool.Get(current), &helpful);
    if (h == kInf) return PhaseEnd::kFailed;
    if (h == 0) return PhaseEnd::kPlan;
    Trace("\n\nCueing down from goal distance: %4d into depth ", h);
    struct Node {
      int state, parent, action, depth;
      size_t helpful_begin, helpful_end;
    };
    std::vector<int>& visited = visited_;
    int& epoch = epoch_;
    std::vector<Node> nodes;
    std::vector<int> helpful_data;
    std::vector<int> succ_helpful;
    while (h > 0) {
      ++epoch;
      nodes.clear();
      helpful_data = helpful;
      nodes.push_back(Node{current, -1, -1, 0, 0, helpful.size()});
      if (visited.size() < static_cast<size_t>(pool.size())) {
        visited.resize(static_cast<size_t>(pool.size()) * 2, 0);
      }
      visited[current] = epoch;
      int found = -1, found_h = kInf, printed_depth = 0;
      const long long plateau_start = result_.evaluated_states;
      for (size_t q = 0; q < nodes.size() && found < 0; ++q) {
        if (options_.plateau_limit > 0 &&
            result_.evaluated_states - plateau_start > options_.plateau_limit) {
          return PhaseEnd::kFailed;  // a plateau this wide: leave it to
                                     // best-first search
        }
        const Node node = nodes[q];
        if (node.depth + 1 > printed_depth) {
          printed_depth = node.depth + 1;
          Trace("[%d]", printed_depth);
        }
        for (size_t k = node.helpful_begin; k < node.helpful_end; ++k) {
          if (TimeUp()) return PhaseEnd::kTimeUp;
          const int action = helpful_data[k];
          Apply(pool.Get(node.state), action);
          const auto [id, fresh] = pool.Insert(buffer_.data());
          (void)fresh;
          if (visited.size() <= static_cast<size_t>(id)) {
            visited.resize(static_cast<size_t>(id) * 2 + 16, 0);
          }
          if (visited[id] == epoch) continue;
          visited[id] = epoch;
          const int sh = Evaluate(pool.Get(id), &succ_helpful);
          if (sh == kInf) continue;
          // As FF: checked before the comparison with h, so that a better
          // state reached by achieving a goal too early is dropped as well.
          if (options_.added_goal_deletion &&
              DeletesAddedGoal(pool.Get(node.state), pool.Get(id), action)) {
            ++result_.added_goal_pruned;
            continue;
          }
          const size_t begin = helpful_data.size();
          helpful_data.insert(helpful_data.end(), succ_helpful.begin(),
                              succ_helpful.end());
          nodes.push_back(Node{id, static_cast<int>(q), action, node.depth + 1,
                               begin, helpful_data.size()});
          if (sh < h) {
            found = static_cast<int>(nodes.size()) - 1;
            found_h = sh;
            break;
          }
        }
      }
      if (found < 0) return PhaseEnd::kFailed;
      AppendPath(nodes, found);
      result_.max_depth =
          std::max(result_.max_depth, static_cast<int>(result_.plan.size()));
      current = nodes[found].state;
      h = found_h;
      helpful.assign(helpful_data.begin() + nodes[found].helpful_begin,
                     helpful_data.begin() + nodes[found].helpful_end);
      Trace("\n                                %4d            ", h);
    }
    return PhaseEnd::kPlan;
  }

  // Appends to the plan the path of the breadth-first search from its root
  // (the plan's last state) to nodes[last]. As FF's extract_plan_fragment:
  // when the path passes through a state the plan has already reached (under
  // an earlier goal of the agenda, the search can lead back to one), the plan
  // is cut back to that state first, so that it never visits a state twice.
  template <typename Node>
  void AppendPath(const std::vector<Node>& nodes, int last) {
    std::vector<std::pair<int, int>> path;  // (action, state), last first
    int step = -1;
    for (int n = last; n >= 0; n = nodes[n].parent) {
      const int s = nodes[n].state;
      if (static_cast<size_t>(s) < plan_step_.size() && plan_step_[s] >= 0) {
        step = plan_step_[s];
        break;
      }
      path.emplace_back(nodes[n].action, s);
    }
    // The root is the plan's last state, so the walk always stops there.
    if (step < 0) std::abort();
    for (size_t k = step + 1; k < plan_states_.size(); ++k) {
      plan_step_[plan_states_[k]] = -1;
    }
    plan_states_.resize(step + 1);
    result_.plan.resize(step);
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const auto [action, s] = *it;
      if (plan_step_.size() <= static_cast<size_t>(s)) {
        plan_step_.resize(static_cast<size_t>(s) * 2 + 16, -1);
      }
      plan_step_[s] = static_cast<int>(plan_states_.size());
      plan_states_.push_back(s);
      result_.plan.push_back(action);
    }
  }

  struct Parent {
    int state = -1;
    int action = -1;
    int depth = 0;
  };

  // Adds the state in buffer_, reached as `parent` says, to `pool` and its
  // parent to `parents` (kept beside the pool): the state's index, and
  // whether the search goes on from it. It does not when the state was
  // added before or, with a `canonical` pool, when it is symmetric to one
  // added before; such a state stays in the pool all the same, so that
  // reaching it again costs no canonical form.
  std::pair<int, bool> Register(StatePool* pool, StatePool* canonical,
                                std::vector<Parent>* parents,
                                const Parent& parent) {
    const auto [id, fresh] = pool->Insert(buffer_.data());
    if (!fresh) return {id, false};
    parents->push_back(parent);
    if (canonical == nullptr) return {id, true};
    symmetry_->Canonical(buffer_.data(), canonical_.data());
    return {id, canonical->Insert(canonical_.data()).second};
  }

  void ExtractPlan(const std::vector<Parent>& parents, int goal) {
    std::vector<int> path;
    for (int s = goal; parents[s].state >= 0; s = parents[s].state) {
      path.push_back(parents[s].action);
    }
    result_.plan.assign(path.rbegin(), path.rend());
  }

  // FF 2.3's best-first search: f = g + 5 h, eager evaluation.
  PhaseEnd WeightedAStar() {
    StatePool pool(words_);
    const std::unique_ptr<StatePool> canonical = CanonicalPool();
    std::vector<Parent> parents;
    buffer_ = init_;
    const int root = Register(&pool, canonical.get(), &parents, Parent{}).first;
    int h = Evaluate(pool.Get(root), nullptr);
    if (h == kInf) return PhaseEnd::kFailed;
    if (h == 0) return PhaseEnd::kPlan;
    int best = h;
    Trace("\nadvancing to distance : %4d", h);
    BucketQueue<int> open;
    open.Push(5 * h, root);
    std::vector<int> applicable;
    while (!open.empty()) {
      const int s = open.Pop();
      Applicable(pool.Get(s), &applicable);
      if (canonical != nullptr) {
        symmetry_->PruneSymmetricActions(pool.Get(s), {&applicable});
      }
      for (int a : applicable) {
        if (TimeUp()) return PhaseEnd::kTimeUp;
        Apply(pool.Get(s), a);
        const auto [id, fresh] = Register(&pool, canonical.get(), &parents,
                                          Parent{s, a, parents[s].depth + 1});
        if (!fresh) continue;
        result_.max_depth = std::max(result_.max_depth, parents[id].depth);
        const int sh = Evaluate(pool.Get(id), nullptr);
        if (sh == kInf) continue;
        if (sh == 0) {
          ExtractPlan(parents, id);
          Trace("\n");
          return PhaseEnd::kPlan;
        }
        if (sh < best) {
          best = sh;
          Trace("\nadvancing to distance : %4d", sh);
        }
        open.Push(parents[id].depth + 5 * sh, id);
      }
    }
    Trace("\n");
    return PhaseEnd::kFailed;
  }

  // Greedy best-first search, deferred evaluation, helpful-action queue.
  // Helpful actions in the order the relaxed plan found their subgoals.
  PhaseEnd GreedyHelpful() {
    heuristic_.set_latest_subgoals_first(false);
    StatePool pool(words_);
    const std::unique_ptr<StatePool> canonical = CanonicalPool();
    std::vector<Parent> parents;
    struct Entry {
      int parent, action;
    };
    BucketQueue<Entry> regular, preferred;
    int regular_priority = 0, preferred_priority = 0;
    buffer_ = init_;
    const int root = Register(&pool, canonical.get(), &parents, Parent{}).first;
    std::vector<int> helpful, applicable;
    int h = Evaluate(pool.Get(root), &helpful);
    if (h == kInf) return PhaseEnd::kFailed;
    if (h == 0) return PhaseEnd::kPlan;
    int best = h;
    Trace("\nadvancing to distance : %4d", h);
    auto expand = [&](int s, int sh) {
      Applicable(pool.Get(s), &applicable);
      if (canonical != nullptr) {
        symmetry_->PruneSymmetricActions(pool.Get(s), {&helpful, &applicable});
      }
      for (int a : helpful) preferred.Push(sh, Entry{s, a});
      for (int a : applicable) regular.Push(sh, Entry{s, a});
    };
    expand(root, h);
    while (!regular.empty() || !preferred.empty()) {
      if (TimeUp()) return PhaseEnd::kTimeUp;
      const bool use_preferred =
          !preferred.empty() &&
          (regular.empty() || preferred_priority <= regular_priority);
      const Entry e = use_preferred ? preferred.Pop() : regular.Pop();
      ++(use_preferred ? preferred_priority : regular_priority);
      Apply(pool.Get(e.parent), e.action);
      const auto [id, fresh] =
          Register(&pool, canonical.get(), &parents,
                   Parent{e.parent, e.action, parents[e.parent].depth + 1});
      if (!fresh) continue;
      result_.max_depth = std::max(result_.max_depth, parents[id].depth);
      const int sh = Evaluate(pool.Get(id), &helpful);
      if (sh == kInf) continue;
      if (sh == 0) {
        ExtractPlan(parents, id);
        Trace("\n");
        return PhaseEnd::kPlan;
      }
      if (sh < best) {
        best = sh;
        preferred_priority -= 1000;
        Trace("\nadvancing to distance : %4d", sh);
      }
      expand(id, sh);
    }
    Trace("\n");
    return PhaseEnd::kFailed;
  }

  const Task& task_;
  const SearchOptions& options_;
  FfHeuristic heuristic_;
  size_t words_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::vector<int>> watch_;
  std::vector<int> no_pre_;
  std::vector<uint64_t> buffer_, init_;
  std::unique_ptr<ObjectSymmetry> symmetry_;
  std::vector<uint64_t> canonical_;  // Register()'s canonical key
  std::vector<int> firing_;
  // Per action: the top-level goals its effects add and delete.
  std::vector<int> goal_adds_begin_, goal_adds_, goal_dels_begin_, goal_dels_;
  unsigned clock_checks_ = 0;
  std::vector<int> visited_;
  int epoch_ = 0;
  // Hill-climbing's plan as states: plan_states_[k] is reached after k
  // steps; plan_step_[state] is that k, or -1 off the plan.
  std::vector<int> plan_states_, plan_step_;
  SearchResult result_;
};

}  // namespace

// Cognitive complexity 87: FF's goal orderings and the agenda built from them
// in one function.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
std::vector<std::vector<int>> GoalAgenda(const Task& task) {
  const std::vector<int>& goal = task.goal;
  const size_t n = goal.size();
  if (n <= 1) return {goal};
  const size_t nf = task.facts.size();
  // Effects as units: (action, effect), preconditions = pre + condition.
  struct Unit {
    std::vector<int> pre;
    const std::vector<int>* add;
    const std::vector<int>* del;
  };
  std::vector<Unit> units;
  std::vector<std::vector<int>> achievers(nf), deleters(nf), users(nf);
  for (const GroundAction& a : task.actions) {
    for (const GroundEffect& e : a.effects) {
      Unit u;
      std::set_union(a.pre.begin(), a.pre.end(), e.condition.begin(),
                     e.condition.end(), std::back_inserter(u.pre));
      u.add = &e.add;
      u.del = &e.del;
      const int id = static_cast<int>(units.size());
      for (int f : e.add) achievers[f].push_back(id);
      for (int f : e.del) deleters[f].push_back(id);
      for (int f : u.pre) users[f].push_back(id);
      units.push_back(std::move(u));
    }
  }
  std::vector<char> in_e(units.size(), 0);
  // before[j][i]: goal j should be achieved before goal i.
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  for (size_t i = 0; i < n; ++i) {
    const int a = goal[i];
    // Facts false whenever `a` has just been achieved: deleted by every
    // achiever of `a`.
    std::vector<int> false_set;
    for (size_t k = 0; k < achievers[a].size(); ++k) {
      const std::vector<int>& del = *units[achievers[a][k]].del;
      if (k == 0) {
        false_set = del;
      } else {
        std::vector<int> both;
        std::set_intersection(false_set.begin(), false_set.end(), del.begin(),
                              del.end(), std::back_inserter(both));
        false_set.swap(both);
      }
    }
    // E: the effects unusable while keeping `a`: those deleting it and
    // those needing a fact of the false set.
    std::vector<int> marked;
    for (int u : deleters[a]) marked.push_back(u);
    for (int f : false_set) {
      for (int u : users[f]) marked.push_back(u);
    }
    for (int u : marked) in_e[u] = 1;
    auto usable_achiever = [&](int f) {
      for (int u : achievers[f]) {
        if (!in_e[u]) return true;
      }
      return false;
    };
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      bool possible = false;
      for (int u : achievers[goal[j]]) {
        if (in_e[u]) continue;
        bool ok = true;
        for (int p : units[u].pre) {
          if (!usable_achiever(p)) {
            ok = false;
            break;
          }
        }
        if (ok) {
          possible = true;
          break;
        }
      }
      if (!possible) before[j][i] = 1;
    }
    for (int u : marked) in_e[u] = 0;
  }
  for (size_t k = 0; k < n; ++k) {
    for (size_t i = 0; i < n; ++i) {
      if (!before[i][k]) continue;
      for (size_t j = 0; j < n; ++j) {
        if (before[k][j]) before[i][j] = 1;
      }
    }
  }
  // Entries in order of how many goals come before; equal counts share one.
  std::vector<std::pair<int, int>> order;
  for (size_t i = 0; i < n; ++i) {
    int count = 0;
    for (size_t j = 0; j < n; ++j) count += (j != i && before[j][i]);
    order.emplace_back(count, goal[i]);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::vector<int>> agenda;
  for (size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || order[k].first != order[k - 1].first) agenda.emplace_back();
    agenda.back().push_back(order[k].second);
  }
  return agenda;
}

SearchResult Search(const Task& task, const SearchOptions& options) {
  Searcher searcher(task, options);
  return searcher.Run();
}

bool ApplyAction(const Task& task, int action, std::vector<int>* state) {
  const GroundAction& a = task.actions[action];
  auto holds = [&](const std::vector<int>& facts) {
    return std::includes(state->begin(), state->end(), facts.begin(),
                         facts.end());
  };
  if (!holds(a.pre)) return false;
  std::vector<const GroundEffect*> firing;
  for (const GroundEffect& e : a.effects) {
    if (holds(e.condition)) firing.push_back(&e);
  }
  std::vector<int> next;
  for (int f : *state) {
    bool deleted = false;
    for (const GroundEffect* e : firing) {
      deleted |= std::binary_search(e->del.begin(), e->del.end(), f);
    }
    if (!deleted) next.push_back(f);
  }
  for (const GroundEffect* e : firing) {
    next.insert(next.end(), e->add.begin(), e->add.end());
  }
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  *state = std::move(next);
  return true;
}

}  // namespace nmr_deliberation::planning

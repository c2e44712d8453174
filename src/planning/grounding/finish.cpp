#include "finish.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>

#include "normal_form.h"

namespace nmr_deliberation::planning::grounding {

namespace {

// The ground actions as flat lists for relaxed reachability: the actions
// needing each fact (users_begin), the effects whose condition needs it
// (cond_begin); effect ids are effect_begin[a] + e.
struct RelaxedGraph {
  std::vector<int> pre_count;      // per action, preconditions not reached
  std::vector<int> effect_begin;   // per action, its first effect id
  std::vector<int> effect_action;  // per effect id, its action
  std::vector<int> cond_count;     // per effect id, conditions not reached
  std::vector<int> users_begin, users;
  std::vector<int> cond_begin, cond_users;
};

// Counts, then prefix sums, of the users of each fact.
void CountUsers(const std::vector<GroundAction>& actions, size_t facts,
                RelaxedGraph* g) {
  const size_t na = actions.size();
  g->pre_count.resize(na);
  g->effect_begin.assign(na + 1, 0);
  g->users_begin.assign(facts + 1, 0);
  g->cond_begin.assign(facts + 1, 0);
  for (size_t a = 0; a < na; ++a) {
    const GroundAction& action = actions[a];
    g->pre_count[a] = static_cast<int>(action.pre.size());
    for (int f : action.pre) ++g->users_begin[f + 1];
    for (const GroundEffect& e : action.effects) {
      for (int f : e.condition) ++g->cond_begin[f + 1];
    }
    g->effect_begin[a + 1] =
        g->effect_begin[a] + static_cast<int>(action.effects.size());
  }
  for (size_t f = 0; f < facts; ++f) {
    g->users_begin[f + 1] += g->users_begin[f];
    g->cond_begin[f + 1] += g->cond_begin[f];
  }
}

RelaxedGraph MakeGraph(const std::vector<GroundAction>& actions, size_t facts) {
  RelaxedGraph g;
  CountUsers(actions, facts, &g);
  const size_t na = actions.size();
  g.users.resize(g.users_begin[facts]);
  g.cond_users.resize(g.cond_begin[facts]);
  g.cond_count.resize(g.effect_begin[na]);
  std::vector<int> user_fill(g.users_begin.begin(), g.users_begin.end() - 1);
  std::vector<int> cond_fill(g.cond_begin.begin(), g.cond_begin.end() - 1);
  for (size_t a = 0; a < na; ++a) {
    const GroundAction& action = actions[a];
    for (int f : action.pre) g.users[user_fill[f]++] = static_cast<int>(a);
    for (size_t e = 0; e < action.effects.size(); ++e) {
      const int id = g.effect_begin[a] + static_cast<int>(e);
      g.cond_count[id] = static_cast<int>(action.effects[e].condition.size());
      for (int f : action.effects[e].condition) {
        g.cond_users[cond_fill[f]++] = id;
      }
    }
  }
  g.effect_action.resize(g.effect_begin[na]);
  for (size_t a = 0; a < na; ++a) {
    for (int id = g.effect_begin[a]; id < g.effect_begin[a + 1]; ++id) {
      g.effect_action[id] = static_cast<int>(a);
    }
  }
  return g;
}

// Relaxed reachability from `init` (delete lists ignored): what facts can
// be reached, what actions applied; g->cond_count is then 0 for the
// effects that can fire.
class Reachability {
 public:
  Reachability(const std::vector<GroundAction>& actions, RelaxedGraph* g,
               size_t facts)
      : actions_(actions),
        g_(*g),
        reached(facts, 0),
        applicable(actions.size(), 0) {
    queue_.reserve(facts);
  }

  void Run(const std::vector<int>& init) {
    for (int f : init) Reach(f);
    for (size_t a = 0; a < actions_.size(); ++a) {
      if (g_.pre_count[a] == 0) MakeApplicable(static_cast<int>(a));
    }
    for (size_t q = 0; q < queue_.size(); ++q) {
      const int f = queue_[q];
      for (int k = g_.users_begin[f]; k < g_.users_begin[f + 1]; ++k) {
        const int a = g_.users[k];
        if (--g_.pre_count[a] == 0) MakeApplicable(a);
      }
      for (int k = g_.cond_begin[f]; k < g_.cond_begin[f + 1]; ++k) {
        const int id = g_.cond_users[k];
        if (--g_.cond_count[id] == 0 && applicable[g_.effect_action[id]]) {
          Fire(id);
        }
      }
    }
  }

 private:
  void Reach(int f) {
    if (!reached[f]) {
      reached[f] = 1;
      queue_.push_back(f);
    }
  }
  void Fire(int id) {
    const int a = g_.effect_action[id];
    for (int f : actions_[a].effects[id - g_.effect_begin[a]].add) Reach(f);
  }
  void MakeApplicable(int a) {
    applicable[a] = 1;
    for (int id = g_.effect_begin[a]; id < g_.effect_begin[a + 1]; ++id) {
      if (g_.cond_count[id] == 0) Fire(id);
    }
  }

  const std::vector<GroundAction>& actions_;
  RelaxedGraph& g_;
  std::vector<int> queue_;

 public:
  std::vector<char> reached;     // per fact
  std::vector<char> applicable;  // per action
};

// Drops the effects of the applicable actions that can never fire; returns
// how many actions are applicable.
int KeepReachableEffects(const Reachability& r, const RelaxedGraph& g,
                         std::vector<GroundAction>* actions) {
  int reachable_actions = 0;
  for (size_t a = 0; a < actions->size(); ++a) {
    if (!r.applicable[a]) continue;
    ++reachable_actions;
    GroundAction& action = (*actions)[a];
    size_t kept = 0;
    for (size_t e = 0; e < action.effects.size(); ++e) {
      if (g.cond_count[g.effect_begin[a] + e] != 0) continue;
      if (kept != e) action.effects[kept] = std::move(action.effects[e]);
      ++kept;
    }
    action.effects.resize(kept);
  }
  return reachable_actions;
}

// The new number of each fact kept, -1 for the others: facts kept are
// reachable, relevant (a precondition, condition or goal mentions them)
// and not always true (initially true and never deleted).
std::vector<int> KeptFacts(const Reachability& r,
                           const std::vector<GroundAction>& actions,
                           const std::vector<int>& init,
                           const std::vector<int>& goal) {
  const size_t nf = r.reached.size();
  std::vector<char> deleted(nf, 0), relevant(nf, 0), in_init(nf, 0);
  for (int f : init) in_init[f] = 1;
  for (size_t a = 0; a < actions.size(); ++a) {
    if (!r.applicable[a]) continue;
    const GroundAction& action = actions[a];
    for (int f : action.pre) relevant[f] = 1;
    for (const GroundEffect& e : action.effects) {
      for (int f : e.del) deleted[f] = 1;
      for (int f : e.condition) relevant[f] = 1;
    }
  }
  for (int g : goal) relevant[g] = 1;
  std::vector<int> new_id(nf, -1);
  int kept_facts = 0;
  for (size_t f = 0; f < nf; ++f) {
    const bool always = in_init[f] && !deleted[f];
    if (r.reached[f] && relevant[f] && !always) new_id[f] = kept_facts++;
  }
  return new_id;
}

// Facts renumbered in place, those not kept dropped; stays sorted (new ids
// keep the order).
void Remap(const std::vector<int>& new_id, std::vector<int>* v) {
  auto out = v->begin();
  for (int f : *v) {
    if (new_id[f] >= 0) *out++ = new_id[f];
  }
  v->erase(out, v->end());
}

// The applicable actions renumbered into `task`, without the effects left
// empty and the actions left with no effect.
void RenumberActions(const std::vector<int>& new_id,
                     const std::vector<char>& applicable, int reachable_actions,
                     std::vector<GroundAction>* actions, Task* task) {
  task->actions.reserve(reachable_actions);
  for (size_t a = 0; a < actions->size(); ++a) {
    if (!applicable[a]) continue;
    GroundAction& action = (*actions)[a];
    Remap(new_id, &action.pre);
    size_t kept = 0;
    for (size_t e = 0; e < action.effects.size(); ++e) {
      GroundEffect& effect = action.effects[e];
      Remap(new_id, &effect.condition);
      Remap(new_id, &effect.add);
      Remap(new_id, &effect.del);
      if (effect.add.empty() && effect.del.empty()) continue;
      if (kept != e) action.effects[kept] = std::move(effect);
      ++kept;
    }
    action.effects.resize(kept);
    if (kept == 0) continue;
    task->actions.push_back(std::move(action));
  }
}

// An effect's adds delete their negations, its deletes add theirs.
void AddNegations(const std::vector<int>& negation_of, GroundEffect* e) {
  const size_t adds = e->add.size(), dels = e->del.size();
  for (size_t i = 0; i < adds; ++i) {
    if (negation_of[e->add[i]] >= 0) e->del.push_back(negation_of[e->add[i]]);
  }
  for (size_t i = 0; i < dels; ++i) {
    if (negation_of[e->del[i]] >= 0) e->add.push_back(negation_of[e->del[i]]);
  }
  // Effects are normalized already: only a grown one changes.
  if (e->add.size() != adds || e->del.size() != dels) Normalize(e);
}

}  // namespace

void MaintainNegations(const FactTable& facts,
                       std::vector<GroundAction>* actions) {
  std::vector<int> negation_of(facts.size(), -1);
  bool any = false;
  for (size_t f = 0; f < facts.size(); ++f) {
    const int pos = facts.positive_of(static_cast<int>(f));
    if (pos >= 0) {
      negation_of[pos] = static_cast<int>(f);
      any = true;
    }
  }
  if (!any) return;
  for (GroundAction& a : *actions) {
    for (GroundEffect& e : a.effects) AddNegations(negation_of, &e);
  }
}

std::vector<int> InitialFacts(const NormalTask& task, const KeyMap& init_atoms,
                              FactTable* facts) {
  std::vector<int> init;
  for (const auto& [predicate, args] : task.init) {
    if (task.names.is_static[predicate]) continue;
    init.push_back(facts->Positive(AtomKey(predicate, args)));
  }
  for (size_t f = 0; f < facts->size(); ++f) {
    const int pos = facts->positive_of(static_cast<int>(f));
    if (pos >= 0 && !init_atoms.Contains(facts->key(pos))) {
      init.push_back(static_cast<int>(f));
    }
  }
  SortUnique(&init);
  return init;
}

void Finish(const Domain& domain, const FactTable& facts,
            const std::vector<int>& init, const std::vector<int>& goal,
            Names* names, std::vector<GroundAction>* actions,
            GroundingResult* result) {
  RelaxedGraph graph = MakeGraph(*actions, facts.size());
  Reachability reachability(*actions, &graph, facts.size());
  reachability.Run(init);
  for (int g : goal) {
    if (!reachability.reached[g]) {
      result->outcome = GroundingOutcome::kGoalFalse;
      return;
    }
  }
  const int reachable_actions =
      KeepReachableEffects(reachability, graph, actions);
  int reachable_facts = 0;
  for (char r : reachability.reached) reachable_facts += r;
  result->stats.reachable_facts = reachable_facts;
  result->stats.reachable_actions = reachable_actions;

  const std::vector<int> new_id = KeptFacts(reachability, *actions, init, goal);
  Task& task = result->task;
  task.facts.reserve(std::count_if(new_id.begin(), new_id.end(),
                                   [](int id) { return id >= 0; }));
  for (size_t f = 0; f < new_id.size(); ++f) {
    if (new_id[f] >= 0) {
      task.facts.push_back(facts.Name(static_cast<int>(f), *names));
    }
  }
  RenumberActions(new_id, reachability.applicable, reachable_actions, actions,
                  &task);
  for (int f : init) {
    if (new_id[f] >= 0) task.init.push_back(new_id[f]);
  }
  task.goal = goal;
  Remap(new_id, &task.goal);
  task.objects = std::move(names->objects);
  for (const Action& a : domain.actions) task.schema_names.push_back(a.name);
  result->stats.relevant_facts = static_cast<int>(task.facts.size());
}

}  // namespace nmr_deliberation::planning::grounding

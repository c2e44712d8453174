#include "instantiate.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <utility>

namespace nmr_deliberation::planning::grounding {

// A precondition literal checked once all its variables are bound.
struct Instantiator::Constraint {
  const CFormula* formula;
  bool negated;
};

// A positive atom constraint on the parameter bound at its depth, which
// appears once in it: answered by an AtomIndex, over the atoms reached so far
// (a predicate some effect adds) or over the initial atoms (any other).
struct Instantiator::IndexedConstraint {
  const CFormula* formula;
  bool reached;  // reached_index_, else init_index_
  int position;  // the argument holding the parameter
};

namespace {

// What Build knows of a precondition literal once the enumeration has
// checked the constraints: a static atom or an equality holds (it is a
// constraint), a positive fluent is the fact of its atom (if never added,
// its constraint found it initially true); anything else is evaluated.
enum class LiteralMode : char { kEvaluate, kHolds, kFact };

// Appends the literals of a conjunction (FALSE for anything else).
bool ConjunctionLiterals(const CFormula& f, bool neg,
                         std::vector<std::pair<const CFormula*, bool>>* out) {
  switch (f.kind) {
    case FormulaKind::kTrue:
    case FormulaKind::kAtom:
    case FormulaKind::kEquals:
      out->emplace_back(&f, neg);
      return true;
    case FormulaKind::kNot:
      return ConjunctionLiterals(f.children[0], !neg, out);
    case FormulaKind::kAnd:
      if (neg) return false;
      for (const CFormula& c : f.children) {
        if (!ConjunctionLiterals(c, false, out)) return false;
      }
      return true;
    default:
      return false;
  }
}

bool EffectLiterals(const CEffect& e, std::vector<const CEffect*>* out) {
  if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
    out->push_back(&e);
    return true;
  }
  if (e.kind != EffectKind::kAnd) return false;
  for (const CEffect& c : e.children) {
    if (!EffectLiterals(c, out)) return false;
  }
  return true;
}

// The parameters (slots below `parameters`) each constraint mentions.
template <typename C>
std::vector<std::vector<int>> ParametersOf(const std::vector<C>& constraints,
                                           size_t parameters) {
  std::vector<std::vector<int>> vars_of(constraints.size());
  for (size_t c = 0; c < constraints.size(); ++c) {
    for (int t : constraints[c].formula->terms) {
      if (t < 0 && static_cast<size_t>(-t - 1) < parameters) {
        vars_of[c].push_back(-t - 1);
      }
    }
  }
  return vars_of;
}

// What binding parameter `v` next is worth: 4 points for each constraint it
// completes, 1 for each other it appears in.
int BindingScore(const std::vector<std::vector<int>>& vars_of,
                 const std::vector<bool>& placed, int v) {
  int score = 0;
  for (const std::vector<int>& vars : vars_of) {
    bool uses = false, rest_placed = true;
    for (int u : vars) {
      if (u == v) {
        uses = true;
      } else if (!placed[u]) {
        rest_placed = false;
      }
    }
    if (uses) score += rest_placed ? 4 : 1;
  }
  return score;
}

// The parameters in binding order, greedily by BindingScore (the first of
// equal scores).
std::vector<int> BindingOrder(const std::vector<std::vector<int>>& vars_of,
                              size_t parameters) {
  std::vector<int> order;
  std::vector<bool> placed(parameters, false);
  for (size_t k = 0; k < parameters; ++k) {
    int best = -1, best_score = -1;
    for (size_t v = 0; v < parameters; ++v) {
      if (placed[v]) continue;
      const int score = BindingScore(vars_of, placed, static_cast<int>(v));
      if (score > best_score) {
        best = static_cast<int>(v);
        best_score = score;
      }
    }
    placed[best] = true;
    order.push_back(best);
  }
  return order;
}

// The depth (number of parameters bound) at which each constraint can be
// checked.
std::vector<size_t> CheckDepths(const std::vector<std::vector<int>>& vars_of,
                                const std::vector<int>& order) {
  std::vector<size_t> depths;
  for (const std::vector<int>& vars : vars_of) {
    size_t depth = 0;
    for (int u : vars) {
      const size_t pos =
          std::find(order.begin(), order.end(), u) - order.begin();
      depth = std::max(depth, pos + 1);
    }
    depths.push_back(depth);
  }
  return depths;
}

// How often `term` is an argument of `f`, and (for the last) where.
int Occurrences(const CFormula& f, int term, int* position) {
  int uses = 0;
  for (size_t i = 0; i < f.terms.size(); ++i) {
    if (f.terms[i] == term) {
      *position = static_cast<int>(i);
      ++uses;
    }
  }
  return uses;
}

}  // namespace

// What enumerating a schema's bindings needs, computed once.
struct Instantiator::Schema {
  const CompiledSchema* compiled = nullptr;
  std::vector<Constraint> constraints;
  std::vector<int> order;  // parameters in binding order
  // Per depth: the constraints an AtomIndex answers, and the others.
  std::vector<std::vector<IndexedConstraint>> indexed;
  std::vector<std::vector<const Constraint*>> at_depth;
  std::vector<std::vector<Key>> partial_keys;      // per depth, per indexed
  std::vector<std::vector<int>> bitset_ids;        // per depth, per indexed
  std::vector<std::vector<uint64_t>> domain_bits;  // per parameter
  // Predicates of the constraints looked up in reached_, and the sum of
  // their reached_count_ when the last pass began.
  std::vector<int> reached_predicates;
  long long seen_at_last_pass = 0;
  int passes = 0;
  // A precondition that is a conjunction of literals and an effect that
  // is a conjunction of atoms and negated atoms (STRIPS), as literals in
  // the order ToDnf and CollectEffects visit them; Build then skips the
  // normal forms.
  bool simple = false;
  std::vector<std::pair<const CFormula*, bool>> pre_literals;
  std::vector<LiteralMode> pre_modes;  // one per pre literal
  std::vector<const CEffect*> effect_literals;
  KeyMap built;  // bindings already grounded
};

Instantiator::Instantiator(const Domain& domain, const NormalTask& task,
                           FactTable* facts, std::vector<GroundAction>* actions,
                           Budget* budget)
    : domain_(domain),
      task_(task),
      names_(task.names),
      facts_(*facts),
      actions_(*actions),
      budget_(*budget),
      forms_(task.names, init_atoms_, &binding_, facts, budget) {}

Instantiator::~Instantiator() = default;

Expected<void> Instantiator::Run() {
  std::vector<Key> init_keys;
  IndexInitialAtoms(&init_keys);
  for (size_t s = 0; s < task_.schemas.size(); ++s) {
    schemas_.push_back(std::make_unique<Schema>());
    Prepare(static_cast<int>(s), schemas_.back().get());
  }
  for (const Key& k : init_keys) {
    const int p = static_cast<int>(KeyField(k, 0)) - 1;
    (names_.added[p] ? reached_index_ : init_index_).Add(k);
  }
  return ToFixpoint();
}

void Instantiator::IndexInitialAtoms(std::vector<Key>* keys) {
  keys->reserve(task_.init.size());
  for (const auto& [predicate, args] : task_.init) {
    keys->push_back(AtomKey(predicate, args));
    init_atoms_.Insert(keys->back(), 1);
  }
  reached_ = init_atoms_;
  const size_t objects = names_.objects.size();
  words_ = (objects + 63) / 64 == 0 ? 1 : (objects + 63) / 64;
  init_index_.Init(words_, names_.predicates.size());
  reached_index_.Init(words_, names_.predicates.size());
  reached_count_.assign(names_.predicates.size(), 0);
}

// Ground to a fixpoint. A schema is enumerated again only if an atom of a
// predicate its constraints look up in reached_ came in since its last pass
// began (otherwise the pass would find no new binding).
Expected<void> Instantiator::ToFixpoint() {
  size_t reached_before;
  do {
    reached_before = reached_.size();
    for (size_t s = 0; s < schemas_.size(); ++s) {
      Schema& schema = *schemas_[s];
      long long seen = 0;
      for (int p : schema.reached_predicates) seen += reached_count_[p];
      if (schema.passes > 0 && seen == schema.seen_at_last_pass) continue;
      schema.seen_at_last_pass = seen;
      ++schema.passes;
      if (auto r = InstantiateSchema(static_cast<int>(s), &schema); !r) {
        return r;
      }
    }
  } while (reached_.size() != reached_before);
  return {};
}

namespace {

// Top-level literals of a precondition checkable during enumeration.
template <typename C>
void CollectConstraints(const CFormula& f, bool neg, const Names& names,
                        std::vector<C>* out) {
  if (f.kind == FormulaKind::kAnd && !neg) {
    for (const CFormula& c : f.children) {
      CollectConstraints(c, neg, names, out);
    }
  } else if (f.kind == FormulaKind::kNot) {
    CollectConstraints(f.children[0], !neg, names, out);
  } else if (f.kind == FormulaKind::kEquals ||
             (f.kind == FormulaKind::kAtom &&
              (names.is_static[f.predicate] || !neg))) {
    out->push_back(C{&f, neg});
  }
}

}  // namespace

void Instantiator::Prepare(int schema, Schema* out) {
  const CompiledSchema& compiled = task_.schemas[schema];
  out->compiled = &compiled;
  const size_t n = compiled.domains.size();
  CollectConstraints(compiled.pre, false, names_, &out->constraints);
  // Parameters ordered so that constraints are checked early.
  const std::vector<std::vector<int>> vars_of =
      ParametersOf(out->constraints, n);
  out->order = BindingOrder(vars_of, n);
  out->at_depth.resize(n + 1);
  const std::vector<size_t> depths = CheckDepths(vars_of, out->order);
  for (size_t c = 0; c < out->constraints.size(); ++c) {
    out->at_depth[depths[c]].push_back(&out->constraints[c]);
  }
  IndexConstraints(out);
  for (const Constraint& c : out->constraints) {
    const CFormula& f = *c.formula;
    if (f.kind == FormulaKind::kAtom && names_.added[f.predicate] &&
        std::find(out->reached_predicates.begin(),
                  out->reached_predicates.end(),
                  f.predicate) == out->reached_predicates.end()) {
      out->reached_predicates.push_back(f.predicate);
    }
  }
  for (const std::vector<int>& domain : compiled.domains) {
    std::vector<uint64_t>& bits = out->domain_bits.emplace_back(words_, 0);
    for (int o : domain) bits[o >> 6] |= uint64_t{1} << (o & 63);
  }
  out->simple = ConjunctionLiterals(compiled.pre, false, &out->pre_literals) &&
                EffectLiterals(compiled.eff, &out->effect_literals);
  for (const auto& [f, neg] : out->pre_literals) {
    LiteralMode mode = LiteralMode::kEvaluate;
    if (f->kind == FormulaKind::kEquals ||
        (f->kind == FormulaKind::kAtom && names_.is_static[f->predicate])) {
      mode = LiteralMode::kHolds;
    } else if (f->kind == FormulaKind::kAtom && !neg) {
      mode = LiteralMode::kFact;
    }
    out->pre_modes.push_back(mode);
  }
}

// Positive atoms on the parameter just bound, which appears once in them,
// are looked up in an AtomIndex instead of checked.
void Instantiator::IndexConstraints(Schema* out) {
  const size_t n = out->order.size();
  out->indexed.resize(n + 1);
  for (size_t depth = 1; depth <= n; ++depth) {
    const int var_term = -out->order[depth - 1] - 1;
    std::vector<const Constraint*> rest;
    for (const Constraint* c : out->at_depth[depth]) {
      const CFormula& f = *c->formula;
      int position = -1;
      const int uses = Occurrences(f, var_term, &position);
      if (f.kind != FormulaKind::kAtom || c->negated || uses != 1) {
        rest.push_back(c);
        continue;
      }
      const bool reached = names_.added[f.predicate];
      (reached ? reached_index_ : init_index_).Want(f.predicate, position);
      out->indexed[depth].push_back(IndexedConstraint{&f, reached, position});
    }
    out->at_depth[depth] = std::move(rest);
  }
  out->partial_keys.resize(n + 1);
  out->bitset_ids.resize(n + 1);
  for (size_t depth = 0; depth <= n; ++depth) {
    out->partial_keys[depth].resize(out->indexed[depth].size());
    out->bitset_ids[depth].resize(out->indexed[depth].size());
  }
}

// Grounds every binding of the schema whose top-level preconditions hold
// on the atoms reached so far and that was not grounded before.
Expected<void> Instantiator::InstantiateSchema(int schema, Schema* data) {
  if (data->compiled->empty) return {};
  binding_.slots.assign(data->compiled->slots, -1);
  for (const Constraint* c : data->at_depth[0]) {
    if (!Holds(*c)) return {};
  }
  schema_ = schema;
  schema_data_ = data;
  return Enumerate(0);
}

bool Instantiator::Holds(const Constraint& c) {
  const CFormula& f = *c.formula;
  if (f.kind == FormulaKind::kAtom && names_.added[f.predicate]) {
    // A fluent that can be added: it must have been reached.
    return c.negated || reached_.Contains(binding_.KeyOf(f));
  }
  const int v = forms_.KnownValue(f);
  if (v < 0) return true;
  return (v == 1) != c.negated;
}

bool Instantiator::AllHold(const std::vector<const Constraint*>& checked) {
  for (const Constraint* c : checked) {
    if (!Holds(*c)) return false;
  }
  return true;
}

// The bitset ids of the indexed constraints at `depth` under the binding
// into the schema's bitset_ids; false if one has no atom.
bool Instantiator::FindBitsets(size_t depth) {
  Schema& data = *schema_data_;
  const std::vector<IndexedConstraint>& indexed = data.indexed[depth];
  Key* keys = data.partial_keys[depth].data();
  int* ids = data.bitset_ids[depth].data();
  for (size_t k = 0; k < indexed.size(); ++k) {
    const IndexedConstraint& c = indexed[k];
    keys[k] = binding_.KeyOf(*c.formula);
    ClearKeyField(&keys[k], c.position + 1);
    ids[k] = (c.reached ? reached_index_ : init_index_).Find(keys[k]);
    if (ids[k] < 0) return false;
  }
  return true;
}

Expected<void> Instantiator::Enumerate(size_t depth) {
  Schema& data = *schema_data_;
  const std::vector<int>& slots = binding_.slots;
  if (depth == data.order.size()) {
    Key key;
    for (size_t k = 0; k < data.order.size(); ++k) {
      PutKeyField(&key, k, slots[k] + 1);
    }
    if (!data.built.Insert(key, 1)) return {};
    return Build(data.order.size(), data.compiled->pre, data.compiled->eff);
  }
  const int var = data.order[depth];
  // The objects of the parameter's type, in order, that pass the indexed
  // constraints (their other arguments are bound already) and then the
  // others. The bitsets are read again after each recursion: a binding
  // grounded in it may have reached an atom that admits a later object.
  const std::vector<IndexedConstraint>& indexed = data.indexed[depth + 1];
  // No object passes now, so none is grounded and none will.
  if (!FindBitsets(depth + 1)) return {};
  const int* ids = data.bitset_ids[depth + 1].data();
  const size_t num_indexed = indexed.size();
  const std::vector<const Constraint*>& checked = data.at_depth[depth + 1];
  const uint64_t* domain = data.domain_bits[var].data();
  const size_t words = words_;
  size_t w = 0;
  uint64_t from_bit = ~uint64_t{0};  // the bits of word w still to visit
  while (w < words) {
    uint64_t m = domain[w] & from_bit;
    for (size_t k = 0; k < num_indexed && m != 0; ++k) {
      m &= (indexed[k].reached ? reached_index_ : init_index_).Bits(ids[k])[w];
    }
    if (m == 0) {
      ++w;
      from_bit = ~uint64_t{0};
      continue;
    }
    const int bit = __builtin_ctzll(m);
    from_bit = bit == 63 ? 0 : ~uint64_t{0} << (bit + 1);
    if (budget_.Spent(0)) return budget_.Error("");
    binding_.slots[var] = static_cast<int>(w * 64 + bit);
    if (!AllHold(checked)) continue;
    if (auto r = Enumerate(depth + 1); !r) return r;
  }
  return {};
}

// Build for a simple schema: one action, one unconditional effect, facts
// created in the order the normal forms would create them.
void Instantiator::BuildSimple(size_t num_params, const Schema& data) {
  GroundAction a;
  a.pre.reserve(data.pre_literals.size());
  for (size_t k = 0; k < data.pre_literals.size(); ++k) {
    const auto& [f, neg] = data.pre_literals[k];
    const LiteralMode mode = data.pre_modes[k];
    if (mode == LiteralMode::kHolds) continue;
    if (mode == LiteralMode::kFact) {
      a.pre.push_back(facts_.Positive(binding_.KeyOf(*f)));
      continue;
    }
    int fact = -1;
    const int v = forms_.Literal(*f, neg, &fact);
    if (v == 0) return;  // FALSE: the remaining literals are not visited
    if (v == 2) a.pre.push_back(fact);
  }
  SortUnique(&a.pre);
  a.schema = schema_;
  a.args.assign(binding_.slots.begin(), binding_.slots.begin() + num_params);
  a.effects.reserve(1);
  GroundEffect& e = a.effects.emplace_back();
  // Room for the negated facts the last phase may add.
  e.add.reserve(data.effect_literals.size());
  e.del.reserve(data.effect_literals.size());
  for (const CEffect* lit : data.effect_literals) {
    const int fact =
        facts_.Positive(binding_.AtomKey(lit->predicate, lit->terms));
    (lit->kind == EffectKind::kAdd ? e.add : e.del).push_back(fact);
  }
  Normalize(&e);
  for (int f : e.add) Reach(f);
  Keep(std::move(a));
}

void Instantiator::Keep(GroundAction action) {
  budget_.Hold(action);
  actions_.push_back(std::move(action));
}

void Instantiator::Reach(int fact) {
  const Key& key = facts_.key(fact);
  if (!reached_.Insert(key, 1)) return;
  const int predicate = static_cast<int>(KeyField(key, 0)) - 1;
  ++reached_count_[predicate];
  if (reached_index_.Wanted(predicate)) reached_index_.Add(key);
}

namespace {

// The actions of one binding: one per disjunct of the precondition, each
// with the effects whose condition the disjunct does not already imply as
// conditional effects, the others merged into its first, unconditional,
// effect.
GroundAction ActionFor(int schema, const std::vector<int>& args, Conj pre,
                       const std::map<Conj, EffectSets>& effects) {
  GroundAction a;
  a.schema = schema;
  a.args = args;
  a.pre = std::move(pre);
  GroundEffect unconditional;
  for (const auto& [cond, sets] : effects) {
    Conj rest;
    std::set_difference(cond.begin(), cond.end(), a.pre.begin(), a.pre.end(),
                        std::back_inserter(rest));
    if (rest.empty()) {
      unconditional.add.insert(unconditional.add.end(), sets.add.begin(),
                               sets.add.end());
      unconditional.del.insert(unconditional.del.end(), sets.del.begin(),
                               sets.del.end());
    } else {
      a.effects.push_back(GroundEffect{rest, sets.add, sets.del});
    }
  }
  a.effects.insert(a.effects.begin(), std::move(unconditional));
  for (GroundEffect& e : a.effects) Normalize(&e);
  return a;
}

}  // namespace

Expected<void> Instantiator::Build(size_t num_params, const CFormula& pre,
                                   const CEffect& eff) {
  if (schema_data_->simple) {
    BuildSimple(num_params, *schema_data_);
    return {};
  }
  const Action& action = domain_.actions[schema_];
  const std::vector<int> args(binding_.slots.begin(),
                              binding_.slots.begin() + num_params);
  Dnf pre_dnf;
  if (!forms_.ToDnf(pre, false, &pre_dnf)) {
    return budget_.Error(ToString(action.location) + ": the precondition of '" +
                         action.name + "' has too large a normal form");
  }
  if (pre_dnf.empty()) return {};
  for (const Conj& c : pre_dnf) {
    if (c.empty()) {
      pre_dnf.assign(1, Conj{});
      break;
    }
  }
  std::map<Conj, EffectSets> effects;
  Dnf top(1);
  if (!forms_.CollectEffects(eff, top, &effects)) {
    return budget_.Error(ToString(action.location) + ": the effect of '" +
                         action.name + "' has too large a normal form");
  }
  for (Conj& p : pre_dnf) {
    GroundAction a = ActionFor(schema_, args, std::move(p), effects);
    for (const GroundEffect& e : a.effects) {
      for (int f : e.add) Reach(f);
    }
    Keep(std::move(a));
  }
  if (budget_.Spent(0)) return budget_.Error("");
  return {};
}

Expected<GroundGoal> Instantiator::Goal(const std::string& file) {
  binding_.slots.assign(task_.goal_slots, -1);
  Dnf dnf;
  if (!forms_.ToDnf(task_.goal, false, &dnf)) {
    return budget_.Error(file + ": the goal's normal form is too large");
  }
  GroundGoal goal;
  if (dnf.empty()) {
    goal.outcome = GroundingOutcome::kGoalFalse;
    return goal;
  }
  for (const Conj& c : dnf) {
    if (c.empty()) {
      goal.outcome = GroundingOutcome::kGoalTrue;
      return goal;
    }
  }
  if (dnf.size() == 1) {
    goal.facts = dnf[0];
    return goal;
  }
  const int reached = facts_.NewFact(-1);
  for (const Conj& c : dnf) {
    GroundAction a;
    a.pre = c;
    a.effects.push_back(GroundEffect{{}, {reached}, {}});
    actions_.push_back(std::move(a));
  }
  goal.facts = {reached};
  return goal;
}

}  // namespace nmr_deliberation::planning::grounding

// Grounding: schemas instantiated with static pruning, ADL compiled to
// disjunctive normal form, relaxed reachability, static and irrelevant facts
// removed, facts renumbered densely.
#include "nmr_deliberation/planning/grounding.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace nmr_deliberation::planning {

namespace {

constexpr size_t kMaxNormalForm = 200000;

using Conj = std::vector<int>;
using Dnf = std::vector<Conj>;

// A formula with names resolved: term >= 0 is an object, term < 0 the
// variable slot -term-1.
struct CFormula {
  FormulaKind kind = FormulaKind::kTrue;
  int predicate = -1;
  std::vector<int> terms;
  std::vector<int> slots;                 // quantified variables
  std::vector<std::vector<int>> domains;  // their objects
  std::vector<CFormula> children;
};

struct CEffect {
  EffectKind kind = EffectKind::kAnd;
  int predicate = -1;
  std::vector<int> terms;
  std::vector<int> slots;
  std::vector<std::vector<int>> domains;
  CFormula condition;
  std::vector<CEffect> children;
};

// An atom (predicate, then arguments) or a binding, 16 bits per number.
struct Key {
  uint64_t w[4] = {0, 0, 0, 0};
  bool operator==(const Key& o) const {
    return w[0] == o.w[0] && w[1] == o.w[1] && w[2] == o.w[2] && w[3] == o.w[3];
  }
};
constexpr size_t kMaxKeyNumbers = 16;

uint64_t HashKey(const Key& k) {
  uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (uint64_t x : k.w) {
    h ^= x;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
  }
  return h;
}

// Open-addressing map from keys to ints.
class KeyMap {
 public:
  KeyMap() : slots_(64), used_(64, 0) {}
  size_t size() const { return size_; }
  const int* Find(const Key& k) const {
    const size_t mask = slots_.size() - 1;
    for (size_t i = HashKey(k) & mask;; i = (i + 1) & mask) {
      if (!used_[i]) return nullptr;
      if (slots_[i].first == k) return &slots_[i].second;
    }
  }
  bool Contains(const Key& k) const { return Find(k) != nullptr; }
  // False if already present (the value is kept).
  bool Insert(const Key& k, int value) {
    if ((size_ + 1) * 2 > slots_.size()) Grow();
    const size_t mask = slots_.size() - 1;
    size_t i = HashKey(k) & mask;
    for (; used_[i]; i = (i + 1) & mask) {
      if (slots_[i].first == k) return false;
    }
    used_[i] = 1;
    slots_[i] = {k, value};
    ++size_;
    return true;
  }

 private:
  void Grow() {
    std::vector<std::pair<Key, int>> old;
    for (size_t i = 0; i < slots_.size(); ++i) {
      if (used_[i]) old.push_back(slots_[i]);
    }
    slots_.assign(slots_.size() * 2, {});
    used_.assign(slots_.size(), 0);
    size_ = 0;
    for (const auto& [k, v] : old) Insert(k, v);
  }
  std::vector<std::pair<Key, int>> slots_;
  std::vector<char> used_;
  size_t size_ = 0;
};

struct Constraint {  // checked once all its variables are bound
  const CFormula* formula;
  bool negated;
};

Conj Merge(const Conj& a, const Conj& b) {
  Conj out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(),
                 std::back_inserter(out));
  return out;
}

class Grounder {
 public:
  Grounder(const Domain& domain, const Problem& problem)
      : domain_(domain), problem_(problem) {}

  Expected<GroundingResult> Run() {
    if (auto r = SetUpObjects(); !r) return Unexpected(r.error());
    SetUpPredicates();
    if (objects_.size() >= 65535 || predicate_names_.size() >= 65535) {
      return Unexpected(ErrorCode::kResource,
                        problem_.file +
                            ": more than 65534 objects or "
                            "predicates");
    }
    for (const Predicate& p : domain_.predicates) {
      if (p.parameters.size() + 1 > kMaxKeyNumbers) {
        return Unexpected(ErrorCode::kResource,
                          ToString(p.location) + ": predicate '" + p.name +
                              "' has more than 15 parameters");
      }
    }
    for (const Action& a : domain_.actions) {
      if (a.parameters.size() > kMaxKeyNumbers) {
        return Unexpected(ErrorCode::kResource,
                          ToString(a.location) + ": action '" + a.name +
                              "' has more than 16 parameters");
      }
    }
    for (const GroundAtom& atom : problem_.init) {
      std::vector<int> args;
      for (const std::string& a : atom.args) args.push_back(object_index_[a]);
      const int p = predicate_index_[atom.predicate];
      init_atoms_.Insert(MakeKey(p, args), 1);
    }
    reached_ = init_atoms_;
    std::vector<std::unique_ptr<Schema>> schemas;
    for (size_t s = 0; s < domain_.actions.size(); ++s) {
      schemas.push_back(std::make_unique<Schema>());
      if (auto r = PrepareSchema(static_cast<int>(s), schemas.back().get());
          !r) {
        return Unexpected(r.error());
      }
    }
    // Ground to a fixpoint: a binding is grounded once its top-level
    // preconditions are among the atoms its predecessors can add.
    size_t reached_before;
    do {
      reached_before = reached_.size();
      for (size_t s = 0; s < schemas.size(); ++s) {
        if (auto r = InstantiateSchema(static_cast<int>(s), schemas[s].get());
            !r) {
          return Unexpected(r.error());
        }
      }
    } while (reached_.size() != reached_before);
    result_.stats.schemas = static_cast<int>(domain_.actions.size());
    result_.stats.candidates = static_cast<long long>(actions_.size());
    // The goal.
    CFormula goal;
    max_slots_ = 0;
    std::vector<std::pair<std::string, int>> scope;
    if (auto r = Compile(problem_.goal, &scope, &goal); !r) {
      return Unexpected(r.error());
    }
    slots_.assign(max_slots_ + 1, -1);
    Dnf goal_dnf;
    if (!ToDnf(goal, false, &goal_dnf)) {
      return Unexpected(
          ErrorCode::kResource,
          problem_.file + ": the goal's normal form is too large");
    }
    if (goal_dnf.empty()) {
      result_.outcome = GroundingOutcome::kGoalFalse;
      return std::move(result_);
    }
    for (const Conj& c : goal_dnf) {
      if (c.empty()) {
        result_.outcome = GroundingOutcome::kGoalTrue;
        return std::move(result_);
      }
    }
    int goal_fact = -1;
    if (goal_dnf.size() == 1) {
      goal_ = goal_dnf[0];
    } else {
      goal_fact = NewFact("(goal-reached)", -1);
      for (const Conj& c : goal_dnf) {
        GroundAction a;
        a.pre = c;
        a.effects.push_back(GroundEffect{{}, {goal_fact}, {}});
        actions_.push_back(std::move(a));
      }
      goal_ = {goal_fact};
    }
    MaintainNegations();
    std::vector<int> init;
    for (const GroundAtom& atom : problem_.init) {
      const int p = predicate_index_[atom.predicate];
      if (static_[p]) continue;
      std::vector<int> args;
      for (const std::string& a : atom.args) args.push_back(object_index_[a]);
      init.push_back(PositiveFact(p, args));
    }
    for (size_t f = 0; f < fact_positive_.size(); ++f) {
      const int pos = fact_positive_[f];
      if (pos >= 0 && !init_atoms_.Contains(fact_key_[pos])) {
        init.push_back(static_cast<int>(f));
      }
    }
    std::sort(init.begin(), init.end());
    init.erase(std::unique(init.begin(), init.end()), init.end());
    Finish(init);
    return std::move(result_);
  }

 private:
  Expected<void> SetUpObjects() {
    // Type closure: each type's ancestors.
    std::unordered_map<std::string, std::vector<std::string>> parents;
    for (const TypeDecl& t : domain_.types) {
      for (const std::string& p : t.parents) parents[t.name].push_back(p);
    }
    auto ancestors = [&](const std::string& type) {
      std::vector<std::string> out{type};
      for (size_t i = 0; i < out.size(); ++i) {
        auto it = parents.find(out[i]);
        if (it == parents.end()) continue;
        for (const std::string& p : it->second) {
          if (std::find(out.begin(), out.end(), p) == out.end()) {
            out.push_back(p);
          }
        }
      }
      return out;
    };
    for (const TypedName& o : AllObjects(domain_, problem_)) {
      const int id = static_cast<int>(objects_.size());
      objects_.push_back(o.name);
      object_index_[o.name] = id;
      std::vector<std::string> all{"object"};
      for (const std::string& t : o.types) {
        for (const std::string& a : ancestors(t)) {
          if (std::find(all.begin(), all.end(), a) == all.end()) {
            all.push_back(a);
          }
        }
      }
      for (const std::string& t : all) type_objects_[t].push_back(id);
    }
    return {};
  }

  void SetUpPredicates() {
    for (const Predicate& p : domain_.predicates) {
      predicate_index_[p.name] = static_cast<int>(predicate_names_.size());
      predicate_names_.push_back(p.name);
    }
    static_.assign(predicate_names_.size(), true);
    added_.assign(predicate_names_.size(), false);
    for (const Action& a : domain_.actions) MarkFluents(a.effect);
  }

  void MarkFluents(const Effect& e) {
    if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
      const int p = predicate_index_[e.predicate];
      static_[p] = false;
      if (e.kind == EffectKind::kAdd) added_[p] = true;
    }
    for (const Effect& c : e.children) MarkFluents(c);
  }

  std::vector<int> ObjectsOf(const std::vector<std::string>& types) {
    std::vector<int> out;
    for (const std::string& t : types) {
      auto it = type_objects_.find(t);
      if (it != type_objects_.end()) {
        out.insert(out.end(), it->second.begin(), it->second.end());
      }
    }
    if (types.size() > 1) {
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
    return out;
  }

  int Slot(std::vector<std::pair<std::string, int>>* scope,
           const std::string& name) {
    const int slot = static_cast<int>(scope->size());
    scope->emplace_back(name, slot);
    return slot;
  }

  Expected<int> ResolveTerm(
      const Term& t, const std::vector<std::pair<std::string, int>>& scope,
      const SourceLocation& location) {
    if (t.is_variable()) {
      for (auto it = scope.rbegin(); it != scope.rend(); ++it) {
        if (it->first == t.name) return -it->second - 1;
      }
      return Unexpected(
          ErrorCode::kSemantic,
          ToString(location) + ": undeclared parameter '" + t.name + "'");
    }
    auto it = object_index_.find(t.name);
    if (it == object_index_.end()) {
      return Unexpected(
          ErrorCode::kSemantic,
          ToString(location) + ": undeclared object '" + t.name + "'");
    }
    return it->second;
  }

  Expected<void> Compile(const Formula& f,
                         std::vector<std::pair<std::string, int>>* scope,
                         CFormula* out) {
    out->kind = f.kind;
    if (f.kind == FormulaKind::kAtom)
      out->predicate = predicate_index_[f.predicate];
    for (const Term& t : f.terms) {
      auto r = ResolveTerm(t, *scope, f.location);
      if (!r) return Unexpected(r.error());
      out->terms.push_back(*r);
    }
    const size_t depth = scope->size();
    for (const TypedName& v : f.variables) {
      out->slots.push_back(Slot(scope, v.name));
      out->domains.push_back(ObjectsOf(v.types));
    }
    for (const Formula& c : f.children) {
      if (auto r = Compile(c, scope, &out->children.emplace_back()); !r) {
        return r;
      }
    }
    max_slots_ = std::max(max_slots_, scope->size());
    scope->resize(depth);
    return {};
  }

  Expected<void> CompileEffect(const Effect& e,
                               std::vector<std::pair<std::string, int>>* scope,
                               CEffect* out) {
    out->kind = e.kind;
    if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
      out->predicate = predicate_index_[e.predicate];
    }
    for (const Term& t : e.terms) {
      auto r = ResolveTerm(t, *scope, e.location);
      if (!r) return Unexpected(r.error());
      out->terms.push_back(*r);
    }
    const size_t depth = scope->size();
    for (const TypedName& v : e.variables) {
      out->slots.push_back(Slot(scope, v.name));
      out->domains.push_back(ObjectsOf(v.types));
    }
    if (e.kind == EffectKind::kWhen) {
      if (auto r = Compile(e.condition, scope, &out->condition); !r) return r;
    }
    for (const Effect& c : e.children) {
      if (auto r = CompileEffect(c, scope, &out->children.emplace_back()); !r) {
        return r;
      }
    }
    max_slots_ = std::max(max_slots_, scope->size());
    scope->resize(depth);
    return {};
  }

  static void Put(Key* k, size_t i, int value) {
    k->w[i >> 2] |= static_cast<uint64_t>(value) << ((i & 3) * 16);
  }

  const Key& MakeKey(int predicate, const std::vector<int>& args) {
    key_ = Key{};
    Put(&key_, 0, predicate + 1);
    for (size_t i = 0; i < args.size(); ++i) Put(&key_, i + 1, args[i] + 1);
    return key_;
  }

  const Key& KeyOf(const CFormula& f) {
    args_.clear();
    for (int t : f.terms) args_.push_back(t >= 0 ? t : slots_[-t - 1]);
    return MakeKey(f.predicate, args_);
  }

  int NewFact(std::string name, int positive) {
    const int id = static_cast<int>(fact_names_.size());
    fact_names_.push_back(std::move(name));
    fact_positive_.push_back(positive);
    fact_key_.emplace_back();
    return id;
  }

  std::string AtomName(int predicate, const std::vector<int>& args) const {
    std::string s = "(" + predicate_names_[predicate];
    for (int a : args) s += " " + objects_[a];
    return s + ")";
  }

  int PositiveFact(int predicate, const std::vector<int>& args) {
    const Key key = MakeKey(predicate, args);
    if (const int* id = positive_.Find(key)) return *id;
    const int id = NewFact(AtomName(predicate, args), -1);
    fact_key_[id] = key;
    positive_.Insert(key, id);
    return id;
  }

  int NegativeFact(int predicate, const std::vector<int>& args) {
    const int pos = PositiveFact(predicate, args);
    if (const int* id = negative_.Find(fact_key_[pos])) return *id;
    const int id = NewFact("(not " + fact_names_[pos] + ")", pos);
    negative_.Insert(fact_key_[pos], id);
    return id;
  }

  bool StaticTrue(const CFormula& f) { return init_atoms_.Contains(KeyOf(f)); }

  // Literal truth for pruning: std::nullopt-like -1 when unknown.
  int KnownValue(const CFormula& f) {
    if (f.kind == FormulaKind::kEquals) {
      const int a = f.terms[0] >= 0 ? f.terms[0] : slots_[-f.terms[0] - 1];
      const int b = f.terms[1] >= 0 ? f.terms[1] : slots_[-f.terms[1] - 1];
      return a == b ? 1 : 0;
    }
    if (static_[f.predicate]) return StaticTrue(f) ? 1 : 0;
    if (!added_[f.predicate]) {
      // Only ever deleted: can hold only if it holds initially.
      return StaticTrue(f) ? -1 : 0;
    }
    return -1;
  }

  bool Product(Dnf* acc, const Dnf& other) {
    if (other.size() == 1 && other[0].empty()) return true;
    Dnf out;
    for (const Conj& a : *acc) {
      for (const Conj& b : other) {
        out.push_back(Merge(a, b));
        if (out.size() > kMaxNormalForm) return false;
      }
    }
    *acc = std::move(out);
    return true;
  }

  bool Quantified(const CFormula& f, size_t var, bool conjunctive, bool neg,
                  Dnf* out) {
    if (var == f.slots.size()) {
      Dnf child;
      if (!ToDnf(f.children[0], neg, &child)) return false;
      if (conjunctive) return Product(out, child);
      out->insert(out->end(), child.begin(), child.end());
      return out->size() <= kMaxNormalForm;
    }
    for (int o : f.domains[var]) {
      slots_[f.slots[var]] = o;
      if (!Quantified(f, var + 1, conjunctive, neg, out)) return false;
      if (conjunctive && out->empty()) return true;
    }
    return true;
  }

  // The formula (negated if `neg`) under the current slots, in DNF over
  // fluent literals. {} is FALSE, {{}} is TRUE.
  bool ToDnf(const CFormula& f, bool neg, Dnf* out) {
    out->clear();
    switch (f.kind) {
      case FormulaKind::kTrue:
        if (!neg) out->emplace_back();
        return true;
      case FormulaKind::kEquals: {
        if ((KnownValue(f) == 1) != neg) out->emplace_back();
        return true;
      }
      case FormulaKind::kAtom: {
        if (static_[f.predicate]) {
          if (StaticTrue(f) != neg) out->emplace_back();
          return true;
        }
        args_.clear();
        for (int t : f.terms) args_.push_back(t >= 0 ? t : slots_[-t - 1]);
        std::vector<int> args = args_;
        if (!added_[f.predicate] && !StaticTrue(f)) {
          if (neg) out->emplace_back();  // never added, never true
          return true;
        }
        out->push_back({neg ? NegativeFact(f.predicate, args)
                            : PositiveFact(f.predicate, args)});
        return true;
      }
      case FormulaKind::kNot:
        return ToDnf(f.children[0], !neg, out);
      case FormulaKind::kAnd:
      case FormulaKind::kOr: {
        const bool conjunctive = (f.kind == FormulaKind::kAnd) != neg;
        if (conjunctive) out->emplace_back();
        for (const CFormula& c : f.children) {
          Dnf child;
          if (!ToDnf(c, neg, &child)) return false;
          if (conjunctive) {
            if (child.empty()) {
              out->clear();
              return true;
            }
            if (!Product(out, child)) return false;
          } else {
            for (Conj& k : child) {
              if (k.empty()) {
                out->assign(1, Conj{});
                return true;
              }
              out->push_back(std::move(k));
            }
            if (out->size() > kMaxNormalForm) return false;
          }
        }
        return true;
      }
      case FormulaKind::kImply: {
        // a -> b  ==  (not a) or b;  not (a -> b)  ==  a and (not b)
        Dnf a, b;
        if (!ToDnf(f.children[0], !neg, &a)) return false;
        if (!ToDnf(f.children[1], neg, &b)) return false;
        if (!neg) {
          *out = std::move(a);
          for (Conj& k : b) out->push_back(std::move(k));
          for (const Conj& k : *out) {
            if (k.empty()) {
              out->assign(1, Conj{});
              break;
            }
          }
          return out->size() <= kMaxNormalForm;
        }
        *out = std::move(a);
        if (out->empty()) return true;
        if (b.empty()) {
          out->clear();
          return true;
        }
        return Product(out, b);
      }
      case FormulaKind::kExists:
      case FormulaKind::kForall: {
        const bool conjunctive = (f.kind == FormulaKind::kForall) != neg;
        if (conjunctive) out->emplace_back();
        return Quantified(f, 0, conjunctive, neg, out);
      }
    }
    return true;
  }

  struct EffectSets {
    std::vector<int> add, del;
  };

  bool CollectEffects(const CEffect& e, const Dnf& condition,
                      std::map<Conj, EffectSets>* out) {
    switch (e.kind) {
      case EffectKind::kAnd:
        for (const CEffect& c : e.children) {
          if (!CollectEffects(c, condition, out)) return false;
        }
        return true;
      case EffectKind::kAdd:
      case EffectKind::kDelete: {
        args_.clear();
        for (int t : e.terms) args_.push_back(t >= 0 ? t : slots_[-t - 1]);
        std::vector<int> args = args_;
        const int fact = PositiveFact(e.predicate, args);
        for (const Conj& c : condition) {
          EffectSets& sets = (*out)[c];
          (e.kind == EffectKind::kAdd ? sets.add : sets.del).push_back(fact);
        }
        return true;
      }
      case EffectKind::kForall:
        return ForallEffects(e, 0, condition, out);
      case EffectKind::kWhen: {
        Dnf c;
        if (!ToDnf(e.condition, false, &c)) return false;
        if (c.empty()) return true;
        Dnf combined = condition;
        if (!Product(&combined, c)) return false;
        return CollectEffects(e.children[0], combined, out);
      }
    }
    return true;
  }

  bool ForallEffects(const CEffect& e, size_t var, const Dnf& condition,
                     std::map<Conj, EffectSets>* out) {
    if (var == e.slots.size()) {
      return CollectEffects(e.children[0], condition, out);
    }
    for (int o : e.domains[var]) {
      slots_[e.slots[var]] = o;
      if (!ForallEffects(e, var + 1, condition, out)) return false;
    }
    return true;
  }

  // Top-level literals of a precondition checkable during enumeration.
  void CollectConstraints(const CFormula& f, bool neg,
                          std::vector<Constraint>* out) {
    if (f.kind == FormulaKind::kAnd && !neg) {
      for (const CFormula& c : f.children) CollectConstraints(c, neg, out);
    } else if (f.kind == FormulaKind::kNot) {
      CollectConstraints(f.children[0], !neg, out);
    } else if (f.kind == FormulaKind::kEquals ||
               (f.kind == FormulaKind::kAtom &&
                (static_[f.predicate] || !neg))) {
      out->push_back(Constraint{&f, neg});
    }
  }

  // What enumerating a schema's bindings needs, computed once.
  struct Schema {
    CFormula pre;
    CEffect eff;
    std::vector<std::vector<int>> domains;
    std::vector<Constraint> constraints;
    std::vector<int> order;  // parameters in binding order
    std::vector<std::vector<const Constraint*>> at_depth;
    KeyMap built;  // bindings already grounded
    size_t slots = 0;
    bool empty = false;  // a parameter type without objects
  };

  Expected<void> PrepareSchema(int schema, Schema* out) {
    const Action& action = domain_.actions[schema];
    std::vector<std::pair<std::string, int>> scope;
    for (const TypedName& p : action.parameters) {
      Slot(&scope, p.name);
      out->domains.push_back(ObjectsOf(p.types));
      if (out->domains.back().empty()) out->empty = true;
    }
    max_slots_ = scope.size();
    if (auto r = Compile(action.precondition, &scope, &out->pre); !r) return r;
    if (auto r = CompileEffect(action.effect, &scope, &out->eff); !r) return r;
    out->slots = max_slots_ + 1;
    const size_t n = action.parameters.size();
    // Order parameters so that constraints are checked early.
    CollectConstraints(out->pre, false, &out->constraints);
    const std::vector<Constraint>& constraints = out->constraints;
    std::vector<std::vector<int>> vars_of(constraints.size());
    for (size_t c = 0; c < constraints.size(); ++c) {
      for (int t : constraints[c].formula->terms) {
        if (t < 0 && static_cast<size_t>(-t - 1) < n) {
          vars_of[c].push_back(-t - 1);
        }
      }
    }
    std::vector<int>& order = out->order;
    std::vector<bool> placed(n, false);
    for (size_t k = 0; k < n; ++k) {
      int best = -1, best_score = -1;
      for (size_t v = 0; v < n; ++v) {
        if (placed[v]) continue;
        int score = 0;
        for (size_t c = 0; c < constraints.size(); ++c) {
          bool uses = false, rest_placed = true;
          for (int u : vars_of[c]) {
            if (u == static_cast<int>(v)) {
              uses = true;
            } else if (!placed[u]) {
              rest_placed = false;
            }
          }
          if (uses) score += rest_placed ? 4 : 1;
        }
        if (score > best_score) {
          best = static_cast<int>(v);
          best_score = score;
        }
      }
      placed[best] = true;
      order.push_back(best);
    }
    // Constraints checked at each depth.
    out->at_depth.resize(n + 1);
    for (size_t c = 0; c < constraints.size(); ++c) {
      size_t depth = 0;
      for (int u : vars_of[c]) {
        const size_t pos =
            std::find(order.begin(), order.end(), u) - order.begin();
        depth = std::max(depth, pos + 1);
      }
      out->at_depth[depth].push_back(&constraints[c]);
    }
    return {};
  }

  // Grounds every binding of the schema whose top-level preconditions hold
  // on the atoms reached so far and that was not grounded before.
  Expected<void> InstantiateSchema(int schema, Schema* data) {
    if (data->empty) return {};
    slots_.assign(data->slots, -1);
    for (const Constraint* c : data->at_depth[0]) {
      if (!Holds(*c)) return {};
    }
    schema_ = schema;
    schema_data_ = data;
    return Enumerate(0);
  }

  bool Holds(const Constraint& c) {
    const CFormula& f = *c.formula;
    if (f.kind == FormulaKind::kAtom && added_[f.predicate]) {
      // A fluent that can be added: it must have been reached.
      return c.negated || reached_.Contains(KeyOf(f));
    }
    const int v = KnownValue(f);
    if (v < 0) return true;
    return (v == 1) != c.negated;
  }

  Expected<void> Enumerate(size_t depth) {
    Schema& data = *schema_data_;
    if (depth == data.order.size()) {
      key_ = Key{};
      for (size_t k = 0; k < data.order.size(); ++k) {
        Put(&key_, k, slots_[k] + 1);
      }
      if (!data.built.Insert(key_, 1)) return {};
      return Build(data.order.size(), data.pre, data.eff);
    }
    const int var = data.order[depth];
    for (int o : data.domains[var]) {
      slots_[var] = o;
      bool ok = true;
      for (const Constraint* c : data.at_depth[depth + 1]) {
        if (!Holds(*c)) {
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      if (auto r = Enumerate(depth + 1); !r) return r;
    }
    return {};
  }

  Expected<void> Build(size_t num_params, const CFormula& pre,
                       const CEffect& eff) {
    const std::vector<int> args(slots_.begin(), slots_.begin() + num_params);
    Dnf pre_dnf;
    if (!ToDnf(pre, false, &pre_dnf)) {
      return Unexpected(ErrorCode::kResource,
                        ToString(domain_.actions[schema_].location) +
                            ": the precondition of '" +
                            domain_.actions[schema_].name +
                            "' has too large a normal form");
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
    if (!CollectEffects(eff, top, &effects)) {
      return Unexpected(
          ErrorCode::kResource,
          ToString(domain_.actions[schema_].location) + ": the effect of '" +
              domain_.actions[schema_].name + "' has too large a normal form");
    }
    for (Conj& p : pre_dnf) {
      GroundAction a;
      a.schema = schema_;
      a.args = args;
      a.pre = p;
      GroundEffect unconditional;
      for (const auto& [cond, sets] : effects) {
        Conj rest;
        std::set_difference(cond.begin(), cond.end(), p.begin(), p.end(),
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
      for (GroundEffect& e : a.effects) {
        Normalize(&e);
        for (int f : e.add) reached_.Insert(fact_key_[f], 1);
      }
      actions_.push_back(std::move(a));
    }
    return {};
  }

  static void SortUnique(std::vector<int>* v) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }

  // Sorted lists; a fact both added and deleted is added (PDDL applies the
  // deletes first).
  static void Normalize(GroundEffect* e) {
    SortUnique(&e->condition);
    SortUnique(&e->add);
    SortUnique(&e->del);
    std::vector<int> del;
    std::set_difference(e->del.begin(), e->del.end(), e->add.begin(),
                        e->add.end(), std::back_inserter(del));
    e->del = std::move(del);
  }

  // Negated fluents are facts of their own: adding p deletes (not p) and
  // deleting p adds it.
  void MaintainNegations() {
    std::vector<int> negation_of(fact_names_.size(), -1);
    for (size_t f = 0; f < fact_positive_.size(); ++f) {
      if (fact_positive_[f] >= 0) {
        negation_of[fact_positive_[f]] = static_cast<int>(f);
      }
    }
    for (GroundAction& a : actions_) {
      for (GroundEffect& e : a.effects) {
        const size_t adds = e.add.size(), dels = e.del.size();
        for (size_t i = 0; i < adds; ++i) {
          if (negation_of[e.add[i]] >= 0)
            e.del.push_back(negation_of[e.add[i]]);
        }
        for (size_t i = 0; i < dels; ++i) {
          if (negation_of[e.del[i]] >= 0)
            e.add.push_back(negation_of[e.del[i]]);
        }
        Normalize(&e);
      }
    }
  }

  void Finish(const std::vector<int>& init) {
    const size_t nf = fact_names_.size();
    const size_t na = actions_.size();
    // Relaxed reachability.
    std::vector<char> reached(nf, 0);
    std::vector<int> queue;
    std::vector<std::vector<int>> pre_users(nf);
    std::vector<std::vector<std::pair<int, int>>> cond_users(nf);
    std::vector<int> pre_count(na);
    std::vector<std::vector<int>> cond_count(na);
    std::vector<char> applicable(na, 0);
    for (size_t a = 0; a < na; ++a) {
      pre_count[a] = static_cast<int>(actions_[a].pre.size());
      for (int f : actions_[a].pre) pre_users[f].push_back(static_cast<int>(a));
      for (size_t e = 0; e < actions_[a].effects.size(); ++e) {
        const GroundEffect& eff = actions_[a].effects[e];
        cond_count[a].push_back(static_cast<int>(eff.condition.size()));
        for (int f : eff.condition) {
          cond_users[f].emplace_back(static_cast<int>(a), static_cast<int>(e));
        }
      }
    }
    auto reach = [&](int f) {
      if (!reached[f]) {
        reached[f] = 1;
        queue.push_back(f);
      }
    };
    auto fire = [&](int a, int e) {
      for (int f : actions_[a].effects[e].add) reach(f);
    };
    auto make_applicable = [&](int a) {
      applicable[a] = 1;
      for (size_t e = 0; e < actions_[a].effects.size(); ++e) {
        if (cond_count[a][e] == 0) fire(a, static_cast<int>(e));
      }
    };
    for (int f : init) reach(f);
    for (size_t a = 0; a < na; ++a) {
      if (pre_count[a] == 0) make_applicable(static_cast<int>(a));
    }
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int a : pre_users[f]) {
        if (--pre_count[a] == 0) make_applicable(a);
      }
      for (auto [a, e] : cond_users[f]) {
        if (--cond_count[a][e] == 0 && applicable[a]) fire(a, e);
      }
    }
    for (int g : goal_) {
      if (!reached[g]) {
        result_.outcome = GroundingOutcome::kGoalFalse;
        return;
      }
    }
    // Keep the reachable actions and effects.
    std::vector<GroundAction> kept;
    for (size_t a = 0; a < na; ++a) {
      if (!applicable[a]) continue;
      GroundAction& action = actions_[a];
      std::vector<GroundEffect> effects;
      for (size_t e = 0; e < action.effects.size(); ++e) {
        if (cond_count[a][e] == 0)
          effects.push_back(std::move(action.effects[e]));
      }
      action.effects = std::move(effects);
      kept.push_back(std::move(action));
    }
    int reachable_facts = 0;
    for (char r : reached) reachable_facts += r;
    result_.stats.reachable_facts = reachable_facts;
    result_.stats.reachable_actions = static_cast<int>(kept.size());
    // Facts that hold initially and are never deleted always hold; facts no
    // precondition, condition or goal mentions do not matter.
    std::vector<char> deleted(nf, 0), relevant(nf, 0), in_init(nf, 0);
    for (int f : init) in_init[f] = 1;
    for (const GroundAction& a : kept) {
      for (int f : a.pre) relevant[f] = 1;
      for (const GroundEffect& e : a.effects) {
        for (int f : e.del) deleted[f] = 1;
        for (int f : e.condition) relevant[f] = 1;
      }
    }
    for (int g : goal_) relevant[g] = 1;
    std::vector<int> new_id(nf, -1);
    Task& task = result_.task;
    for (size_t f = 0; f < nf; ++f) {
      const bool always = in_init[f] && !deleted[f];
      if (reached[f] && relevant[f] && !always) {
        new_id[f] = static_cast<int>(task.facts.size());
        task.facts.push_back(fact_names_[f]);
      }
    }
    auto remap = [&](std::vector<int>* v) {
      std::vector<int> out;
      for (int f : *v) {
        if (new_id[f] >= 0) out.push_back(new_id[f]);
      }
      *v = std::move(out);  // stays sorted: new ids keep the order
    };
    for (GroundAction& a : kept) {
      remap(&a.pre);
      std::vector<GroundEffect> effects;
      for (GroundEffect& e : a.effects) {
        remap(&e.condition);
        remap(&e.add);
        remap(&e.del);
        if (!e.add.empty() || !e.del.empty()) effects.push_back(std::move(e));
      }
      a.effects = std::move(effects);
      if (a.effects.empty()) continue;
      task.actions.push_back(std::move(a));
    }
    for (int f : init) {
      if (new_id[f] >= 0) task.init.push_back(new_id[f]);
    }
    task.goal = goal_;
    remap(&task.goal);
    task.objects = objects_;
    for (const Action& a : domain_.actions) task.schema_names.push_back(a.name);
    result_.stats.relevant_facts = static_cast<int>(task.facts.size());
  }

  const Domain& domain_;
  const Problem& problem_;
  GroundingResult result_;
  std::vector<std::string> objects_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, std::vector<int>> type_objects_;
  std::vector<std::string> predicate_names_;
  std::unordered_map<std::string, int> predicate_index_;
  std::vector<bool> static_, added_;
  KeyMap init_atoms_;
  KeyMap reached_;  // atoms possibly reachable
  KeyMap positive_, negative_;
  std::vector<std::string> fact_names_;
  std::vector<int> fact_positive_;  // for (not p): the fact p; else -1
  std::vector<Key> fact_key_;
  std::vector<GroundAction> actions_;
  std::vector<int> goal_;
  std::vector<int> slots_;
  std::vector<int> args_;
  Key key_;
  size_t max_slots_ = 0;
  int schema_ = -1;
  Schema* schema_data_ = nullptr;
};

std::string Upper(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string Task::ActionName(int action) const {
  const GroundAction& a = actions[action];
  if (a.schema < 0) return "REACH-GOAL";
  std::string s = Upper(schema_names[a.schema]);
  for (int o : a.args) s += " " + Upper(objects[o]);
  return s;
}

std::string Task::ActionPddl(int action) const {
  const GroundAction& a = actions[action];
  if (a.schema < 0) return "(reach-goal)";
  std::string s = "(" + schema_names[a.schema];
  for (int o : a.args) s += " " + objects[o];
  return s + ")";
}

Expected<GroundingResult> Ground(const Domain& domain, const Problem& problem) {
  Grounder grounder(domain, problem);
  return grounder.Run();
}

}  // namespace nmr_deliberation::planning

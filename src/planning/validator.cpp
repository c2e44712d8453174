// The plan validator: a direct interpreter of the lifted PDDL semantics.
//
// Names (objects, constants, and any other name a formula uses), types and
// predicates (a name with an arity) are small integers; a state is a set of
// integer facts; a formula or effect is evaluated over variable slots (the
// place of the variable among those in scope: the action's parameters, then
// the quantified variables around it), found once when the formula is
// prepared. The messages are written from the parsed formulas, as PDDL text.
#include "nmr_deliberation/planning/validator.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "nmr_deliberation/planning/pddl_writer.h"

namespace nmr_deliberation::planning {

namespace {

// A set of type ids, one bit each.
using TypeMask = std::vector<uint64_t>;

void SetBit(TypeMask* mask, int bit) {
  const size_t word = static_cast<size_t>(bit) / 64;
  if (mask->size() <= word) mask->resize(word + 1, 0);
  (*mask)[word] |= uint64_t{1} << (static_cast<size_t>(bit) % 64);
}

void Merge(TypeMask* into, const TypeMask& from) {
  if (into->size() < from.size()) into->resize(from.size(), 0);
  for (size_t i = 0; i < from.size(); ++i) (*into)[i] |= from[i];
}

bool Intersects(const uint64_t* a, size_t a_size, const TypeMask& b) {
  const size_t n = std::min(a_size, b.size());
  for (size_t i = 0; i < n; ++i) {
    if ((a[i] & b[i]) != 0) return true;
  }
  return false;
}

// std::hash of the characters. (The standard library's unordered_map scans
// a small table key by key with std::hash<std::string>; a table of a few
// dozen names is looked up for every name of every problem.)
struct TextHash {
  size_t operator()(const std::string& text) const {
    return std::hash<std::string_view>()(text);
  }
};

// (name id, arity) of a predicate.
struct PredicateHash {
  size_t operator()(const std::pair<int, size_t>& key) const {
    return std::hash<size_t>()(static_cast<size_t>(key.first) * 31 +
                               key.second);
  }
};

// Keys as the integers 0, 1, ...; a table over a `base` table extends it,
// ids below the base's size being the base's.
template <typename Key, typename Hash>
class Interned {
 public:
  explicit Interned(const Interned* base)
      : base_(base), first_(base == nullptr ? 0 : base->size()) {}

  int size() const { return first_ + static_cast<int>(keys_.size()); }
  void Reserve(size_t count) {
    ids_.reserve(count);
    keys_.reserve(count);
  }
  // -1 when unknown.
  int Find(const Key& key) const {
    if (base_ != nullptr) {
      const int id = base_->Find(key);
      if (id >= 0) return id;
    }
    auto it = ids_.find(key);
    return it == ids_.end() ? -1 : it->second;
  }
  int Add(const Key& key) {
    const int id = Find(key);
    if (id >= 0) return id;
    ids_.emplace(key, size());
    keys_.push_back(key);
    return size() - 1;
  }
  const Key& key(int id) const {
    if (id < first_) return base_->key(id);
    return keys_[static_cast<size_t>(id - first_)];
  }

 private:
  const Interned* base_;
  int first_;
  std::unordered_map<Key, int, Hash> ids_;
  std::vector<Key> keys_;
};

// Names, types and predicates as integers. A check's table extends the
// domain's (`base`) with what the problem adds.
class Symbols {
 public:
  explicit Symbols(const Symbols* base = nullptr)
      : names_(base == nullptr ? nullptr : &base->names_),
        types_(base == nullptr ? nullptr : &base->types_),
        predicate_names_(base == nullptr ? nullptr : &base->predicate_names_),
        predicates_(base == nullptr ? nullptr : &base->predicates_) {}

  void ReserveNames(size_t count) { names_.Reserve(count); }
  int names() const { return names_.size(); }
  int types() const { return types_.size(); }
  int predicates() const { return predicates_.size(); }

  // The Find... functions return -1 for what is not known.
  int FindName(const std::string& name) const { return names_.Find(name); }
  int Name(const std::string& name) { return names_.Add(name); }
  const std::string& NameText(int id) const { return names_.key(id); }
  int FindType(const std::string& type) const { return types_.Find(type); }
  int Type(const std::string& type) { return types_.Add(type); }
  // A name with another arity is another predicate.
  int Predicate(const std::string& name, size_t arity) {
    return predicates_.Add({predicate_names_.Add(name), arity});
  }
  size_t Arity(int predicate) const {
    return predicates_.key(predicate).second;
  }

 private:
  Interned<std::string, TextHash> names_;
  Interned<std::string, TextHash> types_;
  Interned<std::string, TextHash> predicate_names_;
  Interned<std::pair<int, size_t>, PredicateHash> predicates_;
};

// A term: a variable's slot, or a name.
struct Arg {
  int slot = -1;  // >= 0 for a variable
  int name = -1;
};

struct PreparedFormula {
  FormulaKind kind = FormulaKind::kTrue;
  const Formula* source = nullptr;
  int predicate = -1;               // kAtom
  std::vector<Arg> args;            // kAtom, kEquals
  std::vector<TypeMask> variables;  // kExists, kForall: each one's types
  std::vector<PreparedFormula> children;
};

struct PreparedEffect {
  EffectKind kind = EffectKind::kAnd;
  int predicate = -1;               // kAdd, kDelete
  std::vector<Arg> args;            // kAdd, kDelete
  std::vector<TypeMask> variables;  // kForall
  PreparedFormula condition;        // kWhen
  std::vector<PreparedEffect> children;
};

struct PreparedAction {
  const Action* source = nullptr;
  std::vector<TypeMask> parameters;
  PreparedFormula precondition;
  PreparedEffect effect;
};

// Turns formulas and effects into their prepared form, interning what they
// name into `symbols`. `scope` holds the names of the variables in scope,
// a variable's slot being its last place there (an inner quantifier hides
// an outer variable of the same name).
class Preparer {
 public:
  explicit Preparer(Symbols* symbols) : symbols_(symbols) {}

  // The types named (a variable of `(either a b)` takes objects of a or b).
  TypeMask Types(const std::vector<std::string>& types) {
    TypeMask mask;
    for (const std::string& t : types) SetBit(&mask, symbols_->Type(t));
    return mask;
  }

  Arg Term(const planning::Term& term,
           const std::vector<std::string_view>& scope) {
    if (term.is_variable()) {
      for (size_t i = scope.size(); i-- > 0;) {
        if (scope[i] == term.name) return Arg{static_cast<int>(i), -1};
      }
    }
    // The parser rejects unbound variables; one here stands for its name.
    return Arg{-1, symbols_->Name(term.name)};
  }

  PreparedFormula Prepare(const Formula& f,
                          std::vector<std::string_view>* scope) {
    PreparedFormula out;
    out.kind = f.kind;
    out.source = &f;
    PrepareParts(f, f.kind == FormulaKind::kAtom, scope, &out);
    return out;
  }

  PreparedEffect Prepare(const Effect& e,
                         std::vector<std::string_view>* scope) {
    PreparedEffect out;
    out.kind = e.kind;
    if (e.kind == EffectKind::kWhen) {
      out.condition = Prepare(e.condition, scope);
    }
    PrepareParts(e, e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete,
                 scope, &out);
    return out;
  }

 private:
  // What formulas and effects have alike: terms, the predicate of an atom,
  // quantified variables, and the parts, in the scope of those variables.
  template <typename Source, typename Prepared>
  void PrepareParts(const Source& source, bool atom,
                    std::vector<std::string_view>* scope, Prepared* out) {
    for (const planning::Term& t : source.terms) {
      out->args.push_back(Term(t, *scope));
    }
    if (atom) {
      out->predicate =
          symbols_->Predicate(source.predicate, source.terms.size());
    }
    for (const TypedName& v : source.variables) {
      out->variables.push_back(Types(v.types));
      scope->push_back(v.name);
    }
    for (const auto& part : source.children) {
      out->children.push_back(Prepare(part, scope));
    }
    scope->resize(scope->size() - source.variables.size());
  }

  Symbols* symbols_;
};

// The facts of a state. Every fact of a predicate of arity k over N names
// has an index below N^k; while the sum over the predicates stays within
// kMaxDenseFacts, the set is a bitset over those indices, and a set of
// (predicate, names...) tuples beyond.
class FactSet {
 public:
  static constexpr uint64_t kMaxDenseFacts = uint64_t{1} << 20;

  explicit FactSet(const Symbols& symbols)
      : radix_(static_cast<uint64_t>(symbols.names())) {
    uint64_t total = 0;
    for (int p = 0; p < symbols.predicates() && dense_; ++p) {
      uint64_t size = 1;
      for (size_t k = 0; k < symbols.Arity(p) && dense_; ++k) {
        dense_ = radix_ == 0 || size <= kMaxDenseFacts / radix_;
        size *= radix_;
      }
      offsets_.push_back(total);
      total += size;
      dense_ = dense_ && total <= kMaxDenseFacts;
    }
    if (dense_) bits_.assign((total + 63) / 64, 0);
  }

  bool Contains(int predicate, const int* args, size_t n) const {
    if (dense_) {
      const uint64_t i = Index(predicate, args, n);
      return (bits_[i / 64] >> (i % 64) & 1) != 0;
    }
    return sparse_.count(Key(predicate, args, n)) > 0;
  }
  void Insert(int predicate, const int* args, size_t n) {
    if (dense_) {
      const uint64_t i = Index(predicate, args, n);
      bits_[i / 64] |= uint64_t{1} << (i % 64);
      return;
    }
    sparse_.insert(Key(predicate, args, n));
  }
  void Erase(int predicate, const int* args, size_t n) {
    if (dense_) {
      const uint64_t i = Index(predicate, args, n);
      bits_[i / 64] &= ~(uint64_t{1} << (i % 64));
      return;
    }
    sparse_.erase(Key(predicate, args, n));
  }

 private:
  uint64_t Index(int predicate, const int* args, size_t n) const {
    uint64_t i = 0;
    for (size_t k = 0; k < n; ++k) {
      i = i * radix_ + static_cast<uint64_t>(args[k]);
    }
    return offsets_[static_cast<size_t>(predicate)] + i;
  }
  const std::vector<int>& Key(int predicate, const int* args, size_t n) const {
    key_.assign(1, predicate);
    key_.insert(key_.end(), args, args + n);
    return key_;
  }

  uint64_t radix_;
  bool dense_ = true;
  std::vector<uint64_t> offsets_;
  std::vector<uint64_t> bits_;
  std::set<std::vector<int>> sparse_;
  mutable std::vector<int> key_;
};

// `type` and every ancestor through the declared
// parents, "object" included; the parents of "object" are not followed.
TypeMask Closure(int type, int object,
                 const std::vector<std::vector<int>>& parents) {
  TypeMask mask;
  SetBit(&mask, object);
  std::vector<int> todo{type};
  std::vector<bool> seen(parents.size(), false);
  seen[static_cast<size_t>(object)] = true;
  while (!todo.empty()) {
    const int t = todo.back();
    todo.pop_back();
    if (seen[static_cast<size_t>(t)]) continue;
    seen[static_cast<size_t>(t)] = true;
    SetBit(&mask, t);
    for (int p : parents[static_cast<size_t>(t)]) todo.push_back(p);
  }
  return mask;
}

}  // namespace

struct PlanValidator::Tables {
  Symbols symbols;
  int object_type = 0;
  std::vector<TypeMask> closure;  // by type id
  // The domain's constants, each once, with the closure of its types.
  std::vector<int> constants;
  std::vector<TypeMask> constant_types;
  std::unordered_map<std::string, PreparedAction> actions;
};

namespace {

using Tables = PlanValidator::Tables;
using Env = std::vector<std::pair<std::string, std::string>>;

std::unique_ptr<Tables> Prepare(const Domain& domain) {
  auto tables = std::make_unique<Tables>();
  Symbols& symbols = tables->symbols;
  tables->object_type = symbols.Type("object");
  std::unordered_map<int, std::vector<std::string>> declared;
  for (const TypeDecl& t : domain.types) {
    declared[symbols.Type(t.name)] = t.parents;
    for (const std::string& p : t.parents) symbols.Type(p);
  }
  Preparer preparer(&symbols);
  std::vector<std::string_view> scope;
  for (const Action& a : domain.actions) {
    if (tables->actions.count(a.name) > 0) continue;  // the first one counts
    PreparedAction& action = tables->actions[a.name];
    action.source = &a;
    for (const TypedName& p : a.parameters) {
      action.parameters.push_back(preparer.Types(p.types));
      scope.push_back(p.name);
    }
    action.precondition = preparer.Prepare(a.precondition, &scope);
    action.effect = preparer.Prepare(a.effect, &scope);
    scope.clear();
  }
  for (const TypedName& c : domain.constants) {
    for (const std::string& t : c.types) symbols.Type(t);
  }
  // Every type the domain names is known now: the closures.
  std::vector<std::vector<int>> parents(static_cast<size_t>(symbols.types()));
  for (const auto& [type, names] : declared) {
    for (const std::string& p : names) {
      parents[static_cast<size_t>(type)].push_back(symbols.FindType(p));
    }
  }
  for (int t = 0; t < symbols.types(); ++t) {
    tables->closure.push_back(Closure(t, tables->object_type, parents));
  }
  std::unordered_map<int, size_t> index;  // of a constant's name
  for (const TypedName& c : domain.constants) {
    const int id = symbols.Name(c.name);
    auto [it, added] = index.emplace(id, tables->constants.size());
    if (added) {
      tables->constants.push_back(id);
      tables->constant_types.push_back(
          tables->closure[static_cast<size_t>(tables->object_type)]);
    }
    for (const std::string& t : c.types) {
      Merge(&tables->constant_types[it->second],
            tables->closure[static_cast<size_t>(symbols.FindType(t))]);
    }
  }
  return tables;
}

// One check: the problem's symbols, objects and state over the prepared
// domain.
class Interpreter {
 public:
  Interpreter(const Tables& tables, const Problem& problem,
              const ValidationLimits& limits)
      : tables_(tables), symbols_(&tables.symbols) {
    if (limits.time_limit_seconds > 0) {
      deadline_ = Clock::now() +
                  std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(limits.time_limit_seconds));
      time_limit_seconds_ = limits.time_limit_seconds;
    }
    max_effect_atoms_ = limits.max_effect_atoms;
    // The objects: the constants, then the problem's objects (a name in both
    // is one object, of the types of both).
    objects_ = tables.constants;
    symbols_.ReserveNames(problem.objects.size());
    object_of_.assign(static_cast<size_t>(symbols_.names()), -1);
    for (size_t i = 0; i < objects_.size(); ++i) {
      object_of_[static_cast<size_t>(objects_[i])] = static_cast<int>(i);
    }
    for (const TypedName& o : problem.objects) {
      const auto id = static_cast<size_t>(symbols_.Name(o.name));
      if (id >= object_of_.size()) object_of_.resize(id + 1, -1);
      if (object_of_[id] < 0) {
        object_of_[id] = static_cast<int>(objects_.size());
        objects_.push_back(static_cast<int>(id));
      }
      for (const std::string& t : o.types) symbols_.Type(t);
    }
    // Every type of an object is known: the objects' type sets, side by
    // side, of words_ words each.
    words_ = (static_cast<size_t>(symbols_.types()) + 63) / 64;
    object_types_.assign(objects_.size() * words_, 0);
    for (size_t i = 0; i < tables.constants.size(); ++i) {
      const TypeMask& mask = tables.constant_types[i];
      std::copy(mask.begin(), mask.end(), &object_types_[i * words_]);
    }
    for (const TypedName& o : problem.objects) {
      const auto object = static_cast<size_t>(
          object_of_[static_cast<size_t>(symbols_.FindName(o.name))]);
      uint64_t* mask = &object_types_[object * words_];
      AddClosure(tables.object_type, mask);
      for (const std::string& t : o.types) {
        AddClosure(symbols_.FindType(t), mask);
      }
    }
    std::vector<int> init;  // (predicate, args...) each
    for (const GroundAtom& a : problem.init) {
      init.push_back(symbols_.Predicate(a.predicate, a.args.size()));
      for (const std::string& arg : a.args) init.push_back(symbols_.Name(arg));
    }
    std::vector<std::string_view> scope;
    goal_ = Preparer(&symbols_).Prepare(problem.goal, &scope);
    state_ = std::make_unique<FactSet>(symbols_);
    for (size_t i = 0; i < init.size();) {
      const size_t n = symbols_.Arity(init[i]);
      state_->Insert(init[i], &init[i + 1], n);
      i += n + 1;
    }
  }

  PlanCheck Run(const std::vector<PlanStep>& plan) {
    PlanCheck check = Check(plan);
    if (stopped_) {
      check.valid = false;
      check.timed_out = true;
      check.message = std::string("validation stopped ") +
                      (check.failed_step == static_cast<int>(plan.size())
                           ? "at the goal"
                           : "at step " + std::to_string(check.failed_step)) +
                      ": time limit reached";
    }
    return check;
  }

 private:
  using Clock = std::chrono::steady_clock;

  // Adds `type` and its ancestors to the words_ words at `mask`.
  void AddClosure(int type, uint64_t* mask) const {
    if (type < static_cast<int>(tables_.closure.size())) {
      const TypeMask& closure = tables_.closure[static_cast<size_t>(type)];
      for (size_t w = 0; w < closure.size(); ++w) mask[w] |= closure[w];
      return;
    }
    // A type the domain does not name: no parents.
    for (int t : {tables_.object_type, type}) {
      mask[static_cast<size_t>(t) / 64] |= uint64_t{1}
                                           << (static_cast<size_t>(t) % 64);
    }
  }

  bool HasType(size_t object, const TypeMask& types) const {
    return Intersects(&object_types_[object * words_], words_, types);
  }

  // The object index of a name, -1 for a name that is not an object.
  int ObjectOf(const std::string& name) const {
    const int id = symbols_.FindName(name);
    if (id < 0 || static_cast<size_t>(id) >= object_of_.size()) return -1;
    return object_of_[static_cast<size_t>(id)];
  }

  int Resolve(const Arg& a, const std::vector<int>& env) const {
    return a.slot >= 0 ? env[static_cast<size_t>(a.slot)] : a.name;
  }

  const int* Args(const std::vector<Arg>& args, const std::vector<int>& env) {
    args_.clear();
    for (const Arg& a : args) args_.push_back(Resolve(a, env));
    return args_.data();
  }

  // Calls visit() for every binding of `vars` (appended to env); stops when
  // it returns false, and returns false then. Stops too when the time limit
  // passed (stopped_ then; whatever was evaluated is meaningless).
  template <typename Visit>
  bool ForEachBinding(const std::vector<TypeMask>& vars, size_t i,
                      std::vector<int>* env, const Visit& visit) {
    if (i == vars.size()) return visit();
    for (size_t o = 0; o < objects_.size(); ++o) {
      if (Stopped()) return false;
      if (!HasType(o, vars[i])) continue;
      env->push_back(objects_[o]);
      const bool go_on = ForEachBinding(vars, i + 1, env, visit);
      env->pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  bool Eval(const PreparedFormula& f, std::vector<int>* env) {
    switch (f.kind) {
      case FormulaKind::kTrue:
        return true;
      case FormulaKind::kAtom:
        return state_->Contains(f.predicate, Args(f.args, *env), f.args.size());
      case FormulaKind::kEquals:
        return Resolve(f.args[0], *env) == Resolve(f.args[1], *env);
      case FormulaKind::kNot:
        return !Eval(f.children[0], env);
      case FormulaKind::kAnd:
        for (const PreparedFormula& c : f.children) {
          if (!Eval(c, env)) return false;
        }
        return true;
      case FormulaKind::kOr:
        for (const PreparedFormula& c : f.children) {
          if (Eval(c, env)) return true;
        }
        return false;
      case FormulaKind::kImply:
        return !Eval(f.children[0], env) || Eval(f.children[1], env);
      case FormulaKind::kExists: {
        bool found = false;
        ForEachBinding(f.variables, 0, env, [&]() {
          found = Eval(f.children[0], env);
          return !found;
        });
        return found;
      }
      case FormulaKind::kForall: {
        bool all = true;
        ForEachBinding(f.variables, 0, env, [&]() {
          all = Eval(f.children[0], env);
          return all;
        });
        return all;
      }
    }
    return false;
  }

  // The formula with its free variables replaced, as PDDL text; `names`
  // holds the name of each slot of `env`.
  std::string Ground(const Formula& f, const std::vector<int>& env,
                     const std::vector<std::string_view>& names) const {
    Env text_env;
    for (size_t i = 0; i < env.size(); ++i) {
      text_env.emplace_back(std::string(names[i]), symbols_.NameText(env[i]));
    }
    Formula g = f;
    Substitute(&g, text_env);
    return ToPddl(g);
  }

  static std::string Resolve(const planning::Term& t, const Env& env) {
    if (!t.is_variable()) return t.name;
    for (auto it = env.rbegin(); it != env.rend(); ++it) {
      if (it->first == t.name) return it->second;
    }
    return t.name;
  }

  static void Substitute(Formula* f, const Env& env) {
    Env inner = env;
    for (const TypedName& v : f->variables) inner.emplace_back(v.name, v.name);
    for (planning::Term& t : f->terms) t.name = Resolve(t, inner);
    for (Formula& c : f->children) Substitute(&c, inner);
  }

  // A false part of a false formula, for the message.
  std::string Explain(const PreparedFormula& f, std::vector<int>* env,
                      std::vector<std::string_view>* names) {
    if (f.kind == FormulaKind::kAnd) {
      for (const PreparedFormula& c : f.children) {
        if (!Eval(c, env)) return Explain(c, env, names);
      }
    }
    if (f.kind == FormulaKind::kForall) {
      std::string why;
      for (const TypedName& v : f.source->variables) names->push_back(v.name);
      ForEachBinding(f.variables, 0, env, [&]() {
        if (Eval(f.children[0], env)) return true;
        why = Explain(f.children[0], env, names);
        return false;
      });
      names->resize(names->size() - f.variables.size());
      if (!why.empty()) return why;
    }
    return Ground(*f.source, *env, *names);
  }

  // Appends (predicate, args...) of each atom added and deleted.
  void CollectEffects(const PreparedEffect& e, std::vector<int>* env) {
    switch (e.kind) {
      case EffectKind::kAnd:
        for (const PreparedEffect& c : e.children) CollectEffects(c, env);
        return;
      case EffectKind::kAdd:
      case EffectKind::kDelete: {
        std::vector<int>& out = e.kind == EffectKind::kAdd ? adds_ : dels_;
        out.push_back(e.predicate);
        for (const Arg& a : e.args) out.push_back(Resolve(a, *env));
        ++effect_atoms_;
        return;
      }
      case EffectKind::kForall:
        ForEachBinding(e.variables, 0, env, [&]() {
          CollectEffects(e.children[0], env);
          if (effect_atoms_ <= max_effect_atoms_) return true;
          too_many_effects_ = true;
          return false;
        });
        return;
      case EffectKind::kWhen:
        if (Eval(e.condition, env)) CollectEffects(e.children[0], env);
        return;
    }
  }

  void Apply(const std::vector<int>& atoms, bool add) {
    for (size_t i = 0; i < atoms.size();) {
      const size_t n = symbols_.Arity(atoms[i]);
      if (add) {
        state_->Insert(atoms[i], &atoms[i + 1], n);
      } else {
        state_->Erase(atoms[i], &atoms[i + 1], n);
      }
      i += n + 1;
    }
  }

  // True once the deadline passed; the clock is read every 1024 calls.
  bool Stopped() {
    if (stopped_) return true;
    if (time_limit_seconds_ <= 0 || ++calls_ % 1024 != 0) return false;
    stopped_ = Clock::now() >= deadline_;
    return stopped_;
  }

  static std::string Where(size_t i, const PlanStep& step) {
    std::string text = "(" + step.action;
    for (const std::string& a : step.args) text += " " + a;
    text += ")";
    return "step " + std::to_string(i) + " " + text +
           (step.line > 0 ? " (line " + std::to_string(step.line) + ")" : "");
  }

  PlanCheck Check(const std::vector<PlanStep>& plan) {
    PlanCheck check;
    std::vector<int> env;
    std::vector<std::string_view> names;
    for (size_t i = 0; i < plan.size(); ++i) {
      const PlanStep& step = plan[i];
      check.failed_step = static_cast<int>(i);
      auto found = tables_.actions.find(step.action);
      if (found == tables_.actions.end()) {
        check.message =
            Where(i, step) + ": no action '" + step.action + "' in the domain";
        return check;
      }
      const PreparedAction& action = found->second;
      const std::vector<TypedName>& parameters = action.source->parameters;
      if (parameters.size() != step.args.size()) {
        check.message = Where(i, step) + ": action '" + step.action +
                        "' takes " + std::to_string(parameters.size()) +
                        " argument(s), found " +
                        std::to_string(step.args.size());
        return check;
      }
      env.clear();
      for (size_t k = 0; k < step.args.size(); ++k) {
        const int object = ObjectOf(step.args[k]);
        if (object < 0) {
          check.message = Where(i, step) + ": no object '" + step.args[k] + "'";
          return check;
        }
        if (!HasType(static_cast<size_t>(object), action.parameters[k])) {
          check.message = Where(i, step) + ": object '" + step.args[k] +
                          "' is not of the type of parameter " +
                          parameters[k].name;
          return check;
        }
        env.push_back(objects_[static_cast<size_t>(object)]);
      }
      const bool holds = Eval(action.precondition, &env);
      if (stopped_) return check;
      if (!holds) {
        for (const TypedName& p : parameters) names.push_back(p.name);
        check.message = Where(i, step) + ": precondition not satisfied: " +
                        Explain(action.precondition, &env, &names);
        return check;
      }
      adds_.clear();
      dels_.clear();
      effect_atoms_ = 0;
      CollectEffects(action.effect, &env);
      if (stopped_) return check;
      if (too_many_effects_) {
        check.message = Where(i, step) + ": effects of more than " +
                        std::to_string(max_effect_atoms_) + " atoms";
        return check;
      }
      Apply(dels_, false);
      Apply(adds_, true);
    }
    env.clear();
    check.failed_step = static_cast<int>(plan.size());
    const bool goal = Eval(goal_, &env);
    if (stopped_) return check;
    if (!goal) {
      check.message =
          "after the last step (" + std::to_string(plan.size()) +
          " steps): goal not satisfied: " + Explain(goal_, &env, &names);
      return check;
    }
    check.valid = true;
    check.failed_step = -1;
    return check;
  }

  const Tables& tables_;
  Symbols symbols_;
  Clock::time_point deadline_;
  double time_limit_seconds_ = 0;
  long long calls_ = 0;
  bool stopped_ = false;
  size_t max_effect_atoms_ = 0;
  size_t effect_atoms_ = 0;
  bool too_many_effects_ = false;
  std::vector<int> objects_;            // name ids, in the order quantified
  size_t words_ = 0;                    // of each object's type mask
  std::vector<uint64_t> object_types_;  // objects_.size() * words_
  std::vector<int> object_of_;          // by name id: index in objects_, or -1
  PreparedFormula goal_;
  std::unique_ptr<FactSet> state_;
  std::vector<int> args_;  // an atom's names, while it is looked up
  std::vector<int> adds_, dels_;
};

}  // namespace

PlanValidator::PlanValidator(std::shared_ptr<const Domain> domain)
    : domain_(std::move(domain)), tables_(Prepare(*domain_)) {}

PlanCheck PlanValidator::Check(const Problem& problem,
                               const std::vector<PlanStep>& plan,
                               const ValidationLimits& limits) const {
  Interpreter interpreter(*tables_, problem, limits);
  return interpreter.Run(plan);
}

PlanCheck ValidatePlan(const Domain& domain, const Problem& problem,
                       const std::vector<PlanStep>& plan,
                       const ValidationLimits& limits) {
  // The domain outlives this call: the validator need not own it.
  const PlanValidator validator(
      std::shared_ptr<const Domain>(std::shared_ptr<const Domain>(), &domain));
  return validator.Check(problem, plan, limits);
}

}  // namespace nmr_deliberation::planning

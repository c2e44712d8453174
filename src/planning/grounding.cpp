// Grounding: schemas instantiated with static pruning, ADL compiled to
// disjunctive normal form, relaxed reachability, static and irrelevant facts
// removed, facts renumbered densely.
#include "nmr_deliberation/planning/grounding.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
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

// The words folded with odd multipliers, then a 64-bit finaliser (the
// last steps of SplitMix64): keys of up to three arguments fill w[0] only.
uint64_t HashKey(const Key& k) {
  uint64_t h = k.w[0] ^ (k.w[1] * 0x9E3779B97F4A7C15ULL) ^
               (k.w[2] * 0xC2B2AE3D27D4EB4FULL) ^
               (k.w[3] * 0x165667B19E3779F9ULL);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBULL;
  h ^= h >> 31;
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
    bool inserted = false;
    FindOrInsert(k, value, &inserted);
    return inserted;
  }
  // The value of `k`, inserting `value` for it if absent.
  int FindOrInsert(const Key& k, int value, bool* inserted) {
    if ((size_ + 1) * 2 > slots_.size()) Grow();
    const size_t mask = slots_.size() - 1;
    size_t i = HashKey(k) & mask;
    for (; used_[i]; i = (i + 1) & mask) {
      if (slots_[i].first == k) {
        *inserted = false;
        return slots_[i].second;
      }
    }
    used_[i] = 1;
    slots_[i] = {k, value};
    ++size_;
    *inserted = true;
    return value;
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

uint64_t KeyField(const Key& k, size_t i) {
  return (k.w[i >> 2] >> ((i & 3) * 16)) & 0xFFFF;
}

void ClearKeyField(Key* k, size_t i) {
  k->w[i >> 2] &= ~(uint64_t{0xFFFF} << ((i & 3) * 16));
}

// Which objects complete a partial atom: for a predicate and one argument
// position, the atoms that agree on the other arguments (a key whose field
// for that position is zero) share a bitset of the objects found there.
// Bitsets are in object order, so walking their bits visits objects in the
// order of the type lists.
class AtomIndex {
 public:
  void Init(size_t words, size_t predicates) {
    words_ = words;
    positions_.assign(predicates, {});
  }
  // Keep the bitsets for `position` of `predicate` (before any Add).
  void Want(int predicate, int position) {
    std::vector<int>& p = positions_[predicate];
    if (std::find(p.begin(), p.end(), position) == p.end()) {
      p.push_back(position);
    }
  }
  bool Wanted(int predicate) const { return !positions_[predicate].empty(); }
  // `atom`: a full key, predicate + 1 in field 0, argument i + 1 in field
  // i + 1.
  void Add(const Key& atom) {
    const int predicate = static_cast<int>(KeyField(atom, 0)) - 1;
    for (int position : positions_[predicate]) {
      Key partial = atom;
      ClearKeyField(&partial, position + 1);
      const uint64_t object = KeyField(atom, position + 1) - 1;
      bool inserted = false;
      const int id = map_.FindOrInsert(
          partial, static_cast<int>(bits_.size() / words_), &inserted);
      if (inserted) bits_.resize(bits_.size() + words_, 0);
      bits_[id * words_ + (object >> 6)] |= uint64_t{1} << (object & 63);
    }
  }
  // The bitset id of a partial key, -1 if no atom matches it (yet).
  int Find(const Key& partial) const {
    const int* id = map_.Find(partial);
    return id == nullptr ? -1 : *id;
  }
  // Valid until the next Add.
  const uint64_t* Bits(int id) const { return &bits_[id * words_]; }

 private:
  size_t words_ = 1;
  std::vector<std::vector<int>> positions_;
  KeyMap map_;
  std::vector<uint64_t> bits_;
};

struct Constraint {  // checked once all its variables are bound
  const CFormula* formula;
  bool negated;
};

// A positive atom constraint on the parameter bound at its depth, which
// appears once in it: answered by an AtomIndex, over the atoms reached so far
// (a predicate some effect adds) or over the initial atoms (any other).
struct IndexedConstraint {
  const CFormula* formula;
  bool reached;  // reached_index_, else init_index_
  int position;  // the argument holding the parameter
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
  Grounder(const Domain& domain, const Problem& problem,
           const GroundingLimits& limits)
      : domain_(domain), problem_(problem), limits_(limits) {
    if (limits.time_limit_seconds > 0) {
      deadline_ = Clock::now() +
                  std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(limits.time_limit_seconds));
    }
  }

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
    std::vector<Key> init_keys;
    init_keys.reserve(problem_.init.size());
    for (const GroundAtom& atom : problem_.init) {
      std::vector<int> args;
      for (const std::string& a : atom.args) args.push_back(object_index_[a]);
      const int p = predicate_index_[atom.predicate];
      init_keys.push_back(MakeKey(p, args));
      init_atoms_.Insert(init_keys.back(), 1);
    }
    reached_ = init_atoms_;
    words_ = (objects_.size() + 63) / 64 == 0 ? 1 : (objects_.size() + 63) / 64;
    init_index_.Init(words_, predicate_names_.size());
    reached_index_.Init(words_, predicate_names_.size());
    reached_count_.assign(predicate_names_.size(), 0);
    std::vector<std::unique_ptr<Schema>> schemas;
    for (size_t s = 0; s < domain_.actions.size(); ++s) {
      schemas.push_back(std::make_unique<Schema>());
      if (auto r = PrepareSchema(static_cast<int>(s), schemas.back().get());
          !r) {
        return Unexpected(r.error());
      }
    }
    for (const Key& k : init_keys) {
      const int p = static_cast<int>(KeyField(k, 0)) - 1;
      (added_[p] ? reached_index_ : init_index_).Add(k);
    }
    // Ground to a fixpoint: a binding is grounded once its top-level
    // preconditions are among the atoms its predecessors can add. A schema
    // is enumerated again only if an atom of a predicate its constraints
    // look up in reached_ came in since its last pass began (otherwise the
    // pass would find no new binding).
    size_t reached_before;
    do {
      reached_before = reached_.size();
      for (size_t s = 0; s < schemas.size(); ++s) {
        Schema& schema = *schemas[s];
        long long seen = 0;
        for (int p : schema.reached_predicates) seen += reached_count_[p];
        if (schema.passes > 0 && seen == schema.seen_at_last_pass) continue;
        schema.seen_at_last_pass = seen;
        ++schema.passes;
        if (auto r = InstantiateSchema(static_cast<int>(s), &schema); !r) {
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
      return NormalFormError(problem_.file +
                             ": the goal's normal form is too large");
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
      goal_fact = NewFact(-1);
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
  using Clock = std::chrono::steady_clock;

  // What a fact costs in the tables that hold it (its key, its entries in
  // the hash maps and indexes, its name's slot), and a vector's share of
  // its heap block beyond its elements: the estimates held_bytes_ adds.
  static constexpr size_t kFactBytes = sizeof(Key) * 3 + 64;
  static constexpr size_t kVectorBytes = sizeof(std::vector<int>) + 16;

  static size_t ConjBytes(const Conj& c) {
    return kVectorBytes + c.capacity() * sizeof(int);
  }
  static size_t ActionBytes(const GroundAction& a) {
    size_t bytes = sizeof(GroundAction) + 2 * kVectorBytes +
                   (a.pre.capacity() + a.args.capacity()) * sizeof(int);
    for (const GroundEffect& e : a.effects) {
      bytes += sizeof(GroundEffect) + 3 * kVectorBytes +
               (e.condition.capacity() + e.add.capacity() + e.del.capacity()) *
                   sizeof(int);
    }
    return bytes;
  }

  // True, with limit_error_ set, once the time limit passed or the bytes
  // held plus `transient` (a normal form being built) exceed the memory
  // limit. The clock is read every 4096 calls.
  bool Spent(size_t transient) {
    if (limit_error_) return true;
    if (limits_.max_bytes > 0 && held_bytes_ + transient > limits_.max_bytes) {
      limit_error_ = Unexpected(
          ErrorCode::kResource,
          problem_.file + ": grounding needs more than " +
              std::to_string(limits_.max_bytes >> 20) + " MiB of memory (" +
              std::to_string(actions_.size()) + " ground actions, " +
              std::to_string(fact_positive_.size()) + " facts so far)");
      return true;
    }
    if (limits_.time_limit_seconds <= 0 || ++clock_calls_ % 4096 != 0) {
      return false;
    }
    if (Clock::now() < deadline_) return false;
    limit_error_ = Unexpected(
        ErrorCode::kTimeout,
        problem_.file + ": time limit reached while grounding (" +
            std::to_string(actions_.size()) + " ground actions so far)");
    return true;
  }

  // The error of a computation that gave up: the limit it ran into, else
  // kResource with `message`.
  Unexpected NormalFormError(const std::string& message) const {
    if (limit_error_) return *limit_error_;
    return Unexpected(ErrorCode::kResource, message);
  }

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
    static_.assign(predicate_names_.size(), 1);
    added_.assign(predicate_names_.size(), 0);
    for (const Action& a : domain_.actions) MarkFluents(a.effect);
  }

  void MarkFluents(const Effect& e) {
    if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
      const int p = predicate_index_[e.predicate];
      static_[p] = 0;
      if (e.kind == EffectKind::kAdd) added_[p] = 1;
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

  // The atom of `predicate` over `terms` under the current slots.
  const Key& TermsKey(int predicate, const std::vector<int>& terms) {
    key_ = Key{};
    Put(&key_, 0, predicate + 1);
    for (size_t i = 0; i < terms.size(); ++i) {
      const int t = terms[i];
      Put(&key_, i + 1, (t >= 0 ? t : slots_[-t - 1]) + 1);
    }
    return key_;
  }

  const Key& KeyOf(const CFormula& f) { return TermsKey(f.predicate, f.terms); }

  // A fact without a key: the artificial goal, or (with `positive`) the
  // negation of a positive fact. Names are made only for the facts kept.
  int NewFact(int positive) {
    held_bytes_ += kFactBytes;
    const int id = static_cast<int>(fact_positive_.size());
    fact_positive_.push_back(positive);
    fact_key_.emplace_back();
    return id;
  }

  // "(on a b)", "(not (on a b))", or "(goal-reached)" for the artificial
  // goal (no key).
  std::string FactName(int fact) const {
    const int pos = fact_positive_[fact];
    const Key& key = fact_key_[pos >= 0 ? pos : fact];
    const uint64_t field = KeyField(key, 0);
    if (field == 0) return "(goal-reached)";
    const int predicate = static_cast<int>(field) - 1;
    const size_t arity = domain_.predicates[predicate].parameters.size();
    size_t length = predicate_names_[predicate].size() + 2 + (pos >= 0 ? 6 : 0);
    for (size_t i = 0; i < arity; ++i) {
      length += 1 + objects_[KeyField(key, i + 1) - 1].size();
    }
    std::string s;
    s.reserve(length);
    if (pos >= 0) s += "(not ";
    s += '(';
    s += predicate_names_[predicate];
    for (size_t i = 0; i < arity; ++i) {
      s += ' ';
      s += objects_[KeyField(key, i + 1) - 1];
    }
    s += ')';
    if (pos >= 0) s += ')';
    return s;
  }

  int PositiveFact(const Key& atom) {
    const Key key = atom;  // `atom` may be key_
    bool inserted = false;
    const int next = static_cast<int>(fact_positive_.size());
    const int id = positive_.FindOrInsert(key, next, &inserted);
    if (inserted) {
      NewFact(-1);
      fact_key_[id] = key;
    }
    return id;
  }

  int PositiveFact(int predicate, const std::vector<int>& args) {
    return PositiveFact(MakeKey(predicate, args));
  }

  int NegativeFact(const Key& atom) {
    const int pos = PositiveFact(atom);
    if (const int* id = negative_.Find(fact_key_[pos])) return *id;
    const int id = NewFact(pos);
    negative_.Insert(fact_key_[pos], id);
    return id;
  }

  int NegativeFact(int predicate, const std::vector<int>& args) {
    return NegativeFact(MakeKey(predicate, args));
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
    size_t bytes = 0;
    for (const Conj& a : *acc) {
      for (const Conj& b : other) {
        out.push_back(Merge(a, b));
        if (out.size() > kMaxNormalForm) return false;
        bytes += ConjBytes(out.back());
        if (Spent(bytes)) return false;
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
      if (Spent(0)) return false;
      slots_[f.slots[var]] = o;
      if (!Quantified(f, var + 1, conjunctive, neg, out)) return false;
      if (conjunctive && out->empty()) return true;
    }
    return true;
  }

  // The formula (negated if `neg`) under the current slots, in DNF over
  // fluent literals. {} is FALSE, {{}} is TRUE.
  // Cognitive complexity 77: one case per connective, to be split with the
  // normalisation phase.
  // NOLINTNEXTLINE(readability-function-cognitive-complexity)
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
      if (Spent(0)) return false;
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
  // What Build knows of a precondition literal once the enumeration has
  // checked the constraints: a static atom or an equality holds (it is a
  // constraint), a positive fluent is the fact of its atom (if never added,
  // its constraint found it initially true); anything else is evaluated.
  enum class LiteralMode : char { kEvaluate, kHolds, kFact };

  struct Schema {
    CFormula pre;
    CEffect eff;
    std::vector<std::vector<int>> domains;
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
    size_t slots = 0;
    bool empty = false;  // a parameter type without objects
  };

  // Appends the literals of a conjunction (FALSE for anything else).
  static bool ConjunctionLiterals(
      const CFormula& f, bool neg,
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

  static bool EffectLiterals(const CEffect& e,
                             std::vector<const CEffect*>* out) {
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

  // Cognitive complexity 79: name resolution and normalisation of a schema, to
  // be split by phase.
  // NOLINTNEXTLINE(readability-function-cognitive-complexity)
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
    // Positive atoms on the parameter just bound, which appears once in
    // them, are looked up in an AtomIndex instead.
    out->indexed.resize(n + 1);
    for (size_t depth = 1; depth <= n; ++depth) {
      const int var_term = -order[depth - 1] - 1;
      std::vector<const Constraint*> rest;
      for (const Constraint* c : out->at_depth[depth]) {
        const CFormula& f = *c->formula;
        int position = -1, uses = 0;
        for (size_t i = 0; i < f.terms.size(); ++i) {
          if (f.terms[i] == var_term) {
            position = static_cast<int>(i);
            ++uses;
          }
        }
        if (f.kind != FormulaKind::kAtom || c->negated || uses != 1) {
          rest.push_back(c);
          continue;
        }
        const bool reached = added_[f.predicate];
        (reached ? reached_index_ : init_index_).Want(f.predicate, position);
        out->indexed[depth].push_back(IndexedConstraint{&f, reached, position});
      }
      out->at_depth[depth] = std::move(rest);
    }
    for (const Constraint& c : constraints) {
      const CFormula& f = *c.formula;
      if (f.kind == FormulaKind::kAtom && added_[f.predicate] &&
          std::find(out->reached_predicates.begin(),
                    out->reached_predicates.end(),
                    f.predicate) == out->reached_predicates.end()) {
        out->reached_predicates.push_back(f.predicate);
      }
    }
    out->partial_keys.resize(n + 1);
    out->bitset_ids.resize(n + 1);
    for (size_t depth = 0; depth <= n; ++depth) {
      out->partial_keys[depth].resize(out->indexed[depth].size());
      out->bitset_ids[depth].resize(out->indexed[depth].size());
    }
    for (const std::vector<int>& domain : out->domains) {
      std::vector<uint64_t>& bits = out->domain_bits.emplace_back(words_, 0);
      for (int o : domain) bits[o >> 6] |= uint64_t{1} << (o & 63);
    }
    out->simple = ConjunctionLiterals(out->pre, false, &out->pre_literals) &&
                  EffectLiterals(out->eff, &out->effect_literals);
    for (const auto& [f, neg] : out->pre_literals) {
      LiteralMode mode = LiteralMode::kEvaluate;
      if (f->kind == FormulaKind::kEquals ||
          (f->kind == FormulaKind::kAtom && static_[f->predicate])) {
        mode = LiteralMode::kHolds;
      } else if (f->kind == FormulaKind::kAtom && !neg) {
        mode = LiteralMode::kFact;
      }
      out->pre_modes.push_back(mode);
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
    // The objects of the parameter's type, in order, that pass the indexed
    // constraints (their other arguments are bound already) and then the
    // others. The bitsets are read again after each recursion: a binding
    // grounded in it may have reached an atom that admits a later object.
    const std::vector<IndexedConstraint>& indexed = data.indexed[depth + 1];
    Key* keys = data.partial_keys[depth + 1].data();
    int* ids = data.bitset_ids[depth + 1].data();
    const size_t num_indexed = indexed.size();
    for (size_t k = 0; k < num_indexed; ++k) {
      const IndexedConstraint& c = indexed[k];
      keys[k] = KeyOf(*c.formula);
      ClearKeyField(&keys[k], c.position + 1);
      ids[k] = (c.reached ? reached_index_ : init_index_).Find(keys[k]);
      // No object passes now, so none is grounded and none will.
      if (ids[k] < 0) return {};
    }
    const std::vector<const Constraint*>& checked = data.at_depth[depth + 1];
    const uint64_t* domain = data.domain_bits[var].data();
    const size_t words = words_;
    size_t w = 0;
    uint64_t from_bit = ~uint64_t{0};  // the bits of word w still to visit
    while (w < words) {
      uint64_t m = domain[w] & from_bit;
      for (size_t k = 0; k < num_indexed && m != 0; ++k) {
        m &=
            (indexed[k].reached ? reached_index_ : init_index_).Bits(ids[k])[w];
      }
      if (m == 0) {
        ++w;
        from_bit = ~uint64_t{0};
        continue;
      }
      const int bit = __builtin_ctzll(m);
      from_bit = bit == 63 ? 0 : ~uint64_t{0} << (bit + 1);
      if (Spent(0)) return NormalFormError("");
      slots_[var] = static_cast<int>(w * 64 + bit);
      bool ok = true;
      for (const Constraint* c : checked) {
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

  // The literal (negated if `neg`) under the current slots: 1 TRUE, 0
  // FALSE, 2 a fact (*fact), as ToDnf decides it.
  int Literal(const CFormula& f, bool neg, int* fact) {
    switch (f.kind) {
      case FormulaKind::kTrue:
        return neg ? 0 : 1;
      case FormulaKind::kEquals:
        return (KnownValue(f) == 1) != neg ? 1 : 0;
      case FormulaKind::kAtom: {
        if (static_[f.predicate]) return StaticTrue(f) != neg ? 1 : 0;
        if (!added_[f.predicate] && !StaticTrue(f)) return neg ? 1 : 0;
        *fact = neg ? NegativeFact(KeyOf(f)) : PositiveFact(KeyOf(f));
        return 2;
      }
      default:
        return 0;  // not a literal: never asked
    }
  }

  // Build for a simple schema: one action, one unconditional effect, facts
  // created in the order the normal forms would create them.
  void BuildSimple(size_t num_params, const Schema& data) {
    GroundAction a;
    a.pre.reserve(data.pre_literals.size());
    for (size_t k = 0; k < data.pre_literals.size(); ++k) {
      const auto& [f, neg] = data.pre_literals[k];
      const LiteralMode mode = data.pre_modes[k];
      if (mode == LiteralMode::kHolds) continue;
      if (mode == LiteralMode::kFact) {
        a.pre.push_back(PositiveFact(KeyOf(*f)));
        continue;
      }
      int fact = -1;
      const int v = Literal(*f, neg, &fact);
      if (v == 0) return;  // FALSE: the remaining literals are not visited
      if (v == 2) a.pre.push_back(fact);
    }
    SortUnique(&a.pre);
    a.schema = schema_;
    a.args.assign(slots_.begin(), slots_.begin() + num_params);
    a.effects.reserve(1);
    GroundEffect& e = a.effects.emplace_back();
    // Room for the negated facts MaintainNegations may add.
    e.add.reserve(data.effect_literals.size());
    e.del.reserve(data.effect_literals.size());
    for (const CEffect* lit : data.effect_literals) {
      const int fact = PositiveFact(TermsKey(lit->predicate, lit->terms));
      (lit->kind == EffectKind::kAdd ? e.add : e.del).push_back(fact);
    }
    Normalize(&e);
    for (int f : e.add) Reach(f);
    held_bytes_ += ActionBytes(a);
    actions_.push_back(std::move(a));
  }

  void Reach(int fact) {
    const Key& key = fact_key_[fact];
    if (!reached_.Insert(key, 1)) return;
    const int predicate = static_cast<int>(KeyField(key, 0)) - 1;
    ++reached_count_[predicate];
    if (reached_index_.Wanted(predicate)) reached_index_.Add(key);
  }

  Expected<void> Build(size_t num_params, const CFormula& pre,
                       const CEffect& eff) {
    if (schema_data_->simple) {
      BuildSimple(num_params, *schema_data_);
      return {};
    }
    const std::vector<int> args(slots_.begin(), slots_.begin() + num_params);
    Dnf pre_dnf;
    if (!ToDnf(pre, false, &pre_dnf)) {
      return NormalFormError(ToString(domain_.actions[schema_].location) +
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
      return NormalFormError(
          ToString(domain_.actions[schema_].location) + ": the effect of '" +
          domain_.actions[schema_].name + "' has too large a normal form");
    }
    for (Conj& p : pre_dnf) {
      GroundAction a;
      a.schema = schema_;
      a.args = args;
      a.pre = std::move(p);
      GroundEffect unconditional;
      for (const auto& [cond, sets] : effects) {
        Conj rest;
        std::set_difference(cond.begin(), cond.end(), a.pre.begin(),
                            a.pre.end(), std::back_inserter(rest));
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
        for (int f : e.add) Reach(f);
      }
      held_bytes_ += ActionBytes(a);
      actions_.push_back(std::move(a));
    }
    if (Spent(0)) return NormalFormError("");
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
    // e->del minus e->add, in place.
    auto out = e->del.begin();
    auto add = e->add.begin();
    for (int f : e->del) {
      while (add != e->add.end() && *add < f) ++add;
      if (add == e->add.end() || *add != f) *out++ = f;
    }
    e->del.erase(out, e->del.end());
  }

  // Negated fluents are facts of their own: adding p deletes (not p) and
  // deleting p adds it.
  void MaintainNegations() {
    std::vector<int> negation_of(fact_positive_.size(), -1);
    bool any = false;
    for (size_t f = 0; f < fact_positive_.size(); ++f) {
      if (fact_positive_[f] >= 0) {
        negation_of[fact_positive_[f]] = static_cast<int>(f);
        any = true;
      }
    }
    if (!any) return;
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
        // Effects are normalized already: only a grown one changes.
        if (e.add.size() != adds || e.del.size() != dels) Normalize(&e);
      }
    }
  }

  // Cognitive complexity 106: pruning and renumbering in one pass, to be split
  // with the grounding phases.
  // NOLINTNEXTLINE(readability-function-cognitive-complexity)
  void Finish(const std::vector<int>& init) {
    const size_t nf = fact_positive_.size();
    const size_t na = actions_.size();
    // Relaxed reachability, over flat lists: the actions needing each fact
    // (users_begin), the effects whose condition needs it (cond_begin),
    // and each effect's unsatisfied condition count (effect_begin[a] + e).
    std::vector<int> pre_count(na), effect_begin(na + 1, 0);
    std::vector<int> users_begin(nf + 1, 0), cond_begin(nf + 1, 0);
    for (size_t a = 0; a < na; ++a) {
      const GroundAction& action = actions_[a];
      pre_count[a] = static_cast<int>(action.pre.size());
      for (int f : action.pre) ++users_begin[f + 1];
      for (const GroundEffect& e : action.effects) {
        for (int f : e.condition) ++cond_begin[f + 1];
      }
      effect_begin[a + 1] =
          effect_begin[a] + static_cast<int>(action.effects.size());
    }
    for (size_t f = 0; f < nf; ++f) {
      users_begin[f + 1] += users_begin[f];
      cond_begin[f + 1] += cond_begin[f];
    }
    std::vector<int> users(users_begin[nf]), cond_users(cond_begin[nf]);
    std::vector<int> cond_count(effect_begin[na]);
    {
      std::vector<int> user_fill(users_begin.begin(), users_begin.end() - 1);
      std::vector<int> cond_fill(cond_begin.begin(), cond_begin.end() - 1);
      for (size_t a = 0; a < na; ++a) {
        const GroundAction& action = actions_[a];
        for (int f : action.pre) users[user_fill[f]++] = static_cast<int>(a);
        for (size_t e = 0; e < action.effects.size(); ++e) {
          const int id = effect_begin[a] + static_cast<int>(e);
          cond_count[id] = static_cast<int>(action.effects[e].condition.size());
          for (int f : action.effects[e].condition) {
            cond_users[cond_fill[f]++] = id;
          }
        }
      }
    }
    // The action of an effect id.
    std::vector<int> effect_action(effect_begin[na]);
    for (size_t a = 0; a < na; ++a) {
      for (int id = effect_begin[a]; id < effect_begin[a + 1]; ++id) {
        effect_action[id] = static_cast<int>(a);
      }
    }
    std::vector<char> reached(nf, 0);
    std::vector<char> applicable(na, 0);
    std::vector<int> queue;
    queue.reserve(nf);
    auto reach = [&](int f) {
      if (!reached[f]) {
        reached[f] = 1;
        queue.push_back(f);
      }
    };
    auto fire = [&](int id) {
      const int a = effect_action[id];
      for (int f : actions_[a].effects[id - effect_begin[a]].add) reach(f);
    };
    auto make_applicable = [&](int a) {
      applicable[a] = 1;
      for (int id = effect_begin[a]; id < effect_begin[a + 1]; ++id) {
        if (cond_count[id] == 0) fire(id);
      }
    };
    for (int f : init) reach(f);
    for (size_t a = 0; a < na; ++a) {
      if (pre_count[a] == 0) make_applicable(static_cast<int>(a));
    }
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int k = users_begin[f]; k < users_begin[f + 1]; ++k) {
        const int a = users[k];
        if (--pre_count[a] == 0) make_applicable(a);
      }
      for (int k = cond_begin[f]; k < cond_begin[f + 1]; ++k) {
        const int id = cond_users[k];
        if (--cond_count[id] == 0 && applicable[effect_action[id]]) fire(id);
      }
    }
    for (int g : goal_) {
      if (!reached[g]) {
        result_.outcome = GroundingOutcome::kGoalFalse;
        return;
      }
    }
    // The reachable actions, with their reachable effects.
    int reachable_actions = 0;
    for (size_t a = 0; a < na; ++a) {
      if (!applicable[a]) continue;
      ++reachable_actions;
      GroundAction& action = actions_[a];
      size_t kept = 0;
      for (size_t e = 0; e < action.effects.size(); ++e) {
        if (cond_count[effect_begin[a] + e] != 0) continue;
        if (kept != e) action.effects[kept] = std::move(action.effects[e]);
        ++kept;
      }
      action.effects.resize(kept);
    }
    int reachable_facts = 0;
    for (char r : reached) reachable_facts += r;
    result_.stats.reachable_facts = reachable_facts;
    result_.stats.reachable_actions = reachable_actions;
    // Facts that hold initially and are never deleted always hold; facts no
    // precondition, condition or goal mentions do not matter.
    std::vector<char> deleted(nf, 0), relevant(nf, 0), in_init(nf, 0);
    for (int f : init) in_init[f] = 1;
    for (size_t a = 0; a < na; ++a) {
      if (!applicable[a]) continue;
      const GroundAction& action = actions_[a];
      for (int f : action.pre) relevant[f] = 1;
      for (const GroundEffect& e : action.effects) {
        for (int f : e.del) deleted[f] = 1;
        for (int f : e.condition) relevant[f] = 1;
      }
    }
    for (int g : goal_) relevant[g] = 1;
    std::vector<int> new_id(nf, -1);
    Task& task = result_.task;
    int kept_facts = 0;
    for (size_t f = 0; f < nf; ++f) {
      const bool always = in_init[f] && !deleted[f];
      if (reached[f] && relevant[f] && !always) new_id[f] = kept_facts++;
    }
    task.facts.reserve(kept_facts);
    for (size_t f = 0; f < nf; ++f) {
      if (new_id[f] >= 0) task.facts.push_back(FactName(static_cast<int>(f)));
    }
    // In place; stays sorted: new ids keep the order.
    auto remap = [&](std::vector<int>* v) {
      auto out = v->begin();
      for (int f : *v) {
        if (new_id[f] >= 0) *out++ = new_id[f];
      }
      v->erase(out, v->end());
    };
    task.actions.reserve(reachable_actions);
    for (size_t a = 0; a < na; ++a) {
      if (!applicable[a]) continue;
      GroundAction& action = actions_[a];
      remap(&action.pre);
      size_t kept = 0;
      for (size_t e = 0; e < action.effects.size(); ++e) {
        GroundEffect& effect = action.effects[e];
        remap(&effect.condition);
        remap(&effect.add);
        remap(&effect.del);
        if (effect.add.empty() && effect.del.empty()) continue;
        if (kept != e) action.effects[kept] = std::move(effect);
        ++kept;
      }
      action.effects.resize(kept);
      if (kept == 0) continue;
      task.actions.push_back(std::move(action));
    }
    for (int f : init) {
      if (new_id[f] >= 0) task.init.push_back(new_id[f]);
    }
    task.goal = goal_;
    remap(&task.goal);
    task.objects = std::move(objects_);
    for (const Action& a : domain_.actions) task.schema_names.push_back(a.name);
    result_.stats.relevant_facts = static_cast<int>(task.facts.size());
  }

  const Domain& domain_;
  const Problem& problem_;
  const GroundingLimits limits_;
  Clock::time_point deadline_;
  long long clock_calls_ = 0;
  size_t held_bytes_ = 0;  // estimated, of actions_ and the facts
  std::optional<Unexpected> limit_error_;
  GroundingResult result_;
  std::vector<std::string> objects_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, std::vector<int>> type_objects_;
  std::vector<std::string> predicate_names_;
  std::unordered_map<std::string, int> predicate_index_;
  std::vector<char> static_, added_;
  KeyMap init_atoms_;
  KeyMap reached_;  // atoms possibly reachable
  AtomIndex init_index_, reached_index_;
  std::vector<long long> reached_count_;  // per predicate, atoms reached
  size_t words_ = 1;                      // of a bitset over the objects
  KeyMap positive_, negative_;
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

Expected<GroundingResult> Ground(const Domain& domain, const Problem& problem,
                                 const GroundingLimits& limits) {
  Grounder grounder(domain, problem, limits);
  return grounder.Run();
}

}  // namespace nmr_deliberation::planning

// Classes of interchangeable objects, and canonical states under them.
#include "nmr_deliberation/planning/symmetry.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace nmr_deliberation::planning {

namespace {

// splitmix64's finaliser: a well-mixed 64-bit value of a combination.
uint64_t Mix(uint64_t h, uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBULL;
  return h ^ (h >> 31);
}

// The names inside a fact's parentheses: "(not (at t1 kitchen))" gives
// "not", "at", "t1", "kitchen".
std::vector<std::string> Tokens(const std::string& fact) {
  std::vector<std::string> tokens;
  std::string token;
  for (char c : fact) {
    if (c == '(' || c == ')' || c == ' ') {
      if (!token.empty()) tokens.push_back(std::move(token));
      token.clear();
    } else {
      token += c;
    }
  }
  if (!token.empty()) tokens.push_back(std::move(token));
  return tokens;
}

// Appends `facts` renamed to `out`, sorted, preceded by their number; false
// if one has no image.
template <typename MapFn>
bool AppendRenamed(const std::vector<int>& facts, MapFn map,
                   std::vector<int>* out) {
  const size_t begin = out->size();
  out->push_back(static_cast<int>(facts.size()));
  for (int f : facts) {
    const int g = map(f);
    if (g < 0) return false;
    out->push_back(g);
  }
  std::sort(out->begin() + begin + 1, out->end());
  return true;
}

}  // namespace

size_t ObjectSymmetry::VectorHash::operator()(const std::vector<int>& v) const {
  uint64_t h = v.size();
  for (int x : v) h = Mix(h, static_cast<uint64_t>(x));
  return static_cast<size_t>(h);
}

ObjectSymmetry::ObjectSymmetry(const Task& task)
    : task_(task),
      facts_of_object_(task.objects.size()),
      actions_of_object_(task.objects.size()),
      in_init_(task.facts.size(), 0),
      in_goal_(task.facts.size(), 0),
      class_of_(task.objects.size(), -1),
      class_args_(task.facts.size(), 0),
      renaming_(task.objects.size()),
      colour_(task.objects.size(), 0),
      next_colour_(task.objects.size(), 0),
      incidences_(task.objects.size()),
      tied_(task.objects.size(), 0),
      slot_of_(task.objects.size(), 0) {
  for (int f : task.init) in_init_[f] = 1;
  for (int f : task.goal) in_goal_[f] = 1;
  for (size_t o = 0; o < renaming_.size(); ++o) {
    renaming_[o] = static_cast<int>(o);
  }
  ParseFacts();
  const std::vector<std::vector<int>> groups = CandidateGroups();
  if (groups.empty()) return;
  IndexActions(groups);
  FindClasses(groups);
  for (size_t c = 0; c < classes_.size(); ++c) {
    for (int o : classes_[c]) class_of_[o] = static_cast<int>(c);
  }
  for (size_t f = 0; f < atoms_.size(); ++f) {
    for (int o : atoms_[f].args) class_args_[f] += class_of_[o] >= 0;
  }
  size_t objects = 0;
  for (const std::vector<int>& c : classes_) objects += c.size();
  size_t table = 16;
  while (table < 2 * objects) table *= 2;
  tie_keys_.assign(table, 0);
  tie_counts_.assign(table, 0);
  tie_stamps_.assign(table, 0);
  MarkUniqueActions();
}

// An action is unique when no other has its schema and arguments (one
// ground action per binding: no disjunct of a normal form, no second
// artificial goal action). PruneSymmetricActions() relies on it.
void ObjectSymmetry::MarkUniqueActions() {
  if (classes_.empty()) return;
  std::unordered_map<std::vector<int>, int, VectorHash> count;
  std::vector<int> key;
  auto binding = [&](const GroundAction& a) {
    key.assign(1, a.schema);
    key.insert(key.end(), a.args.begin(), a.args.end());
    return key;
  };
  for (const GroundAction& a : task_.actions) ++count[binding(a)];
  unique_action_.resize(task_.actions.size());
  for (size_t a = 0; a < task_.actions.size(); ++a) {
    unique_action_[a] = count[binding(task_.actions[a])] == 1;
    max_args_ = std::max(max_args_, task_.actions[a].args.size());
  }
}

std::string ObjectSymmetry::Describe() const {
  std::string text;
  for (const std::vector<int>& c : classes_) {
    if (!text.empty()) text += ' ';
    text += '{';
    for (size_t k = 0; k < c.size(); ++k) {
      if (k > 0) text += ' ';
      text += task_.objects[c[k]];
    }
    text += '}';
  }
  return text;
}

// Each fact's predicate and objects, read from its name. Tokens that are no
// object (none in the grounding's names) stay part of the predicate, with
// their position, so that renaming objects never changes them.
void ObjectSymmetry::ParseFacts() {
  std::unordered_map<std::string, int> object_index, predicate_index;
  for (size_t o = 0; o < task_.objects.size(); ++o) {
    object_index.emplace(task_.objects[o], static_cast<int>(o));
  }
  atoms_.resize(task_.facts.size());
  size_t table = 16;
  while (table < 2 * task_.facts.size()) table *= 2;
  fact_table_.assign(table, -1);
  for (size_t f = 0; f < task_.facts.size(); ++f) {
    const std::vector<std::string> tokens = Tokens(task_.facts[f]);
    Atom& atom = atoms_[f];
    std::string predicate;
    size_t first = 0;
    if (tokens.size() > 1 && tokens[0] == "not") {
      predicate = "not ";
      first = 1;
    }
    for (size_t i = first; i < tokens.size(); ++i) {
      const auto it = object_index.find(tokens[i]);
      if (i == first || it == object_index.end()) {
        predicate += tokens[i] + " ";
      } else {
        predicate += "_ ";
        atom.args.push_back(it->second);
      }
    }
    atom.predicate =
        predicate_index
            .emplace(predicate, static_cast<int>(predicate_index.size()))
            .first->second;
    size_t slot = AtomHash(atom, renaming_) & (table - 1);
    while (fact_table_[slot] >= 0) slot = (slot + 1) & (table - 1);
    fact_table_[slot] = static_cast<int>(f);
    for (size_t i = 0; i < atom.args.size(); ++i) {
      const int o = atom.args[i];
      if (std::find(atom.args.begin(), atom.args.begin() + i, o) ==
          atom.args.begin() + i) {
        facts_of_object_[o].push_back(static_cast<int>(f));
      }
    }
  }
}

// Objects that might be interchangeable: those with the same occurrences
// (predicate and position, in the initial state or not, in the goal or
// not; schema and position among action arguments). A necessary condition,
// cheap to compute; the groups of two or more objects are then checked.
std::vector<std::vector<int>> ObjectSymmetry::CandidateGroups() const {
  const size_t n = task_.objects.size();
  std::vector<std::vector<uint64_t>> occurrences(n);
  for (size_t f = 0; f < atoms_.size(); ++f) {
    const Atom& atom = atoms_[f];
    for (size_t i = 0; i < atom.args.size(); ++i) {
      occurrences[atom.args[i]].push_back(
          Mix(Mix(Mix(1, atom.predicate), i), in_init_[f] * 2 + in_goal_[f]));
    }
  }
  for (const GroundAction& a : task_.actions) {
    for (size_t i = 0; i < a.args.size(); ++i) {
      occurrences[a.args[i]].push_back(Mix(Mix(2, a.schema), i));
    }
  }
  std::vector<std::pair<uint64_t, int>> keyed;
  for (size_t o = 0; o < n; ++o) {
    if (facts_of_object_[o].empty()) continue;
    std::sort(occurrences[o].begin(), occurrences[o].end());
    uint64_t h = 0;
    for (uint64_t v : occurrences[o]) h = Mix(h, v);
    keyed.emplace_back(h, static_cast<int>(o));
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::vector<int>> groups;
  for (size_t k = 0; k < keyed.size();) {
    size_t end = k;
    while (end < keyed.size() && keyed[end].first == keyed[k].first) ++end;
    if (end - k >= 2) {
      groups.emplace_back();
      for (size_t i = k; i < end; ++i) groups.back().push_back(keyed[i].second);
      std::sort(groups.back().begin(), groups.back().end());
    }
    k = end;
  }
  return groups;
}

// For every candidate object, the actions that mention it (as an argument
// or in a fact), and the signatures of all those actions.
void ObjectSymmetry::IndexActions(const std::vector<std::vector<int>>& groups) {
  std::vector<char> candidate(task_.objects.size(), 0);
  for (const std::vector<int>& g : groups) {
    for (int o : g) candidate[o] = 1;
  }
  std::vector<int> mentioned, signature;
  for (size_t a = 0; a < task_.actions.size(); ++a) {
    const GroundAction& action = task_.actions[a];
    mentioned.assign(action.args.begin(), action.args.end());
    auto add_facts = [&](const std::vector<int>& facts) {
      for (int f : facts) {
        mentioned.insert(mentioned.end(), atoms_[f].args.begin(),
                         atoms_[f].args.end());
      }
    };
    add_facts(action.pre);
    for (const GroundEffect& e : action.effects) {
      add_facts(e.condition);
      add_facts(e.add);
      add_facts(e.del);
    }
    std::sort(mentioned.begin(), mentioned.end());
    mentioned.erase(std::unique(mentioned.begin(), mentioned.end()),
                    mentioned.end());
    bool relevant = false;
    for (int o : mentioned) {
      if (!candidate[o]) continue;
      actions_of_object_[o].push_back(static_cast<int>(a));
      relevant = true;
    }
    if (!relevant) continue;
    ActionSignature(static_cast<int>(a), renaming_, &signature);
    action_index_.emplace(signature, static_cast<int>(a));
  }
}

// A hash of the atom with its objects renamed.
uint64_t ObjectSymmetry::AtomHash(const Atom& atom,
                                  const std::vector<int>& renaming) {
  uint64_t h = Mix(6, atom.predicate);
  for (int o : atom.args) h = Mix(h, renaming[o]);
  return h;
}

// The fact whose objects are those of `fact` renamed, or -1: looked up in
// fact_table_ (open addressing over the facts' atom hashes), no allocation.
int ObjectSymmetry::MapFact(int fact, const std::vector<int>& renaming) const {
  const Atom& atom = atoms_[fact];
  bool moved = false;
  for (int o : atom.args) moved |= renaming[o] != o;
  if (!moved) return fact;
  const size_t mask = fact_table_.size() - 1;
  for (size_t slot = AtomHash(atom, renaming) & mask; fact_table_[slot] >= 0;
       slot = (slot + 1) & mask) {
    const Atom& other = atoms_[fact_table_[slot]];
    if (other.predicate != atom.predicate) continue;
    bool same = true;
    for (size_t i = 0; same && i < atom.args.size(); ++i) {
      same = other.args[i] == renaming[atom.args[i]];
    }
    if (same) return fact_table_[slot];
  }
  return -1;
}

// What identifies an action up to the order of its facts and effects: its
// schema, arguments, precondition and effects, all renamed. False if a fact
// has no image.
bool ObjectSymmetry::ActionSignature(int action,
                                     const std::vector<int>& renaming,
                                     std::vector<int>* signature) const {
  const GroundAction& a = task_.actions[action];
  auto map = [&](int f) { return MapFact(f, renaming); };
  signature->assign(1, a.schema);
  for (int o : a.args) signature->push_back(renaming[o]);
  if (!AppendRenamed(a.pre, map, signature)) return false;
  std::vector<std::vector<int>> effects(a.effects.size());
  for (size_t e = 0; e < a.effects.size(); ++e) {
    if (!AppendRenamed(a.effects[e].condition, map, &effects[e]) ||
        !AppendRenamed(a.effects[e].add, map, &effects[e]) ||
        !AppendRenamed(a.effects[e].del, map, &effects[e])) {
      return false;
    }
  }
  std::sort(effects.begin(), effects.end());
  for (const std::vector<int>& e : effects) {
    signature->insert(signature->end(), e.begin(), e.end());
  }
  return true;
}

// Whether swapping objects a and b maps the initial state, the goal and the
// actions to themselves. Only facts and actions mentioning a or b can
// change; a swap is its own inverse, so each must map onto one of the task.
bool ObjectSymmetry::IsTranspositionSymmetry(int a, int b) {
  renaming_[a] = b;
  renaming_[b] = a;
  bool symmetric = true;
  std::vector<int> signature;
  for (int o : {a, b}) {
    for (int f : facts_of_object_[o]) {
      const int g = MapFact(f, renaming_);
      if (g < 0 || in_init_[f] != in_init_[g] || in_goal_[f] != in_goal_[g]) {
        symmetric = false;
        break;
      }
    }
    for (size_t k = 0; symmetric && k < actions_of_object_[o].size(); ++k) {
      if (!ActionSignature(actions_of_object_[o][k], renaming_, &signature) ||
          action_index_.count(signature) == 0) {
        symmetric = false;
      }
    }
    if (!symmetric) break;
  }
  renaming_[a] = a;
  renaming_[b] = b;
  return symmetric;
}

// Splits each candidate group into classes: the objects that can be swapped
// with the group's first one form a class (swaps with a common object
// generate every permutation of them), and the rest is split again.
void ObjectSymmetry::FindClasses(const std::vector<std::vector<int>>& groups) {
  for (const std::vector<int>& group : groups) {
    std::vector<int> remaining = group;
    while (remaining.size() >= 2) {
      std::vector<int> found(1, remaining[0]), rest;
      for (size_t k = 1; k < remaining.size(); ++k) {
        if (IsTranspositionSymmetry(remaining[0], remaining[k])) {
          found.push_back(remaining[k]);
        } else {
          rest.push_back(remaining[k]);
        }
      }
      if (found.size() >= 2) classes_.push_back(std::move(found));
      remaining.swap(rest);
    }
  }
  std::sort(classes_.begin(), classes_.end());
}

// Number of distinct colours among the class objects; marks in tied_ the
// objects whose colour another one shares. Colours are counted in a small
// open-addressing table, stamped so that it needs no clearing.
int ObjectSymmetry::MarkTies() {
  ++stamp_;
  const size_t mask = tie_keys_.size() - 1;
  int distinct = 0;
  for (const std::vector<int>& c : classes_) {
    for (int o : c) {
      const uint64_t colour = colour_[o];
      size_t slot = colour & mask;
      while (tie_stamps_[slot] == stamp_ && tie_keys_[slot] != colour) {
        slot = (slot + 1) & mask;
      }
      if (tie_stamps_[slot] != stamp_) {
        tie_stamps_[slot] = stamp_;
        tie_keys_[slot] = colour;
        tie_counts_[slot] = 0;
        ++distinct;
      }
      ++tie_counts_[slot];
      slot_of_[o] = static_cast<int>(slot);
    }
  }
  for (const std::vector<int>& c : classes_) {
    for (int o : c) tied_[o] = tie_counts_[slot_of_[o]] >= 2;
  }
  return distinct;
}

// One round of colour refinement over `facts`: an object's colour is
// refined by the predicates and positions it occurs at and the colours of
// the other objects of those facts. Objects outside the classes keep their
// identity (every symmetry fixes them).
void ObjectSymmetry::RefineOnce(const std::vector<int>& facts) {
  for (const std::vector<int>& c : classes_) {
    for (int o : c) incidences_[o].clear();
  }
  for (int f : facts) {
    const Atom& atom = atoms_[f];
    for (size_t i = 0; i < atom.args.size(); ++i) {
      if (class_of_[atom.args[i]] < 0) continue;
      uint64_t h = Mix(Mix(4, atom.predicate), i);
      for (size_t j = 0; j < atom.args.size(); ++j) {
        const int other = atom.args[j];
        if (j == i) continue;
        h = Mix(h, class_of_[other] >= 0 ? colour_[other]
                                         : static_cast<uint64_t>(other));
      }
      incidences_[atom.args[i]].push_back(h);
    }
  }
  for (const std::vector<int>& c : classes_) {
    for (int o : c) {
      std::sort(incidences_[o].begin(), incidences_[o].end());
      uint64_t h = colour_[o];
      for (uint64_t v : incidences_[o]) h = Mix(h, v);
      next_colour_[o] = h;
    }
  }
  for (const std::vector<int>& c : classes_) {
    for (int o : c) colour_[o] = next_colour_[o];
  }
}

// Refines the colours, `distinct` of them so far, until no colour splits;
// returns their number. The first round (`all_facts`) reads every fact of
// the state; a fact with at most one class object says the same in every
// round, so the later rounds read only the facts that join two
// (relational_facts_).
int ObjectSymmetry::Refine(bool all_facts, int distinct) {
  const std::vector<int>* facts = all_facts ? &true_facts_ : &relational_facts_;
  for (;;) {
    RefineOnce(*facts);
    const int now = MarkTies();
    if (now <= distinct) return now;
    distinct = now;
    if (relational_facts_.empty()) return distinct;
    facts = &relational_facts_;
  }
}

// Colours that order each class's objects by their part in the state. After
// refinement, objects of one colour are interchangeable in the state unless
// a fact joins two tied objects (a sandwich on a tray, both alike): then
// one of the tied objects of the smallest colour gets a colour of its own
// and refinement runs again, until no fact joins tied objects.
void ObjectSymmetry::ColourState() {
  size_t objects = 0;
  for (size_t c = 0; c < classes_.size(); ++c) {
    for (int o : classes_[c]) colour_[o] = Mix(3, c);
    objects += classes_[c].size();
  }
  int distinct = Refine(true, static_cast<int>(classes_.size()));
  // Each round gives one more object a colour of its own.
  for (size_t round = 0; round < objects; ++round) {
    int pick = -1;
    for (int f : relational_facts_) {
      int tied_args = 0;
      for (int o : atoms_[f].args) tied_args += class_of_[o] >= 0 && tied_[o];
      if (tied_args < 2) continue;
      for (int o : atoms_[f].args) {
        if (class_of_[o] < 0 || !tied_[o]) continue;
        if (pick < 0 || colour_[o] < colour_[pick] ||
            (colour_[o] == colour_[pick] && o < pick)) {
          pick = o;
        }
      }
    }
    if (pick < 0) return;
    colour_[pick] = Mix(colour_[pick], 5);
    distinct = Refine(false, distinct + 1);
  }
}

// The facts of the state `bits` that mention an object of a class, into
// true_facts_, and those that mention two, into relational_facts_.
void ObjectSymmetry::CollectFacts(const uint64_t* bits) {
  const size_t words = (task_.facts.size() + 63) / 64;
  true_facts_.clear();
  relational_facts_.clear();
  for (size_t w = 0; w < words; ++w) {
    uint64_t x = bits[w];
    while (x != 0) {
      const int f = static_cast<int>(w * 64 + __builtin_ctzll(x));
      x &= x - 1;
      if (class_args_[f] > 0) true_facts_.push_back(f);
      if (class_args_[f] > 1) relational_facts_.push_back(f);
    }
  }
}

// Renames each class's objects so that the k-th smallest by colour (ties by
// index) becomes the class's k-th object. The renaming is a symmetry, so
// the key is a state symmetric to `bits`; states of one orbit get the same
// colours, hence usually the same key.
void ObjectSymmetry::Canonical(const uint64_t* bits, uint64_t* key) {
  const size_t words = (task_.facts.size() + 63) / 64;
  coloured_.clear();
  CollectFacts(bits);
  for (size_t w = 0; w < words; ++w) key[w] = bits[w];
  for (int f : true_facts_) key[f >> 6] &= ~(uint64_t{1} << (f & 63));
  if (true_facts_.empty()) return;
  ColourState();
  coloured_.assign(bits, bits + words);
  for (const std::vector<int>& c : classes_) {
    order_ = c;
    std::sort(order_.begin(), order_.end(), [&](int x, int y) {
      return colour_[x] != colour_[y] ? colour_[x] < colour_[y] : x < y;
    });
    for (size_t k = 0; k < c.size(); ++k) renaming_[order_[k]] = c[k];
  }
  for (int f : true_facts_) {
    const int g = MapFact(f, renaming_);
    if (g < 0) {
      std::fprintf(stderr, "ObjectSymmetry: %s has no image\n",
                   task_.facts[f].c_str());
      std::abort();  // a class that is no symmetry: a bug
    }
    key[g >> 6] |= uint64_t{1} << (g & 63);
  }
  for (const std::vector<int>& c : classes_) {
    for (int o : c) renaming_[o] = o;
  }
}

// After ColourState(), the objects of one colour (tied) can be permuted
// freely without changing the state: each fact holds at most one of them,
// and the others of the fact have colours of their own. Two unique actions
// of one schema whose arguments differ only by such a permutation (the
// same colours, the same pattern of repeated arguments, the same untied
// objects) are therefore mapped onto each other by a symmetry that fixes
// the state, and so are their successors: one of them is enough.
void ObjectSymmetry::PruneSymmetricActions(
    const uint64_t* bits, const std::vector<std::vector<int>*>& lists) {
  if (classes_.empty()) return;
  // The search expands a state right after registering it: its colours are
  // then still those Canonical() computed.
  const size_t words = (task_.facts.size() + 63) / 64;
  if (coloured_.size() != words ||
      !std::equal(bits, bits + words, coloured_.begin())) {
    CollectFacts(bits);
    ColourState();
    coloured_.assign(bits, bits + words);
  }
  const size_t stride = 1 + 2 * max_args_;
  for (std::vector<int>* list : lists) {
    size_t table = 16;
    while (table < 2 * list->size()) table *= 2;
    action_slots_.assign(table, -1);
    action_keys_.assign(list->size() * stride, 0);
    size_t kept = 0;
    for (size_t k = 0; k < list->size(); ++k) {
      const int action = (*list)[k];
      if (!unique_action_[action]) {
        (*list)[kept++] = action;
        continue;
      }
      // The key: schema, then per argument its colour and the position
      // where it first occurs if it is tied, else the object itself.
      uint64_t* key = &action_keys_[kept * stride];
      std::fill(key, key + stride, 0);
      const GroundAction& a = task_.actions[action];
      key[0] = static_cast<uint64_t>(a.schema) + 2;
      for (size_t i = 0; i < a.args.size(); ++i) {
        const int o = a.args[i];
        if (class_of_[o] >= 0 && tied_[o]) {
          size_t first = 0;
          while (a.args[first] != o) ++first;
          key[1 + 2 * i] = colour_[o];
          key[2 + 2 * i] = first + 1;
        } else {
          key[1 + 2 * i] = static_cast<uint64_t>(o);
        }
      }
      uint64_t h = 0;
      for (size_t i = 0; i < stride; ++i) h = Mix(h, key[i]);
      size_t slot = h & (table - 1);
      bool seen = false;
      for (; action_slots_[slot] >= 0; slot = (slot + 1) & (table - 1)) {
        const uint64_t* other = &action_keys_[action_slots_[slot] * stride];
        if (std::equal(key, key + stride, other)) {
          seen = true;
          break;
        }
      }
      if (seen) continue;
      action_slots_[slot] = static_cast<int>(kept);
      (*list)[kept++] = action;
    }
    list->resize(kept);
  }
}

}  // namespace nmr_deliberation::planning

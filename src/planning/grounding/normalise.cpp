// Names to numbers, and the compiled formulas of the actions and the goal.
#include "normalise.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "keys.h"

namespace nmr_deliberation::planning::grounding {

namespace {

// Variables in scope while compiling: name and slot, innermost last.
using Scope = std::vector<std::pair<std::string, int>>;

// The number of a name the parser checked; 0 for one it did not know.
int IndexOf(const std::unordered_map<std::string, int>& index,
            const std::string& name) {
  auto it = index.find(name);
  return it == index.end() ? 0 : it->second;
}

// Each declared type's ancestors, itself first.
class TypeTree {
 public:
  explicit TypeTree(const Domain& domain) {
    for (const TypeDecl& t : domain.types) {
      for (const std::string& p : t.parents) parents_[t.name].push_back(p);
    }
  }
  std::vector<std::string> Ancestors(const std::string& type) const {
    std::vector<std::string> out{type};
    for (size_t i = 0; i < out.size(); ++i) {
      auto it = parents_.find(out[i]);
      if (it == parents_.end()) continue;
      for (const std::string& p : it->second) {
        if (std::find(out.begin(), out.end(), p) == out.end()) {
          out.push_back(p);
        }
      }
    }
    return out;
  }

 private:
  std::unordered_map<std::string, std::vector<std::string>> parents_;
};

// Numbers the objects and files each under every type it has.
void NumberObjects(const Domain& domain, const Problem& problem, Names* names) {
  const TypeTree tree(domain);
  for (const TypedName& o : AllObjects(domain, problem)) {
    const int id = static_cast<int>(names->objects.size());
    names->objects.push_back(o.name);
    names->object_index[o.name] = id;
    std::vector<std::string> all{"object"};
    for (const std::string& t : o.types) {
      for (const std::string& a : tree.Ancestors(t)) {
        if (std::find(all.begin(), all.end(), a) == all.end()) {
          all.push_back(a);
        }
      }
    }
    for (const std::string& t : all) names->type_objects[t].push_back(id);
  }
}

void MarkFluents(const Effect& e, Names* names) {
  if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
    const int p = IndexOf(names->predicate_index, e.predicate);
    names->is_static[p] = 0;
    if (e.kind == EffectKind::kAdd) names->added[p] = 1;
  }
  for (const Effect& c : e.children) MarkFluents(c, names);
}

void NumberPredicates(const Domain& domain, Names* names) {
  for (const Predicate& p : domain.predicates) {
    names->predicate_index[p.name] = static_cast<int>(names->predicates.size());
    names->predicates.push_back(p.name);
    names->arity.push_back(p.parameters.size());
  }
  names->is_static.assign(names->predicates.size(), 1);
  names->added.assign(names->predicates.size(), 0);
  for (const Action& a : domain.actions) MarkFluents(a.effect, names);
}

// What fits in a Key (16 numbers of 16 bits).
Expected<void> CheckKeyBounds(const Domain& domain, const Problem& problem,
                              const Names& names) {
  if (names.objects.size() >= 65535 || names.predicates.size() >= 65535) {
    return Unexpected(ErrorCode::kResource, problem.file +
                                                ": more than 65534 objects or "
                                                "predicates");
  }
  for (const Predicate& p : domain.predicates) {
    if (p.parameters.size() + 1 > kMaxKeyNumbers) {
      return Unexpected(ErrorCode::kResource,
                        ToString(p.location) + ": predicate '" + p.name +
                            "' has more than 15 parameters");
    }
  }
  for (const Action& a : domain.actions) {
    if (a.parameters.size() > kMaxKeyNumbers) {
      return Unexpected(ErrorCode::kResource,
                        ToString(a.location) + ": action '" + a.name +
                            "' has more than 16 parameters");
    }
  }
  return {};
}

// Compiles formulas and effects against `names`, counting the slots the
// deepest scope needs.
class Compiler {
 public:
  explicit Compiler(const Names& names) : names_(names) {}

  size_t max_slots() const { return max_slots_; }
  void set_max_slots(size_t slots) { max_slots_ = slots; }

  static int Slot(Scope* scope, const std::string& name) {
    const int slot = static_cast<int>(scope->size());
    scope->emplace_back(name, slot);
    return slot;
  }

  Expected<void> Compile(const Formula& f, Scope* scope, CFormula* out) {
    out->kind = f.kind;
    if (f.kind == FormulaKind::kAtom) {
      out->predicate = IndexOf(names_.predicate_index, f.predicate);
    }
    if (auto r = ResolveTerms(f.terms, *scope, f.location, &out->terms); !r) {
      return r;
    }
    const size_t depth = scope->size();
    OpenScope(f.variables, scope, &out->slots, &out->domains);
    for (const Formula& c : f.children) {
      if (auto r = Compile(c, scope, &out->children.emplace_back()); !r) {
        return r;
      }
    }
    CloseScope(depth, scope);
    return {};
  }

  Expected<void> CompileEffect(const Effect& e, Scope* scope, CEffect* out) {
    out->kind = e.kind;
    if (e.kind == EffectKind::kAdd || e.kind == EffectKind::kDelete) {
      out->predicate = IndexOf(names_.predicate_index, e.predicate);
    }
    if (auto r = ResolveTerms(e.terms, *scope, e.location, &out->terms); !r) {
      return r;
    }
    const size_t depth = scope->size();
    OpenScope(e.variables, scope, &out->slots, &out->domains);
    if (e.kind == EffectKind::kWhen) {
      if (auto r = Compile(e.condition, scope, &out->condition); !r) return r;
    }
    for (const Effect& c : e.children) {
      if (auto r = CompileEffect(c, scope, &out->children.emplace_back()); !r) {
        return r;
      }
    }
    CloseScope(depth, scope);
    return {};
  }

 private:
  Expected<int> ResolveTerm(const Term& t, const Scope& scope,
                            const SourceLocation& location) const {
    if (t.is_variable()) {
      for (auto it = scope.rbegin(); it != scope.rend(); ++it) {
        if (it->first == t.name) return -it->second - 1;
      }
      return Unexpected(
          ErrorCode::kSemantic,
          ToString(location) + ": undeclared parameter '" + t.name + "'");
    }
    auto it = names_.object_index.find(t.name);
    if (it == names_.object_index.end()) {
      return Unexpected(
          ErrorCode::kSemantic,
          ToString(location) + ": undeclared object '" + t.name + "'");
    }
    return it->second;
  }

  Expected<void> ResolveTerms(const std::vector<Term>& terms,
                              const Scope& scope,
                              const SourceLocation& location,
                              std::vector<int>* out) const {
    for (const Term& t : terms) {
      auto r = ResolveTerm(t, scope, location);
      if (!r) return Unexpected(r.error());
      out->push_back(*r);
    }
    return {};
  }

  void OpenScope(const std::vector<TypedName>& variables, Scope* scope,
                 std::vector<int>* slots,
                 std::vector<std::vector<int>>* domains) const {
    for (const TypedName& v : variables) {
      slots->push_back(Slot(scope, v.name));
      domains->push_back(names_.ObjectsOf(v.types));
    }
  }

  void CloseScope(size_t depth, Scope* scope) {
    max_slots_ = std::max(max_slots_, scope->size());
    scope->resize(depth);
  }

  const Names& names_;
  size_t max_slots_ = 0;
};

Expected<void> CompileSchema(const Action& action, const Names& names,
                             CompiledSchema* out) {
  Compiler compiler(names);
  Scope scope;
  for (const TypedName& p : action.parameters) {
    Compiler::Slot(&scope, p.name);
    out->domains.push_back(names.ObjectsOf(p.types));
    if (out->domains.back().empty()) out->empty = true;
  }
  compiler.set_max_slots(scope.size());
  if (auto r = compiler.Compile(action.precondition, &scope, &out->pre); !r) {
    return r;
  }
  if (auto r = compiler.CompileEffect(action.effect, &scope, &out->eff); !r) {
    return r;
  }
  out->slots = compiler.max_slots() + 1;
  return {};
}

}  // namespace

std::vector<int> Names::ObjectsOf(const std::vector<std::string>& types) const {
  std::vector<int> out;
  for (const std::string& t : types) {
    auto it = type_objects.find(t);
    if (it != type_objects.end()) {
      out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
  if (types.size() > 1) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  return out;
}

Expected<NormalTask> Normalise(const Domain& domain, const Problem& problem) {
  NormalTask task;
  Names& names = task.names;
  NumberObjects(domain, problem, &names);
  NumberPredicates(domain, &names);
  if (auto r = CheckKeyBounds(domain, problem, names); !r) {
    return Unexpected(r.error());
  }
  task.init.reserve(problem.init.size());
  for (const GroundAtom& atom : problem.init) {
    std::vector<int> args;
    for (const std::string& a : atom.args) {
      args.push_back(IndexOf(names.object_index, a));
    }
    task.init.emplace_back(IndexOf(names.predicate_index, atom.predicate),
                           std::move(args));
  }
  task.schemas.resize(domain.actions.size());
  for (size_t s = 0; s < domain.actions.size(); ++s) {
    if (auto r = CompileSchema(domain.actions[s], names, &task.schemas[s]);
        !r) {
      return Unexpected(r.error());
    }
  }
  Compiler compiler(names);
  Scope scope;
  if (auto r = compiler.Compile(problem.goal, &scope, &task.goal); !r) {
    return Unexpected(r.error());
  }
  task.goal_slots = compiler.max_slots() + 1;
  return task;
}

}  // namespace nmr_deliberation::planning::grounding

// The plan validator: a direct interpreter of the lifted PDDL semantics.
#include "nmr_deliberation/planning/validator.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace nmr_deliberation::planning {

namespace {

std::string Lower(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

std::vector<std::string> Words(std::string_view s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(Lower(std::string(s.substr(i, j - i))));
    i = j;
  }
  return out;
}

using Env = std::vector<std::pair<std::string, std::string>>;

class Interpreter {
 public:
  Interpreter(const Domain& domain, const Problem& problem,
              const ValidationLimits& limits)
      : domain_(domain) {
    if (limits.time_limit_seconds > 0) {
      deadline_ = Clock::now() +
                  std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(limits.time_limit_seconds));
      time_limit_seconds_ = limits.time_limit_seconds;
    }
    max_effect_atoms_ = limits.max_effect_atoms;
    std::unordered_map<std::string, std::vector<std::string>> parents;
    for (const TypeDecl& t : domain.types) parents[t.name] = t.parents;
    for (const TypedName& o : AllObjects(domain, problem)) {
      objects_.push_back(o.name);
      std::set<std::string>& types = types_[o.name];
      types.insert("object");
      std::vector<std::string> todo = o.types;
      while (!todo.empty()) {
        const std::string t = todo.back();
        todo.pop_back();
        if (!types.insert(t).second) continue;
        auto it = parents.find(t);
        if (it != parents.end()) {
          todo.insert(todo.end(), it->second.begin(), it->second.end());
        }
      }
    }
    for (const GroundAtom& a : problem.init)
      state_.insert(AtomKey(a.predicate, a.args));
  }

  bool HasType(const std::string& object,
               const std::vector<std::string>& types) const {
    auto it = types_.find(object);
    if (it == types_.end()) return false;
    for (const std::string& t : types) {
      if (it->second.count(t) > 0) return true;
    }
    return false;
  }
  bool IsObject(const std::string& name) const {
    return types_.count(name) > 0;
  }

  static std::string AtomKey(const std::string& predicate,
                             const std::vector<std::string>& args) {
    std::string key = "(" + predicate;
    for (const std::string& a : args) key += " " + a;
    return key + ")";
  }

  std::string Resolve(const Term& t, const Env& env) const {
    if (!t.is_variable()) return t.name;
    for (auto it = env.rbegin(); it != env.rend(); ++it) {
      if (it->first == t.name) return it->second;
    }
    return t.name;  // the parser rejects unbound variables
  }

  std::vector<std::string> Args(const std::vector<Term>& terms,
                                const Env& env) const {
    std::vector<std::string> out;
    out.reserve(terms.size());
    for (const Term& t : terms) out.push_back(Resolve(t, env));
    return out;
  }

  // Calls visit(env) for every binding of `vars`; stops when it returns
  // false, and returns false then. Stops too when the time limit passed
  // (stopped_ then; whatever was evaluated is meaningless).
  template <typename Visit>
  bool ForEachBinding(const std::vector<TypedName>& vars, size_t i, Env* env,
                      const Visit& visit) const {
    if (i == vars.size()) return visit(*env);
    for (const std::string& o : objects_) {
      if (Stopped()) return false;
      if (!HasType(o, vars[i].types)) continue;
      env->emplace_back(vars[i].name, o);
      const bool go_on = ForEachBinding(vars, i + 1, env, visit);
      env->pop_back();
      if (!go_on) return false;
    }
    return true;
  }

  bool Eval(const Formula& f, Env* env) const {
    switch (f.kind) {
      case FormulaKind::kTrue:
        return true;
      case FormulaKind::kAtom:
        return state_.count(AtomKey(f.predicate, Args(f.terms, *env))) > 0;
      case FormulaKind::kEquals:
        return Resolve(f.terms[0], *env) == Resolve(f.terms[1], *env);
      case FormulaKind::kNot:
        return !Eval(f.children[0], env);
      case FormulaKind::kAnd:
        for (const Formula& c : f.children) {
          if (!Eval(c, env)) return false;
        }
        return true;
      case FormulaKind::kOr:
        for (const Formula& c : f.children) {
          if (Eval(c, env)) return true;
        }
        return false;
      case FormulaKind::kImply:
        return !Eval(f.children[0], env) || Eval(f.children[1], env);
      case FormulaKind::kExists: {
        bool found = false;
        ForEachBinding(f.variables, 0, env, [&](Env& e) {
          found = Eval(f.children[0], &e);
          return !found;
        });
        return found;
      }
      case FormulaKind::kForall: {
        bool all = true;
        ForEachBinding(f.variables, 0, env, [&](Env& e) {
          all = Eval(f.children[0], &e);
          return all;
        });
        return all;
      }
    }
    return false;
  }

  // The formula with its free variables replaced, as PDDL text.
  std::string Ground(const Formula& f, const Env& env) const {
    Formula g = f;
    Substitute(&g, env);
    return ToPddl(g);
  }

  void Substitute(Formula* f, const Env& env) const {
    Env inner = env;
    for (const TypedName& v : f->variables) inner.emplace_back(v.name, v.name);
    for (Term& t : f->terms) t.name = Resolve(t, inner);
    for (Formula& c : f->children) Substitute(&c, inner);
  }

  // A false part of a false formula, for the message.
  std::string Explain(const Formula& f, Env* env) const {
    if (f.kind == FormulaKind::kAnd) {
      for (const Formula& c : f.children) {
        if (!Eval(c, env)) return Explain(c, env);
      }
    }
    if (f.kind == FormulaKind::kForall) {
      std::string why;
      ForEachBinding(f.variables, 0, env, [&](Env& e) {
        if (Eval(f.children[0], &e)) return true;
        why = Explain(f.children[0], &e);
        return false;
      });
      if (!why.empty()) return why;
    }
    return Ground(f, *env);
  }

  void CollectEffects(const Effect& e, Env* env, std::vector<std::string>* adds,
                      std::vector<std::string>* dels) const {
    switch (e.kind) {
      case EffectKind::kAnd:
        for (const Effect& c : e.children) CollectEffects(c, env, adds, dels);
        return;
      case EffectKind::kAdd:
        adds->push_back(AtomKey(e.predicate, Args(e.terms, *env)));
        return;
      case EffectKind::kDelete:
        dels->push_back(AtomKey(e.predicate, Args(e.terms, *env)));
        return;
      case EffectKind::kForall:
        ForEachBinding(e.variables, 0, env, [&](Env& inner) {
          CollectEffects(e.children[0], &inner, adds, dels);
          if (adds->size() + dels->size() <= max_effect_atoms_) return true;
          too_many_effects_ = true;
          return false;
        });
        return;
      case EffectKind::kWhen:
        if (Eval(e.condition, env)) {
          CollectEffects(e.children[0], env, adds, dels);
        }
        return;
    }
  }

  PlanCheck Run(const Problem& problem, const std::vector<PlanAction>& plan) {
    PlanCheck check = Check(problem, plan);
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

  // True once the deadline passed; the clock is read every 1024 calls.
  bool Stopped() const {
    if (stopped_) return true;
    if (time_limit_seconds_ <= 0 || ++calls_ % 1024 != 0) return false;
    stopped_ = Clock::now() >= deadline_;
    return stopped_;
  }

  PlanCheck Check(const Problem& problem, const std::vector<PlanAction>& plan) {
    PlanCheck check;
    for (size_t i = 0; i < plan.size(); ++i) {
      const PlanAction& step = plan[i];
      std::string text = "(" + step.name;
      for (const std::string& a : step.args) text += " " + a;
      text += ")";
      const std::string where =
          "step " + std::to_string(i) + " " + text +
          (step.line > 0 ? " (line " + std::to_string(step.line) + ")" : "");
      check.failed_step = static_cast<int>(i);
      const Action* action = domain_.FindAction(step.name);
      if (action == nullptr) {
        check.message = where + ": no action '" + step.name + "' in the domain";
        return check;
      }
      if (action->parameters.size() != step.args.size()) {
        check.message = where + ": action '" + step.name + "' takes " +
                        std::to_string(action->parameters.size()) +
                        " argument(s), found " +
                        std::to_string(step.args.size());
        return check;
      }
      Env env;
      for (size_t k = 0; k < step.args.size(); ++k) {
        const TypedName& p = action->parameters[k];
        if (!IsObject(step.args[k])) {
          check.message = where + ": no object '" + step.args[k] + "'";
          return check;
        }
        if (!HasType(step.args[k], p.types)) {
          check.message = where + ": object '" + step.args[k] +
                          "' is not of the type of parameter " + p.name;
          return check;
        }
        env.emplace_back(p.name, step.args[k]);
      }
      const bool holds = Eval(action->precondition, &env);
      if (stopped_) return check;
      if (!holds) {
        check.message = where + ": precondition not satisfied: " +
                        Explain(action->precondition, &env);
        return check;
      }
      std::vector<std::string> adds, dels;
      CollectEffects(action->effect, &env, &adds, &dels);
      if (stopped_) return check;
      if (too_many_effects_) {
        check.message = where + ": effects of more than " +
                        std::to_string(max_effect_atoms_) + " atoms";
        return check;
      }
      for (const std::string& d : dels) state_.erase(d);
      for (const std::string& a : adds) state_.insert(a);
    }
    Env env;
    check.failed_step = static_cast<int>(plan.size());
    const bool goal = Eval(problem.goal, &env);
    if (stopped_) return check;
    if (!goal) {
      check.message =
          "after the last step (" + std::to_string(plan.size()) +
          " steps): goal not satisfied: " + Explain(problem.goal, &env);
      return check;
    }
    check.valid = true;
    check.failed_step = -1;
    return check;
  }

  const Domain& domain_;
  Clock::time_point deadline_;
  double time_limit_seconds_ = 0;
  mutable long long calls_ = 0;
  mutable bool stopped_ = false;
  size_t max_effect_atoms_ = 0;
  mutable bool too_many_effects_ = false;
  std::vector<std::string> objects_;
  std::unordered_map<std::string, std::set<std::string>> types_;
  std::unordered_set<std::string> state_;
};

}  // namespace

namespace {

std::string_view TrimSpace(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
    s.remove_suffix(1);
  }
  return s;
}

// After "step" (any case) and spaces, or at the start: "N:" with N decimal;
// what follows in *rest; false if the line is not numbered.
bool StripNumber(std::string_view line, bool allow_step,
                 std::string_view* rest) {
  if (allow_step && line.size() >= 4 &&
      Lower(std::string(line.substr(0, 4))) == "step") {
    line = TrimSpace(line.substr(4));
  }
  size_t k = 0;
  while (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) {
    ++k;
  }
  if (k == 0 || k >= line.size() || line[k] != ':') return false;
  *rest = line.substr(k + 1);
  return true;
}

// A line only FF's output has: "ff: ..." or "step    0: ...".
bool IsFfLine(std::string_view line) {
  line = TrimSpace(line);
  if (line.substr(0, 3) == "ff:") return true;
  std::string_view rest;
  return line.size() >= 4 && Lower(std::string(line.substr(0, 4))) == "step" &&
         StripNumber(line, true, &rest);
}

}  // namespace

Expected<std::vector<PlanAction>> ParsePlan(std::string_view text,
                                            const std::string& file) {
  // FF's output is recognised by its "ff: ..." or "step    0: ..." lines;
  // there, the numbered lines are the steps and every other line is FF's
  // talk. Anywhere else, each line that is not blank or a comment must be one
  // step "(ACTION ARG ...)", optionally numbered "N: (...)".
  bool ff_output = false;
  for (size_t pos = 0; pos < text.size() && !ff_output;) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ff_output = IsFfLine(text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::vector<PlanAction> plan;
  int line_number = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    if (const size_t c = line.find(';'); c != std::string_view::npos) {
      line = line.substr(0, c);
    }
    line = TrimSpace(line);
    if (line.empty()) continue;
    std::string_view body;
    if (ff_output) {
      // FF: "step    0: A B", "        1: A B"
      if (!StripNumber(line, true, &body)) continue;
      body = TrimSpace(body);
    } else {
      if (line[0] != '(' && !StripNumber(line, false, &body)) {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected a plan step '(ACTION ARG ...)', "
                              "found '" +
                              std::string(line) + "'");
      }
      if (line[0] == '(') body = line;
      body = TrimSpace(body);
      if (body.empty() || body[0] != '(') {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected a plan step '(ACTION ARG ...)' "
                              "after the step number");
      }
    }
    if (!body.empty() && body[0] == '(') {
      const size_t close = body.find(')');
      if (body.find('(', 1) < close) {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected names in the plan step, "
                              "found '('");
      }
      if (close == std::string_view::npos) {
        return Unexpected(ErrorCode::kSyntax,
                          where + "expected ')' closing the plan step");
      }
      const std::string_view after = TrimSpace(body.substr(close + 1));
      if (!after.empty()) {
        return Unexpected(ErrorCode::kSyntax,
                          where + "expected one plan step a line, found '" +
                              std::string(after) + "' after it");
      }
      body = body.substr(1, close - 1);
    }
    std::vector<std::string> words = Words(body);
    if (words.empty()) {
      return Unexpected(ErrorCode::kSyntax,
                        where + "expected an action name in the plan step");
    }
    PlanAction step;
    step.name = words[0];
    step.args.assign(words.begin() + 1, words.end());
    step.line = line_number;
    plan.push_back(std::move(step));
  }
  return plan;
}

PlanCheck ValidatePlan(const Domain& domain, const Problem& problem,
                       const std::vector<PlanAction>& plan,
                       const ValidationLimits& limits) {
  Interpreter interpreter(domain, problem, limits);
  return interpreter.Run(problem, plan);
}

}  // namespace nmr_deliberation::planning

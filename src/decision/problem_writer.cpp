#include "nmr_deliberation/decision/problem_writer.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <utility>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::decision {
namespace {

constexpr const char* kProblemName = "nmr_cycle";

// `atom` as a ground atom when it is a predicate of `domain` applied to
// known names (the names as given); the reason it is not otherwise.
Expected<planning::GroundAtom> ToGroundAtom(
    const Term& atom, const DomainSignature& domain,
    const std::set<std::string>& names) {
  if (atom.kind == Term::Kind::kNumber) {
    return Unexpected(ErrorCode::kSemantic, "a number is not an atom");
  }
  const auto predicate = domain.predicates.find(atom.name);
  if (predicate == domain.predicates.end()) {
    return Unexpected(
        ErrorCode::kSemantic,
        "'" + atom.name + "' is not a predicate of domain " + domain.name);
  }
  if (predicate->second != atom.arity()) {
    return Unexpected(ErrorCode::kSemantic,
                      "'" + atom.name + "' has arity " +
                          std::to_string(predicate->second) + " in domain " +
                          domain.name + ", not " +
                          std::to_string(atom.arity()));
  }
  planning::GroundAtom out{atom.name, {}, {}};
  for (const Term& arg : atom.args) {
    if (!arg.is_atom() || names.count(arg.name) == 0) {
      return Unexpected(ErrorCode::kSemantic,
                        "'" + ToString(arg) +
                            "' is not an object of the mission or a "
                            "constant of the domain");
    }
    out.args.push_back(arg.name);
  }
  return out;
}

// False when `literal` is certainly no atom of `domain`: its text starts
// with an unquoted name (a lower-case letter, then letters, digits and '_',
// as ParseLiteral reads it) that is no predicate of the domain. Most literals
// of a state are not (was/2, goals' reasons, negations of other literals);
// this spares parsing them.
bool MayBeDomainAtom(const std::string& literal,
                     const DomainSignature& domain) {
  if (literal.empty() || literal[0] < 'a' || literal[0] > 'z') return true;
  size_t end = 1;
  while (end < literal.size() &&
         (std::isalnum(static_cast<unsigned char>(literal[end])) != 0 ||
          literal[end] == '_')) {
    ++end;
  }
  return domain.predicates.count(literal.substr(0, end)) > 0;
}

// "(pred a b)".
std::string PddlText(const planning::GroundAtom& atom) {
  std::string out = "(" + atom.predicate;
  for (const std::string& arg : atom.args) out += " " + arg;
  return out + ")";
}

// A name as the PDDL reader folds it (PDDL is case-insensitive).
std::string PddlName(std::string name) {
  for (char& c : name) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return name;
}

// `atom` as the PDDL reader reads its text.
planning::GroundAtom Folded(const planning::GroundAtom& atom) {
  planning::GroundAtom folded{PddlName(atom.predicate), {}, {}};
  for (const std::string& arg : atom.args) {
    folded.args.push_back(PddlName(arg));
  }
  return folded;
}

}  // namespace

DomainSignature SignatureOf(const planning::Domain& domain) {
  DomainSignature signature;
  signature.name = domain.name;
  for (const auto& predicate : domain.predicates) {
    signature.predicates[predicate.name] = predicate.parameters.size();
  }
  for (const auto& constant : domain.constants) {
    signature.constants.insert(constant.name);
  }
  for (const auto& type : domain.types) {
    if (type.name == "waypoint") signature.object_type = "waypoint";
  }
  return signature;
}

ProblemWriter::ProblemWriter(planning::Domain domain,
                             std::vector<std::string> objects)
    : validator_(std::make_shared<const planning::Domain>(std::move(domain))),
      domain_(SignatureOf(validator_.domain())),
      objects_(std::move(objects)) {
  names_.insert(objects_.begin(), objects_.end());
  names_.insert(domain_.constants.begin(), domain_.constants.end());
}

Expected<ProblemWriter> ProblemWriter::FromDomainFile(
    const std::string& domain_file, std::vector<std::string> objects) {
  auto domain = planning::ParseDomainFile(domain_file);
  if (!domain.ok()) return Unexpected(domain.error());
  return ProblemWriter(std::move(domain).value(), std::move(objects));
}

Expected<CycleProblem> ProblemWriter::Build(
    const std::vector<std::string>& state,
    const std::vector<std::string>& goals) const {
  CycleProblem problem;
  planning::Problem& model = problem.model;
  model.name = kProblemName;
  model.domain_name = domain_.name;
  model.file = "the cycle's problem";
  std::string& text = problem.pddl;
  text = "(define (problem " + std::string(kProblemName) + ")\n";
  text += "  (:domain " + domain_.name + ")\n";
  text += "  (:objects";
  const std::string type =
      domain_.object_type.empty() ? "object" : domain_.object_type;
  for (const auto& object : objects_) {
    // A domain constant of the same name is declared by the domain already.
    if (domain_.constants.count(object) != 0) continue;
    text += " " + object;
    model.objects.push_back(planning::TypedName{PddlName(object), {type}, {}});
  }
  if (!domain_.object_type.empty()) text += " - " + domain_.object_type;
  text += ")\n  (:init";
  std::vector<planning::GroundAtom> init;
  for (const auto& literal_text : state) {
    if (!MayBeDomainAtom(literal_text, domain_)) continue;
    auto literal = ParseLiteral(literal_text);
    if (!literal.ok() || literal->negated) continue;
    auto atom = ToGroundAtom(literal->atom, domain_, names_);
    if (!atom.ok()) continue;
    const bool seen = std::any_of(
        init.begin(), init.end(), [&](const planning::GroundAtom& a) {
          return a.predicate == atom->predicate && a.args == atom->args;
        });
    if (!seen) init.push_back(std::move(atom).value());
  }
  for (const auto& atom : init) {
    text += "\n    " + PddlText(atom);
    model.init.push_back(Folded(atom));
  }
  text += ")\n  (:goal (and";
  model.goal.kind = planning::FormulaKind::kAnd;
  for (const auto& goal_text : goals) {
    auto literal = ParseLiteral(goal_text);
    if (!literal.ok()) {
      return Unexpected(ErrorCode::kSemantic,
                        "goal " + goal_text + ": " + literal.error().message);
    }
    auto atom = ToGroundAtom(literal->atom, domain_, names_);
    if (!atom.ok()) {
      return Unexpected(ErrorCode::kSemantic,
                        "goal " + goal_text + ": " + atom.error().message);
    }
    const std::string atom_text = PddlText(*atom);
    text +=
        "\n    " + (literal->negated ? "(not " + atom_text + ")" : atom_text);
    const planning::GroundAtom folded = Folded(*atom);
    planning::Formula goal;
    goal.kind = planning::FormulaKind::kAtom;
    goal.predicate = folded.predicate;
    for (const std::string& arg : folded.args) {
      goal.terms.push_back(planning::Term{arg});
    }
    if (literal->negated) {
      planning::Formula negation;
      negation.kind = planning::FormulaKind::kNot;
      negation.children.push_back(std::move(goal));
      goal = std::move(negation);
    }
    model.goal.children.push_back(std::move(goal));
  }
  text += ")))\n";
  return problem;
}

Expected<std::string> ProblemWriter::Write(
    const std::vector<std::string>& state,
    const std::vector<std::string>& goals) const {
  auto problem = Build(state, goals);
  if (!problem.ok()) return Unexpected(problem.error());
  return std::move(problem->pddl);
}

Expected<void> ProblemWriter::CheckPlan(const planning::Problem& problem,
                                        const planning::Plan& plan) const {
  const planning::PlanCheck check = validator_.Check(problem, plan.steps);
  if (!check.valid) return Unexpected(ErrorCode::kSemantic, check.message);
  return {};
}

}  // namespace nmr_deliberation::decision

#include "nmr_deliberation/decision/problem_writer.h"

#include <algorithm>
#include <utility>

#include "nmr_deliberation/decision/term.h"
#include "nmr_deliberation/planning/validator.h"

namespace nmr_deliberation::decision {
namespace {

constexpr const char* kProblemName = "nmr_cycle";

// "(pred a b)" when `atom` is a predicate of `domain` applied to known
// names; the reason it is not otherwise.
Expected<std::string> ToPddlAtom(const Term& atom,
                                 const DomainSignature& domain,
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
  std::string out = "(" + atom.name;
  for (const Term& arg : atom.args) {
    if (!arg.is_atom() || names.count(arg.name) == 0) {
      return Unexpected(ErrorCode::kSemantic,
                        "'" + ToString(arg) +
                            "' is not an object of the mission or a "
                            "constant of the domain");
    }
    out += " " + arg.name;
  }
  return out + ")";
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
    : model_(std::make_shared<const planning::Domain>(std::move(domain))),
      domain_(SignatureOf(*model_)),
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

Expected<std::string> ProblemWriter::Write(
    const std::vector<std::string>& state,
    const std::vector<std::string>& goals) const {
  std::string text = "(define (problem " + std::string(kProblemName) + ")\n";
  text += "  (:domain " + domain_.name + ")\n";
  text += "  (:objects";
  for (const auto& object : objects_) {
    // A domain constant of the same name is declared by the domain already.
    if (domain_.constants.count(object) == 0) text += " " + object;
  }
  if (!domain_.object_type.empty()) text += " - " + domain_.object_type;
  text += ")\n  (:init";
  std::vector<std::string> init;
  for (const auto& literal_text : state) {
    auto literal = ParseLiteral(literal_text);
    if (!literal.ok() || literal->negated) continue;
    auto atom = ToPddlAtom(literal->atom, domain_, names_);
    if (!atom.ok()) continue;
    if (std::find(init.begin(), init.end(), *atom) != init.end()) continue;
    init.push_back(*atom);
  }
  for (const auto& atom : init) text += "\n    " + atom;
  text += ")\n  (:goal (and";
  for (const auto& goal_text : goals) {
    auto literal = ParseLiteral(goal_text);
    if (!literal.ok()) {
      return Unexpected(ErrorCode::kSemantic,
                        "goal " + goal_text + ": " + literal.error().message);
    }
    auto atom = ToPddlAtom(literal->atom, domain_, names_);
    if (!atom.ok()) {
      return Unexpected(ErrorCode::kSemantic,
                        "goal " + goal_text + ": " + atom.error().message);
    }
    text += "\n    " + (literal->negated ? "(not " + *atom + ")" : *atom);
  }
  text += ")))\n";
  return text;
}

Expected<void> ProblemWriter::CheckPlan(const std::string& problem_pddl,
                                        const planning::Plan& plan) const {
  auto problem =
      planning::ParseProblem(problem_pddl, "the cycle's problem", *model_);
  if (!problem.ok()) return Unexpected(problem.error());
  const planning::PlanCheck check =
      planning::ValidatePlan(*model_, *problem, plan.steps);
  if (!check.valid) return Unexpected(ErrorCode::kSemantic, check.message);
  return {};
}

}  // namespace nmr_deliberation::decision

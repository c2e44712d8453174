#include "vocabulary.h"

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::tools {
namespace {

// name(a1,...,an) of arguments already written as Prolog terms (atoms by
// FormatAtom, integers by std::to_string).
std::string Term(const std::string& name,
                 const std::vector<std::string>& args) {
  std::string text = decision::FormatAtom(name) + "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    text += (i == 0 ? "" : ",") + args[i];
  }
  return text + ")";
}

std::string Atom(const std::string& name) { return decision::FormatAtom(name); }

}  // namespace

std::vector<std::string> ContractVocabulary(
    const contract::Contract& contract) {
  std::vector<std::string> terms = {"contract"};
  for (const contract::LiteralForm& form : contract.literals) {
    const bool read = form.producer == contract::Producer::kCycleReads;
    terms.push_back(Term(read ? "output" : "produced",
                         {Atom(form.name), std::to_string(form.arity())}));
  }
  for (const contract::Resource& resource : contract.resources) {
    terms.push_back(Term("resource", {Atom(resource.name),
                                      resource.waypoints ? "true" : "false"}));
    for (const std::string& state : resource.states) {
      terms.push_back(Term("state", {Atom(resource.name), Atom(state)}));
    }
  }
  for (const contract::Datum& datum : contract.data) {
    terms.push_back(
        Term("datum", {Atom(datum.name), std::to_string(datum.size())}));
  }
  for (const contract::Skill& skill : contract.skills) {
    terms.push_back(Term(
        "skill", {Atom(skill.name), std::to_string(skill.parameters.size())}));
  }
  for (const std::string& status : contract.skill_statuses) {
    terms.push_back(Term("status", {Atom(status)}));
  }
  for (const std::string& cause : contract.decision_failure_causes) {
    terms.push_back(Term("cause", {Atom(cause)}));
  }
  return terms;
}

std::vector<std::string> DomainVocabulary(const planning::Domain& domain) {
  std::vector<std::string> terms = {"domain"};
  for (const planning::Predicate& predicate : domain.predicates) {
    terms.push_back(Term(
        "domain_predicate",
        {Atom(predicate.name), std::to_string(predicate.parameters.size())}));
  }
  return terms;
}

}  // namespace nmr_deliberation::tools

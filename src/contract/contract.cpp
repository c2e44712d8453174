#include "nmr_deliberation/contract/contract.h"

#include <algorithm>
#include <cstdlib>

#include "yaml_fields.h"

namespace nmr_deliberation::contract {
namespace {

using yaml_fields::CheckKeys;
using yaml_fields::FieldError;
using yaml_fields::IsAtom;
using yaml_fields::ReadNumber;
using yaml_fields::ReadString;
using yaml_fields::RequiredString;

int LineOf(const YAML::Node& node) {
  return node.IsDefined() && !node.Mark().is_null() ? node.Mark().line + 1 : 0;
}

// A list of distinct atoms under `field` (an empty list is allowed only
// when `allow_empty`).
Expected<std::vector<std::string>> ReadAtomList(const std::string& source,
                                                const YAML::Node& node,
                                                const std::string& field,
                                                bool allow_empty) {
  if (!node.IsDefined() || node.IsNull()) {
    return FieldError(source, node, field, "missing list");
  }
  if (!node.IsSequence()) {
    return FieldError(source, node, field, "expected a list of atoms");
  }
  std::vector<std::string> atoms;
  for (const auto& item : node) {
    auto text = ReadString(source, item, field);
    if (!text) return Unexpected(text.error());
    if (!IsAtom(*text)) {
      return FieldError(source, item, field,
                        "'" + *text + "' is not a lower-case atom");
    }
    if (std::find(atoms.begin(), atoms.end(), *text) != atoms.end()) {
      return FieldError(source, item, field, "'" + *text + "' is listed twice");
    }
    atoms.push_back(*text);
  }
  if (atoms.empty() && !allow_empty) {
    return FieldError(source, node, field, "expected at least one atom");
  }
  return atoms;
}

// An entry of a mapping keyed by atoms: its key an atom, its value a mapping.
Expected<void> CheckEntry(const std::string& source, const YAML::Node& key,
                          const YAML::Node& value, const std::string& field) {
  if (!IsAtom(key.Scalar())) {
    return FieldError(source, key, field,
                      "'" + key.Scalar() + "' is not a lower-case atom");
  }
  if (!value.IsMap()) {
    return FieldError(source, value, field + "." + key.Scalar(),
                      "expected a mapping");
  }
  return {};
}

Expected<std::vector<Resource>> ReadResources(const std::string& source,
                                              const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsMap() || node.size() == 0) {
    return FieldError(source, node, "resources",
                      "expected a mapping of resource names");
  }
  std::vector<Resource> resources;
  for (const auto& entry : node) {
    const std::string field = "resources." + entry.first.Scalar();
    if (auto ok = CheckEntry(source, entry.first, entry.second, "resources");
        !ok) {
      return Unexpected(ok.error());
    }
    if (auto ok = CheckKeys(source, entry.second, field,
                            {"states", "waypoints", "meaning"});
        !ok) {
      return Unexpected(ok.error());
    }
    Resource resource;
    resource.name = entry.first.Scalar();
    resource.line = LineOf(entry.first);
    const YAML::Node waypoints = entry.second["waypoints"];
    if (waypoints.IsDefined()) {
      if (!waypoints.IsScalar() ||
          (waypoints.Scalar() != "true" && waypoints.Scalar() != "false")) {
        return FieldError(source, waypoints, field + ".waypoints",
                          "expected true or false");
      }
      resource.waypoints = waypoints.Scalar() == "true";
    }
    auto states = ReadAtomList(source, entry.second["states"],
                               field + ".states", resource.waypoints);
    if (!states) return Unexpected(states.error());
    resource.states = std::move(*states);
    auto meaning =
        RequiredString(source, entry.second, "meaning", field + ".meaning");
    if (!meaning) return Unexpected(meaning.error());
    resource.meaning = std::move(*meaning);
    resources.push_back(std::move(resource));
  }
  return resources;
}

Expected<std::vector<Datum>> ReadData(const std::string& source,
                                      const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsMap() || node.size() == 0) {
    return FieldError(source, node, "data", "expected a mapping of data names");
  }
  std::vector<Datum> data;
  for (const auto& entry : node) {
    const std::string field = "data." + entry.first.Scalar();
    if (auto ok = CheckEntry(source, entry.first, entry.second, "data"); !ok) {
      return Unexpected(ok.error());
    }
    if (auto ok = CheckKeys(source, entry.second, field,
                            {"components", "unit", "min", "max", "meaning"});
        !ok) {
      return Unexpected(ok.error());
    }
    Datum datum;
    datum.name = entry.first.Scalar();
    datum.line = LineOf(entry.first);
    if (entry.second["components"].IsDefined()) {
      auto components = ReadAtomList(source, entry.second["components"],
                                     field + ".components", false);
      if (!components) return Unexpected(components.error());
      if (components->size() == 1) {
        return FieldError(source, entry.second["components"],
                          field + ".components",
                          "a datum of one number has no components");
      }
      datum.components = std::move(*components);
    }
    auto unit = RequiredString(source, entry.second, "unit", field + ".unit");
    if (!unit) return Unexpected(unit.error());
    datum.unit = std::move(*unit);
    for (const char* bound : {"min", "max"}) {
      const YAML::Node value = entry.second[bound];
      if (!value.IsDefined()) continue;
      auto number = ReadNumber(source, value, field + "." + bound);
      if (!number) return Unexpected(number.error());
      (std::string(bound) == "min" ? datum.min : datum.max) = *number;
    }
    if (datum.min && datum.max && *datum.min > *datum.max) {
      return FieldError(source, entry.second["max"], field + ".max",
                        "is below min");
    }
    auto meaning =
        RequiredString(source, entry.second, "meaning", field + ".meaning");
    if (!meaning) return Unexpected(meaning.error());
    datum.meaning = std::move(*meaning);
    data.push_back(std::move(datum));
  }
  return data;
}

Expected<std::vector<Skill>> ReadSkills(const std::string& source,
                                        const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsMap() || node.size() == 0) {
    return FieldError(source, node, "skills",
                      "expected a mapping of skill names");
  }
  std::vector<Skill> skills;
  for (const auto& entry : node) {
    const std::string field = "skills." + entry.first.Scalar();
    if (auto ok = CheckEntry(source, entry.first, entry.second, "skills");
        !ok) {
      return Unexpected(ok.error());
    }
    if (auto ok =
            CheckKeys(source, entry.second, field, {"parameters", "meaning"});
        !ok) {
      return Unexpected(ok.error());
    }
    Skill skill;
    skill.name = entry.first.Scalar();
    skill.line = LineOf(entry.first);
    auto parameters = ReadAtomList(source, entry.second["parameters"],
                                   field + ".parameters", true);
    if (!parameters) return Unexpected(parameters.error());
    skill.parameters = std::move(*parameters);
    auto meaning =
        RequiredString(source, entry.second, "meaning", field + ".meaning");
    if (!meaning) return Unexpected(meaning.error());
    skill.meaning = std::move(*meaning);
    skills.push_back(std::move(skill));
  }
  return skills;
}

std::optional<Producer> ProducerFromName(std::string_view name) {
  for (Producer producer : {Producer::kObservation, Producer::kMission,
                            Producer::kCycleAdds, Producer::kCycleReads}) {
    if (ProducerName(producer) == name) return producer;
  }
  return std::nullopt;
}

std::optional<Cases> CasesFromName(std::string_view name) {
  for (Cases cases :
       {Cases::kFixed, Cases::kOnePerFirstArgument, Cases::kAtMostOne,
        Cases::kAnySubset, Cases::kOnePerRequest}) {
    if (CasesName(cases) == name) return cases;
  }
  return std::nullopt;
}

Cases DefaultCases(Producer producer) {
  switch (producer) {
    case Producer::kObservation:
      return Cases::kAnySubset;
    case Producer::kCycleAdds:
      return Cases::kOnePerRequest;
    case Producer::kMission:
    case Producer::kCycleReads:
      return Cases::kFixed;
  }
  std::abort();
}

std::optional<ArgKind> ArgKindFromName(std::string_view name) {
  for (ArgKind kind : {ArgKind::kResource, ArgKind::kState, ArgKind::kDatum,
                       ArgKind::kNumber, ArgKind::kSkill, ArgKind::kStatus,
                       ArgKind::kWaypoint, ArgKind::kCause, ArgKind::kAny}) {
    if (ArgKindName(kind) == name) return kind;
  }
  return std::nullopt;
}

// "resource(R, S)" -> ("resource", 2); "dive" -> ("dive", 0). Arguments are
// variables or atoms without nested parentheses.
std::optional<std::pair<std::string, std::size_t>> FormSignature(
    const std::string& form) {
  const std::size_t open = form.find('(');
  const std::string name = form.substr(0, open);
  if (!IsAtom(name)) return std::nullopt;
  if (open == std::string::npos) return std::make_pair(name, std::size_t{0});
  if (form.back() != ')') return std::nullopt;
  const std::string inner = form.substr(open + 1, form.size() - open - 2);
  if (inner.find_first_of("()") != std::string::npos) return std::nullopt;
  std::size_t arity = 1;
  for (char c : inner) arity += c == ',' ? 1 : 0;
  if (inner.find_first_not_of(' ') == std::string::npos) return std::nullopt;
  return std::make_pair(name, arity);
}

Expected<std::vector<LiteralForm>> ReadLiterals(const std::string& source,
                                                const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsSequence() || node.size() == 0) {
    return FieldError(source, node, "literals",
                      "expected a list of literal forms");
  }
  std::vector<LiteralForm> literals;
  for (const auto& item : node) {
    const std::string field = "literals";
    if (!item.IsMap()) {
      return FieldError(source, item, field, "expected a mapping");
    }
    if (auto ok =
            CheckKeys(source, item, field,
                      {"form", "produced_by", "args", "cases", "meaning"});
        !ok) {
      return Unexpected(ok.error());
    }
    LiteralForm literal;
    literal.line = LineOf(item);
    auto form = RequiredString(source, item, "form", field + ".form");
    if (!form) return Unexpected(form.error());
    literal.form = *form;
    const auto signature = FormSignature(*form);
    if (!signature) {
      return FieldError(source, item["form"], field + ".form",
                        "'" + *form + "' is not of the form name(Arg, ...)");
    }
    literal.name = signature->first;
    auto producer =
        RequiredString(source, item, "produced_by", field + ".produced_by");
    if (!producer) return Unexpected(producer.error());
    const auto kind = ProducerFromName(*producer);
    if (!kind) {
      return FieldError(source, item["produced_by"], field + ".produced_by",
                        "'" + *producer +
                            "' is not one of observation, mission, "
                            "cycle_adds, cycle_reads");
    }
    literal.producer = *kind;
    literal.cases = DefaultCases(*kind);
    if (item["cases"].IsDefined()) {
      auto cases = ReadString(source, item["cases"], field + ".cases");
      if (!cases) return Unexpected(cases.error());
      const auto value = CasesFromName(*cases);
      if (!value) {
        return FieldError(source, item["cases"], field + ".cases",
                          "'" + *cases +
                              "' is not one of fixed, one_per_first_argument, "
                              "at_most_one, any_subset, one_per_request");
      }
      literal.cases = *value;
    }
    const YAML::Node args = item["args"];
    if (!args.IsDefined() || !args.IsSequence()) {
      return FieldError(source, args.IsDefined() ? args : item, field + ".args",
                        "expected a list of argument kinds");
    }
    for (const auto& arg : args) {
      auto text = ReadString(source, arg, field + ".args");
      if (!text) return Unexpected(text.error());
      const auto arg_kind = ArgKindFromName(*text);
      if (!arg_kind) {
        return FieldError(source, arg, field + ".args",
                          "'" + *text +
                              "' is not an argument kind (resource, state, "
                              "datum, number, skill, status, waypoint, "
                              "cause, any)");
      }
      if (*arg_kind == ArgKind::kState &&
          (literal.args.empty() || literal.args.back() != ArgKind::kResource)) {
        return FieldError(source, arg, field + ".args",
                          "state must follow a resource argument");
      }
      literal.args.push_back(*arg_kind);
    }
    if (literal.args.size() != signature->second) {
      return FieldError(
          source, args, field + ".args",
          std::to_string(literal.args.size()) + " kinds for the " +
              std::to_string(signature->second) + " arguments of " + *form);
    }
    for (const LiteralForm& other : literals) {
      if (other.name == literal.name && other.arity() == literal.arity()) {
        return FieldError(source, item["form"], field + ".form",
                          literal.name + "/" + std::to_string(literal.arity()) +
                              " is listed twice (first at line " +
                              std::to_string(other.line) + ")");
      }
    }
    auto meaning = RequiredString(source, item, "meaning", field + ".meaning");
    if (!meaning) return Unexpected(meaning.error());
    literal.meaning = std::move(*meaning);
    literals.push_back(std::move(literal));
  }
  return literals;
}

template <typename T>
const T* FindByName(const std::vector<T>& items, std::string_view name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

Expected<Contract> FromDocument(const YAML::Node& document,
                                const std::string& source) {
  const YAML::Node* root = &document;
  if (auto ok =
          CheckKeys(source, *root, "",
                    {"name", "resources", "data", "skills", "skill_statuses",
                     "decision_failure_causes", "literals"});
      !ok) {
    return Unexpected(ok.error());
  }
  Contract contract;
  contract.source = source;
  auto name = RequiredString(source, *root, "name", "name");
  if (!name) return Unexpected(name.error());
  if (!IsAtom(*name)) {
    return FieldError(source, (*root)["name"], "name",
                      "'" + *name + "' is not a lower-case atom");
  }
  contract.name = *name;
  auto resources = ReadResources(source, (*root)["resources"]);
  if (!resources) return Unexpected(resources.error());
  contract.resources = std::move(*resources);
  auto data = ReadData(source, (*root)["data"]);
  if (!data) return Unexpected(data.error());
  contract.data = std::move(*data);
  auto skills = ReadSkills(source, (*root)["skills"]);
  if (!skills) return Unexpected(skills.error());
  contract.skills = std::move(*skills);
  auto statuses =
      ReadAtomList(source, (*root)["skill_statuses"], "skill_statuses", false);
  if (!statuses) return Unexpected(statuses.error());
  contract.skill_statuses = std::move(*statuses);
  auto causes = ReadAtomList(source, (*root)["decision_failure_causes"],
                             "decision_failure_causes", false);
  if (!causes) return Unexpected(causes.error());
  contract.decision_failure_causes = std::move(*causes);
  auto literals = ReadLiterals(source, (*root)["literals"]);
  if (!literals) return Unexpected(literals.error());
  contract.literals = std::move(*literals);
  return contract;
}

}  // namespace

bool Resource::HasState(std::string_view state) const {
  return std::find(states.begin(), states.end(), state) != states.end();
}

std::string_view ProducerName(Producer producer) {
  switch (producer) {
    case Producer::kObservation:
      return "observation";
    case Producer::kMission:
      return "mission";
    case Producer::kCycleAdds:
      return "cycle_adds";
    case Producer::kCycleReads:
      return "cycle_reads";
  }
  std::abort();
}

std::string_view CasesName(Cases cases) {
  switch (cases) {
    case Cases::kFixed:
      return "fixed";
    case Cases::kOnePerFirstArgument:
      return "one_per_first_argument";
    case Cases::kAtMostOne:
      return "at_most_one";
    case Cases::kAnySubset:
      return "any_subset";
    case Cases::kOnePerRequest:
      return "one_per_request";
  }
  std::abort();
}

std::string_view ArgKindName(ArgKind kind) {
  switch (kind) {
    case ArgKind::kResource:
      return "resource";
    case ArgKind::kState:
      return "state";
    case ArgKind::kDatum:
      return "datum";
    case ArgKind::kNumber:
      return "number";
    case ArgKind::kSkill:
      return "skill";
    case ArgKind::kStatus:
      return "status";
    case ArgKind::kWaypoint:
      return "waypoint";
    case ArgKind::kCause:
      return "cause";
    case ArgKind::kAny:
      return "any";
  }
  std::abort();
}

const Resource* Contract::FindResource(std::string_view name) const {
  return FindByName(resources, name);
}

const Datum* Contract::FindDatum(std::string_view name) const {
  return FindByName(data, name);
}

const Skill* Contract::FindSkill(std::string_view name) const {
  return FindByName(skills, name);
}

const LiteralForm* Contract::FindLiteral(std::string_view name,
                                         std::size_t arity) const {
  for (const LiteralForm& literal : literals) {
    if (literal.name == name && literal.arity() == arity) return &literal;
  }
  return nullptr;
}

Expected<Contract> ParseContract(const std::string& text,
                                 const std::string& source) {
  auto root = yaml_fields::ParseDocument(text, source);
  if (!root) return Unexpected(root.error());
  return FromDocument(*root, source);
}

Expected<Contract> LoadContract(const std::string& path) {
  auto root = yaml_fields::LoadDocument(path);
  if (!root) return Unexpected(root.error());
  return FromDocument(*root, path);
}

}  // namespace nmr_deliberation::contract

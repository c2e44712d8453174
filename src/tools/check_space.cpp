#include "check_space.h"

#include <map>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::tools {
namespace {

using contract::ArgKind;
using contract::Cases;
using contract::LiteralForm;
using decision::FormatAtom;

std::string Compound(const std::string& name,
                     const std::vector<std::string>& args) {
  if (args.empty()) return FormatAtom(name);
  std::string text = FormatAtom(name) + "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    text += (i == 0 ? "" : ",") + args[i];
  }
  return text + ")";
}

std::string List(const std::vector<std::string>& items) {
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    text += (i == 0 ? "" : ",") + items[i];
  }
  return text + "]";
}

// Every skill term: each skill with each waypoint for each parameter.
std::vector<std::string> SkillTerms(const contract::Contract& contract,
                                    const decision::Mission& mission) {
  std::vector<std::string> terms;
  for (const contract::Skill& skill : contract.skills) {
    std::vector<std::vector<std::string>> partial = {{}};
    for (std::size_t p = 0; p < skill.parameters.size(); ++p) {
      std::vector<std::vector<std::string>> next;
      for (const auto& args : partial) {
        for (const auto& waypoint : mission.waypoints) {
          auto longer = args;
          longer.push_back(FormatAtom(waypoint.name));
          next.push_back(std::move(longer));
        }
      }
      partial = std::move(next);
    }
    for (const auto& args : partial)
      terms.push_back(Compound(skill.name, args));
  }
  return terms;
}

// The instances of a form whose arguments are all enumerable, each with
// the text of its first argument.
Expected<std::vector<std::pair<std::string, std::string>>> Instances(
    const contract::Contract& contract, const decision::Mission& mission,
    const LiteralForm& form) {
  std::vector<std::vector<std::string>> partial = {{}};
  std::vector<std::string> resource_of;  // per partial: the resource so far
  resource_of.push_back("");
  for (ArgKind kind : form.args) {
    std::vector<std::vector<std::string>> next;
    std::vector<std::string> next_resource;
    for (std::size_t i = 0; i < partial.size(); ++i) {
      std::vector<std::pair<std::string, std::string>> values;  // text, res
      switch (kind) {
        case ArgKind::kResource:
          for (const auto& r : contract.resources) {
            values.emplace_back(FormatAtom(r.name), r.name);
          }
          break;
        case ArgKind::kState: {
          const contract::Resource* r = contract.FindResource(resource_of[i]);
          for (const auto& s : r->states)
            values.emplace_back(FormatAtom(s), "");
          if (r->waypoints) {
            for (const auto& w : mission.waypoints) {
              values.emplace_back(FormatAtom(w.name), "");
            }
          }
          break;
        }
        case ArgKind::kSkill:
          for (const auto& t : SkillTerms(contract, mission)) {
            values.emplace_back(t, "");
          }
          break;
        case ArgKind::kStatus:
          for (const auto& s : contract.skill_statuses) {
            values.emplace_back(FormatAtom(s), "");
          }
          break;
        case ArgKind::kWaypoint:
          for (const auto& w : mission.waypoints) {
            values.emplace_back(FormatAtom(w.name), "");
          }
          break;
        case ArgKind::kCause:
          for (const auto& c : contract.decision_failure_causes) {
            values.emplace_back(FormatAtom(c), "");
          }
          break;
        case ArgKind::kDatum:
        case ArgKind::kNumber:
        case ArgKind::kAny:
          return Unexpected(ErrorCode::kInvalidArgument,
                            contract.source + ":" + std::to_string(form.line) +
                                ": " + form.form + ": an argument of kind " +
                                std::string(contract::ArgKindName(kind)) +
                                " cannot be enumerated as cases");
      }
      for (const auto& [text, resource] : values) {
        auto longer = partial[i];
        longer.push_back(text);
        next.push_back(std::move(longer));
        next_resource.push_back(resource.empty() ? resource_of[i] : resource);
      }
    }
    partial = std::move(next);
    resource_of = std::move(next_resource);
  }
  std::vector<std::pair<std::string, std::string>> instances;
  instances.reserve(partial.size());
  for (const auto& args : partial) {
    instances.emplace_back(args.empty() ? "" : args[0],
                           Compound(form.name, args));
  }
  return instances;
}

// A slot id: an atom naming the form and, when there is one, the value of
// its first argument.
std::string SlotId(const LiteralForm& form, const std::string& first) {
  std::string id = form.name + "_" + std::to_string(form.arity());
  if (!first.empty()) id += "_" + first;
  return FormatAtom(id);
}

std::string Number(double value) { return decision::FormatNumber(value); }

}  // namespace

Expected<std::vector<std::string>> CheckSpace(
    const contract::Contract& contract, const decision::Mission& mission) {
  std::vector<std::string> slots;
  std::vector<std::string> cycle;
  for (const LiteralForm& form : contract.literals) {
    if (form.cases == Cases::kFixed) continue;
    const bool numeric = !form.args.empty() && form.args[0] == ArgKind::kDatum;
    if (numeric) {
      // One slot per datum of the size the form carries.
      for (const contract::Datum& datum : contract.data) {
        if (datum.size() + 1 != form.arity()) continue;
        slots.push_back(Compound(
            "number",
            {SlotId(form, datum.name), FormatAtom(form.name),
             List({FormatAtom(datum.name)}), std::to_string(datum.size()),
             Number(datum.min.value_or(-1.0e9)),
             Number(datum.max.value_or(1.0e9))}));
      }
      continue;
    }
    auto instances = Instances(contract, mission, form);
    if (!instances) return Unexpected(instances.error());
    switch (form.cases) {
      case Cases::kOnePerFirstArgument: {
        std::map<std::string, std::vector<std::string>> by_first;
        std::vector<std::string> order;
        for (const auto& [first, literal] : *instances) {
          if (by_first.count(first) == 0) order.push_back(first);
          by_first[first].push_back(literal);
        }
        for (const auto& first : order) {
          slots.push_back(
              Compound("one", {SlotId(form, first), List(by_first[first])}));
        }
        break;
      }
      case Cases::kAtMostOne: {
        std::vector<std::string> literals;
        for (const auto& instance : *instances) {
          literals.push_back(instance.second);
        }
        slots.push_back(Compound("one", {SlotId(form, ""), List(literals)}));
        break;
      }
      case Cases::kAnySubset: {
        int n = 0;
        for (const auto& instance : *instances) {
          slots.push_back(Compound(
              "any", {SlotId(form, std::to_string(n++)), instance.second}));
        }
        break;
      }
      case Cases::kOnePerRequest:
        for (const auto& instance : *instances) {
          cycle.push_back(instance.second);
        }
        break;
      case Cases::kFixed:
        break;
    }
  }
  if (!cycle.empty()) slots.push_back(Compound("one", {"cycle", List(cycle)}));
  return slots;
}

}  // namespace nmr_deliberation::tools

// The skill-layer contract as data (config/contract/auv.yaml): the resources
// and their states, the data with units and ranges, the skills with their
// parameters, and the literal forms that reach the theory (W_obs, mission
// facts, what the cycle adds) or that the cycle reads from the extension.
//
// ROS-free and free of the other layers: the simulator, the decision code
// and the designer tools all link it.
#ifndef NMR_DELIBERATION_CONTRACT_CONTRACT_H_
#define NMR_DELIBERATION_CONTRACT_CONTRACT_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::contract {

struct Resource {
  std::string name;
  std::vector<std::string> states;
  bool waypoints = false;  // also takes every waypoint name of the mission
  std::string meaning;
  int line = 0;  // in the contract file, 1-based

  bool HasState(std::string_view state) const;
};

struct Datum {
  std::string name;
  std::vector<std::string> components;  // empty: one number
  std::string unit;
  std::optional<double> min;
  std::optional<double> max;
  std::string meaning;
  int line = 0;

  // 1 for a datum of one number, else the number of components.
  std::size_t size() const {
    return components.empty() ? 1 : components.size();
  }
};

struct Skill {
  std::string name;
  std::vector<std::string> parameters;  // each a waypoint
  std::string meaning;
  int line = 0;
};

// Who puts a literal in W, or reads it from the extension.
enum class Producer { kObservation, kMission, kCycleAdds, kCycleReads };
// "observation", "mission", "cycle_adds", "cycle_reads".
std::string_view ProducerName(Producer producer);

// The kind of an argument of a literal form.
enum class ArgKind {
  kResource,
  kState,  // a state of the resource argument before it
  kDatum,
  kNumber,
  kSkill,  // a skill term: name(waypoint, ...)
  kStatus,
  kWaypoint,
  kCause,
  kAny,
};
std::string_view ArgKindName(ArgKind kind);

// Which instances of a form can hold together in one case (the space of
// cases nmr_check enumerates).
enum class Cases {
  kFixed,                // mission facts and outputs: not enumerated
  kOnePerFirstArgument,  // at most one per value of the first argument
  kAtMostOne,            // at most one instance
  kAnySubset,            // any set of instances
  kOnePerRequest,        // at most one of all the cycle_adds forms together
};
// "fixed", "one_per_first_argument", "at_most_one", "any_subset",
// "one_per_request".
std::string_view CasesName(Cases cases);

struct LiteralForm {
  std::string name;  // predicate name
  std::string form;  // as written, e.g. "resource(R, S)"
  Producer producer = Producer::kObservation;
  std::vector<ArgKind> args;
  // Optional in the file: any_subset for observations, one_per_request for
  // what the cycle adds, fixed for the others.
  Cases cases = Cases::kAnySubset;
  std::string meaning;
  int line = 0;

  std::size_t arity() const { return args.size(); }
};

struct Contract {
  std::string source;  // the file it was read from
  std::string name;
  std::vector<Resource> resources;
  std::vector<Datum> data;
  std::vector<Skill> skills;
  std::vector<std::string> skill_statuses;
  std::vector<std::string> decision_failure_causes;
  std::vector<LiteralForm> literals;

  const Resource* FindResource(std::string_view name) const;
  const Datum* FindDatum(std::string_view name) const;
  const Skill* FindSkill(std::string_view name) const;
  // The literal form name/arity, or nullptr.
  const LiteralForm* FindLiteral(std::string_view name,
                                 std::size_t arity) const;
};

// Parses a contract; `source` names it in errors ("FILE:LINE: FIELD:
// WHAT"). An unknown key, a missing one, a state listed twice, a datum's
// min above its max, a literal whose form and args disagree are errors.
Expected<Contract> ParseContract(const std::string& text,
                                 const std::string& source);
// Reads and parses a file; kIo when it cannot be read.
Expected<Contract> LoadContract(const std::string& path);

}  // namespace nmr_deliberation::contract

#endif  // NMR_DELIBERATION_CONTRACT_CONTRACT_H_

// A mission file (config/missions/*.yaml; doc/skill_layer_contract.md, "Mission
// files"): the waypoints, which are the PDDL problem's objects, and the
// transects, in mission order. The decision node adds its static facts to W_obs
// every cycle.
#ifndef NMR_DELIBERATION_DECISION_MISSION_H_
#define NMR_DELIBERATION_DECISION_MISSION_H_

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::decision {

struct Waypoint {
  std::string name;
  std::array<double, 3> position{};  // x east, y north, z depth; metres
};

struct Mission {
  std::string name;
  std::vector<Waypoint> waypoints;  // in file order
  std::vector<std::pair<std::string, std::string>> transects;

  // The object names, in file order.
  std::vector<std::string> Objects() const;
  // waypoint(W) for each waypoint, transect(A,B) for each transect, then
  // waypoint_at(W,X,Y,Z) for each waypoint, its coordinates in metres
  // rounded to 0.1 m ("waypoint_at(boat,20.0,-15.0,0.0)"). One fact per
  // waypoint, not per pair: the rules compute the distances they need.
  std::vector<std::string> Facts() const;
};

// Reads and checks a mission: `name` a string; `waypoints` a non-empty map
// from a lower-case name ([a-z][a-z0-9_]*) to [x, y, z]; `transects` a list
// of [start, end] pairs of distinct declared waypoints (may be empty). Any
// other key is an error. Errors (kIo, kSyntax, kSemantic) start with
// "FILE:LINE: " and name the field, e.g. "waypoints.home".
Expected<Mission> LoadMission(const std::string& path);
Expected<Mission> ParseMission(const std::string& yaml_text,
                               const std::string& file);

// The mission whose Facts() are `facts` (a trace records them in W_obs):
// waypoint(W), transect(A,B) and waypoint_at(W,X,Y,Z) literals; others are
// ignored. The name is empty. kSemantic naming the literal when the facts
// are not those of any mission: a transect or position of an undeclared
// waypoint, a waypoint without a position, not in Facts()'s order.
Expected<Mission> MissionFromFacts(const std::vector<std::string>& facts);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_MISSION_H_

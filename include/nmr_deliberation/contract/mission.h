// A mission file (config/missions/*.yaml; doc/skill_layer_contract.md,
// "Mission files"), read by the simulator and by the decision layer alike:
//
//   name: two_transects
//   waypoints:            # name: [x east, y north, z depth] in metres
//     home: [0.0, 0.0, 0.0]
//     boat: [20.0, -15.0, 0.0]
//     t1_start: [60.0, 20.0, 0.0]
//     t1_end: [60.0, 80.0, 0.0]
//   transects:            # in mission order: [start, end]
//     - [t1_start, t1_end]
//
// The waypoints are the PDDL problem's objects; the decision cycle adds the
// mission's facts (Facts()) to W_obs every cycle.
#ifndef NMR_DELIBERATION_CONTRACT_MISSION_H_
#define NMR_DELIBERATION_CONTRACT_MISSION_H_

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::contract {

struct Waypoint {
  std::string name;
  // x east, y north, z depth (0 at the surface); metres.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct Transect {
  std::string start;
  std::string end;

  bool operator==(const Transect& other) const {
    return start == other.start && end == other.end;
  }
};

struct Mission {
  std::string name;
  std::vector<Waypoint> waypoints;  // in file order
  std::vector<Transect> transects;  // in mission order

  // The waypoint called `name`, or nullptr.
  const Waypoint* FindWaypoint(std::string_view name) const;
  // True when (start, end) is one of the mission's transects.
  bool IsTransect(std::string_view start, std::string_view end) const;
  // The object names, in file order.
  std::vector<std::string> Objects() const;
  // waypoint(W) for each waypoint, transect(A,B) for each transect, then
  // waypoint_at(W,X,Y,Z) for each waypoint, its coordinates in metres
  // rounded to 0.1 m ("waypoint_at(boat,20.0,-15.0,0.0)"). One fact per
  // waypoint, not per pair: the rules compute the distances they need.
  std::vector<std::string> Facts() const;
};

// The waypoints every mission names: the go_home and go_boat skills travel
// to them, and the AUV rules reason about both.
inline constexpr const char* kRequiredWaypoints[] = {"home", "boat"};

// Reads and checks a mission. The rules, one set for every reader:
//  - the keys are `name` (a string), `waypoints` and `transects`; any
//    other key is an error;
//  - `waypoints` is a non-empty map from a lower-case atom
//    ([a-z][a-z0-9_]*), each declared once, to [x, y, z]: three finite
//    numbers in metres, z a depth (>= 0);
//  - `transects` (may be absent or empty) is a list of [start, end] pairs
//    of two distinct declared waypoints;
//  - `home` and `boat` are among the waypoints (kRequiredWaypoints).
// Errors (kIo, kSyntax, kSemantic) start with "FILE:LINE: " and name the
// field, e.g. "m.yaml:3: waypoints.home: expected [x, y, z], three numbers
// in metres".
Expected<Mission> ParseMission(const std::string& text,
                               const std::string& source);
Expected<Mission> LoadMission(const std::string& path);

}  // namespace nmr_deliberation::contract

#endif  // NMR_DELIBERATION_CONTRACT_MISSION_H_

// A mission file (config/missions/*.yaml): named waypoints and transects.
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
// Waypoint names are lower-case atoms; `home` and `boat` are required (the
// go_home and go_boat skills travel to them).
#ifndef NMR_DELIBERATION_SIM_MISSION_H_
#define NMR_DELIBERATION_SIM_MISSION_H_

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::sim {

struct Waypoint {
  std::string name;
  Eigen::Vector3d position;  // x east, y north, z depth; metres
};

struct Transect {
  std::string start;
  std::string end;
};

struct Mission {
  std::string name;
  std::vector<Waypoint> waypoints;  // in file order
  std::vector<Transect> transects;  // in mission order

  // The waypoint called `name`, or nullptr.
  const Waypoint* FindWaypoint(std::string_view name) const;
  // True when (start, end) is one of the mission's transects.
  bool IsTransect(std::string_view start, std::string_view end) const;
};

// Parses a mission document; `source` names it in error messages.
Expected<Mission> ParseMission(const std::string& text,
                               const std::string& source);

// Reads and parses a mission file.
Expected<Mission> LoadMission(const std::string& path);

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_MISSION_H_

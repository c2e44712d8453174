#include "nmr_deliberation/decision/mission.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::decision {

Expected<Mission> MissionFromFacts(const std::vector<std::string>& facts) {
  Mission mission;
  std::vector<std::string> mission_facts;
  std::set<std::string> positioned;
  for (const auto& text : facts) {
    auto literal = ParseLiteral(text);
    if (!literal.ok() || literal->negated) continue;
    const Term& atom = literal->atom;
    auto bad = [&](const std::string& what) {
      return Unexpected(ErrorCode::kSemantic,
                        "mission fact " + text + ": " + what);
    };
    const bool atoms = std::all_of(atom.args.begin(), atom.args.end(),
                                   [](const Term& t) { return t.is_atom(); });
    if (atom.name == "waypoint" && atom.arity() == 1 && atoms) {
      mission.waypoints.push_back(Waypoint{atom.args[0].name, Eigen::Vector3d::Zero()});
    } else if (atom.name == "transect" && atom.arity() == 2 && atoms) {
      mission.transects.push_back(
          Transect{atom.args[0].name, atom.args[1].name});
    } else if (atom.name == "waypoint_at" && atom.arity() == 4 &&
               atom.args[0].is_atom()) {
      auto it = std::find_if(
          mission.waypoints.begin(), mission.waypoints.end(),
          [&](const Waypoint& w) { return w.name == atom.args[0].name; });
      if (it == mission.waypoints.end()) return bad("no such waypoint");
      for (std::size_t i = 0; i < 3; ++i) {
        const Term& coordinate = atom.args[i + 1];
        if (coordinate.kind != Term::Kind::kNumber) {
          return bad("a coordinate is not a number");
        }
        it->position[static_cast<Eigen::Index>(i)] = std::strtod(coordinate.name.c_str(), nullptr);
      }
      positioned.insert(it->name);
    } else {
      continue;
    }
    mission_facts.push_back(text);
  }
  for (const auto& waypoint : mission.waypoints) {
    if (positioned.count(waypoint.name) == 0) {
      return Unexpected(
          ErrorCode::kSemantic,
          "mission fact waypoint(" + waypoint.name + "): no waypoint_at");
    }
  }
  if (mission.Facts() != mission_facts) {
    return Unexpected(ErrorCode::kSemantic,
                      "the mission facts are not in the order a mission "
                      "file gives them (waypoints, transects, positions)");
  }
  return mission;
}

}  // namespace nmr_deliberation::decision

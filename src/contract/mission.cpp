#include "nmr_deliberation/contract/mission.h"

#include <cmath>
#include <cstdio>

#include "yaml_fields.h"

namespace nmr_deliberation::contract {
namespace {

using yaml_fields::FieldError;

std::string Round01(double metres) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f",
                std::round(metres * 10.0) / 10.0);
  return buffer;
}

Expected<Waypoint> WaypointFromYaml(const std::string& source,
                                    const YAML::Node& key,
                                    const YAML::Node& xyz) {
  auto name = yaml_fields::ReadString(source, key, "waypoints");
  if (!name) return Unexpected(name.error());
  const std::string field = "waypoints." + *name;
  if (!yaml_fields::IsAtom(*name)) {
    return FieldError(source, key, field,
                      "a waypoint name must match [a-z][a-z0-9_]* (a "
                      "lower-case atom)");
  }
  if (!xyz.IsSequence() || xyz.size() != 3) {
    return FieldError(source, xyz, field,
                      "expected [x, y, z], three numbers in metres");
  }
  Waypoint waypoint{*name, Eigen::Vector3d::Zero()};
  for (std::size_t i = 0; i < 3; ++i) {
    auto value = yaml_fields::ReadNumber(source, xyz[i],
                                         field + "[" + std::to_string(i) + "]");
    if (!value) return Unexpected(value.error());
    waypoint.position[static_cast<Eigen::Index>(i)] = *value;
  }
  if (waypoint.position.z() < 0.0) {
    return FieldError(source, xyz[2], field + "[2]",
                      "z is a depth and cannot be negative");
  }
  return waypoint;
}

Expected<Transect> TransectFromYaml(const std::string& source,
                                    const YAML::Node& pair,
                                    const std::string& field,
                                    const Mission& mission) {
  if (!pair.IsSequence() || pair.size() != 2) {
    return FieldError(source, pair, field, "expected [start, end]");
  }
  std::string ends[2];
  for (std::size_t k = 0; k < 2; ++k) {
    auto end = yaml_fields::ReadString(source, pair[k], field);
    if (!end) return Unexpected(end.error());
    if (mission.FindWaypoint(*end) == nullptr) {
      return FieldError(source, pair[k], field,
                        "'" + *end + "' is not a waypoint");
    }
    ends[k] = *end;
  }
  if (ends[0] == ends[1]) {
    return FieldError(source, pair, field, "start and end are the same");
  }
  return Transect{ends[0], ends[1]};
}

Expected<Mission> MissionFromYaml(const YAML::Node& root,
                                  const std::string& source) {
  if (auto keys = yaml_fields::CheckKeys(source, root, "",
                                         {"name", "waypoints", "transects"});
      !keys) {
    return Unexpected(keys.error());
  }
  Mission mission;
  auto name = yaml_fields::RequiredString(source, root, "name", "name");
  if (!name) return Unexpected(name.error());
  mission.name = *name;

  const YAML::Node waypoints = root["waypoints"];
  if (!waypoints.IsDefined() || !waypoints.IsMap() || waypoints.size() == 0) {
    return FieldError(source, waypoints.IsDefined() ? waypoints : root,
                      "waypoints",
                      "expected a non-empty map of name: [x, y, z]");
  }
  for (const auto& entry : waypoints) {
    auto waypoint = WaypointFromYaml(source, entry.first, entry.second);
    if (!waypoint) return Unexpected(waypoint.error());
    if (mission.FindWaypoint(waypoint->name) != nullptr) {
      return FieldError(source, entry.first, "waypoints." + waypoint->name,
                        "declared twice");
    }
    mission.waypoints.push_back(std::move(waypoint).value());
  }

  const YAML::Node transects = root["transects"];
  if (transects.IsDefined() && !transects.IsNull()) {
    if (!transects.IsSequence()) {
      return FieldError(source, transects, "transects",
                        "expected a list of [start, end]");
    }
    for (std::size_t i = 0; i < transects.size(); ++i) {
      auto transect =
          TransectFromYaml(source, transects[i],
                           "transects[" + std::to_string(i) + "]", mission);
      if (!transect) return Unexpected(transect.error());
      mission.transects.push_back(std::move(transect).value());
    }
  }

  for (const char* required : kRequiredWaypoints) {
    if (mission.FindWaypoint(required) == nullptr) {
      return FieldError(source, waypoints, "waypoints",
                        std::string("missing the '") + required + "' waypoint");
    }
  }
  return mission;
}

}  // namespace

const Waypoint* Mission::FindWaypoint(std::string_view wp_name) const {
  for (const Waypoint& waypoint : waypoints) {
    if (waypoint.name == wp_name) return &waypoint;
  }
  return nullptr;
}

bool Mission::IsTransect(std::string_view start, std::string_view end) const {
  for (const Transect& transect : transects) {
    if (transect.start == start && transect.end == end) return true;
  }
  return false;
}

std::vector<std::string> Mission::Objects() const {
  std::vector<std::string> objects;
  for (const auto& waypoint : waypoints) objects.push_back(waypoint.name);
  return objects;
}

// Waypoint names are lower-case atoms (ParseMission checks them), written
// as they are.
std::vector<std::string> Mission::Facts() const {
  std::vector<std::string> facts;
  for (const auto& waypoint : waypoints) {
    facts.push_back("waypoint(" + waypoint.name + ")");
  }
  for (const auto& transect : transects) {
    facts.push_back("transect(" + transect.start + "," + transect.end + ")");
  }
  for (const auto& waypoint : waypoints) {
    facts.push_back("waypoint_at(" + waypoint.name + "," +
                    Round01(waypoint.position.x()) + "," +
                    Round01(waypoint.position.y()) + "," +
                    Round01(waypoint.position.z()) + ")");
  }
  return facts;
}

Expected<Mission> ParseMission(const std::string& text,
                               const std::string& source) {
  auto root = yaml_fields::ParseDocument(text, source);
  if (!root) return Unexpected(root.error());
  return MissionFromYaml(*root, source);
}

Expected<Mission> LoadMission(const std::string& path) {
  auto root = yaml_fields::LoadDocument(path);
  if (!root) return Unexpected(root.error());
  return MissionFromYaml(*root, path);
}

}  // namespace nmr_deliberation::contract

#include "nmr_deliberation/sim/mission.h"

#include "yaml_fields.h"

namespace nmr_deliberation::sim {

namespace {

using yaml_fields::CheckKeys;
using yaml_fields::FieldError;
using yaml_fields::IsAtom;
using yaml_fields::ReadNumber;
using yaml_fields::ReadString;

Expected<Mission> MissionFromYaml(const YAML::Node& root,
                                  const std::string& source) {
  if (auto keys =
          CheckKeys(source, root, "", {"name", "waypoints", "transects"});
      !keys) {
    return Unexpected(keys.error());
  }
  Mission mission;
  auto name = yaml_fields::RequiredString(source, root, "name", "name");
  if (!name) {
    return Unexpected(name.error());
  }
  mission.name = *name;

  const YAML::Node waypoints = root["waypoints"];
  if (!waypoints.IsDefined() || !waypoints.IsMap() || waypoints.size() == 0) {
    return FieldError(source, waypoints.IsDefined() ? waypoints : root,
                      "waypoints",
                      "expected a mapping name: [x, y, z] with at least one "
                      "waypoint");
  }
  for (const auto& entry : waypoints) {
    const std::string wp_name = entry.first.Scalar();
    const std::string field = "waypoints." + wp_name;
    if (!IsAtom(wp_name)) {
      return FieldError(source, entry.first, field,
                        "a waypoint name must be a lower-case atom "
                        "([a-z][a-z0-9_]*)");
    }
    if (mission.FindWaypoint(wp_name) != nullptr) {
      return FieldError(source, entry.first, field, "duplicate waypoint");
    }
    const YAML::Node xyz = entry.second;
    if (!xyz.IsSequence() || xyz.size() != 3) {
      return FieldError(source, xyz, field,
                        "expected [x, y, z], three numbers in metres");
    }
    Waypoint waypoint{wp_name, Eigen::Vector3d::Zero()};
    for (int i = 0; i < 3; ++i) {
      auto value = ReadNumber(source, xyz[i], field);
      if (!value) {
        return Unexpected(value.error());
      }
      waypoint.position[i] = *value;
    }
    if (waypoint.position.z() < 0.0) {
      return FieldError(source, xyz, field,
                        "z is a depth and cannot be negative");
    }
    mission.waypoints.push_back(waypoint);
  }
  for (const char* required : {"home", "boat"}) {
    if (mission.FindWaypoint(required) == nullptr) {
      return FieldError(source, waypoints, "waypoints",
                        std::string("missing the '") + required + "' waypoint");
    }
  }

  const YAML::Node transects = root["transects"];
  if (transects.IsDefined() && !transects.IsNull()) {
    if (!transects.IsSequence()) {
      return FieldError(source, transects, "transects",
                        "expected a list of [start, end]");
    }
    for (std::size_t i = 0; i < transects.size(); ++i) {
      const YAML::Node pair = transects[i];
      const std::string field = "transects[" + std::to_string(i) + "]";
      if (!pair.IsSequence() || pair.size() != 2) {
        return FieldError(source, pair, field, "expected [start, end]");
      }
      Transect transect;
      for (int k = 0; k < 2; ++k) {
        auto end = ReadString(source, pair[k], field);
        if (!end) {
          return Unexpected(end.error());
        }
        if (mission.FindWaypoint(*end) == nullptr) {
          return FieldError(source, pair, field,
                            "'" + *end + "' is not a waypoint");
        }
        (k == 0 ? transect.start : transect.end) = *end;
      }
      if (transect.start == transect.end) {
        return FieldError(source, pair, field, "start and end must differ");
      }
      mission.transects.push_back(transect);
    }
  }
  return mission;
}

}  // namespace

const Waypoint* Mission::FindWaypoint(std::string_view wp_name) const {
  for (const Waypoint& waypoint : waypoints) {
    if (waypoint.name == wp_name) {
      return &waypoint;
    }
  }
  return nullptr;
}

bool Mission::IsTransect(std::string_view start, std::string_view end) const {
  for (const Transect& transect : transects) {
    if (transect.start == start && transect.end == end) {
      return true;
    }
  }
  return false;
}

Expected<Mission> ParseMission(const std::string& text,
                               const std::string& source) {
  auto root = yaml_fields::ParseDocument(text, source);
  if (!root) {
    return Unexpected(root.error());
  }
  return MissionFromYaml(*root, source);
}

Expected<Mission> LoadMission(const std::string& path) {
  auto root = yaml_fields::LoadDocument(path);
  if (!root) {
    return Unexpected(root.error());
  }
  return MissionFromYaml(*root, path);
}

}  // namespace nmr_deliberation::sim

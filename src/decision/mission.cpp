#include "nmr_deliberation/decision/mission.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "nmr_deliberation/decision/term.h"

namespace nmr_deliberation::decision {
namespace {

bool IsObjectName(const std::string& name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  for (char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  const int line = mark.line >= 0 ? mark.line + 1 : 0;
  return file + ":" + std::to_string(line) + ": ";
}

Unexpected Bad(const std::string& file, const YAML::Node& node,
               const std::string& field, const std::string& what) {
  return Unexpected(ErrorCode::kSemantic,
                    Where(file, node) + field + ": " + what);
}

Expected<double> ReadNumber(const std::string& file, const YAML::Node& node,
                            const std::string& field) {
  if (!node.IsScalar()) return Bad(file, node, field, "expected a number");
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) {
      return Bad(file, node, field, "expected a finite number");
    }
    return value;
  } catch (const YAML::Exception&) {
    return Bad(file, node, field,
               "expected a number, found '" + node.Scalar() + "'");
  }
}

Expected<std::string> ReadName(const std::string& file, const YAML::Node& node,
                               const std::string& field) {
  if (!node.IsScalar()) return Bad(file, node, field, "expected a name");
  return node.Scalar();
}

std::string Round01(double metres) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f",
                std::round(metres * 10.0) / 10.0);
  return buffer;
}

}  // namespace

std::vector<std::string> Mission::Objects() const {
  std::vector<std::string> objects;
  for (const auto& waypoint : waypoints) objects.push_back(waypoint.name);
  return objects;
}

std::vector<std::string> Mission::Facts() const {
  std::vector<std::string> facts;
  for (const auto& waypoint : waypoints) {
    facts.push_back("waypoint(" + FormatAtom(waypoint.name) + ")");
  }
  for (const auto& [from, to] : transects) {
    facts.push_back("transect(" + FormatAtom(from) + "," + FormatAtom(to) +
                    ")");
  }
  for (const auto& waypoint : waypoints) {
    facts.push_back("waypoint_at(" + FormatAtom(waypoint.name) + "," +
                    Round01(waypoint.position[0]) + "," +
                    Round01(waypoint.position[1]) + "," +
                    Round01(waypoint.position[2]) + ")");
  }
  return facts;
}

Expected<Mission> ParseMission(const std::string& yaml_text,
                               const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return Unexpected(
        ErrorCode::kSyntax,
        file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) {
    return Unexpected(ErrorCode::kSemantic,
                      file +
                          ":1: expected a map with name, waypoints and "
                          "transects");
  }
  Mission mission;
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    if (key != "name" && key != "waypoints" && key != "transects") {
      return Bad(file, entry.first, key.empty() ? "(key)" : key,
                 "unknown field (expected name, waypoints, transects)");
    }
  }

  const YAML::Node name = root["name"];
  if (!name) return Bad(file, root, "name", "missing");
  auto mission_name = ReadName(file, name, "name");
  if (!mission_name.ok()) return Unexpected(mission_name.error());
  mission.name = *mission_name;

  const YAML::Node waypoints = root["waypoints"];
  if (!waypoints) return Bad(file, root, "waypoints", "missing");
  if (!waypoints.IsMap() || waypoints.size() == 0) {
    return Bad(file, waypoints, "waypoints",
               "expected a non-empty map of name: [x, y, z]");
  }
  std::set<std::string> declared;
  for (const auto& entry : waypoints) {
    auto waypoint_name = ReadName(file, entry.first, "waypoints");
    if (!waypoint_name.ok()) return Unexpected(waypoint_name.error());
    const std::string field = "waypoints." + *waypoint_name;
    if (!IsObjectName(*waypoint_name)) {
      return Bad(file, entry.first, field,
                 "a waypoint name must match [a-z][a-z0-9_]*");
    }
    if (!declared.insert(*waypoint_name).second) {
      return Bad(file, entry.first, field, "declared twice");
    }
    const YAML::Node& position = entry.second;
    if (!position.IsSequence() || position.size() != 3) {
      return Bad(file, position, field, "expected [x, y, z] in metres");
    }
    Waypoint waypoint{*waypoint_name, {}};
    for (std::size_t i = 0; i < 3; ++i) {
      auto value =
          ReadNumber(file, position[i], field + "[" + std::to_string(i) + "]");
      if (!value.ok()) return Unexpected(value.error());
      waypoint.position[i] = *value;
    }
    mission.waypoints.push_back(std::move(waypoint));
  }

  const YAML::Node transects = root["transects"];
  if (transects && !transects.IsNull()) {
    if (!transects.IsSequence()) {
      return Bad(file, transects, "transects",
                 "expected a list of [start, end]");
    }
    for (std::size_t i = 0; i < transects.size(); ++i) {
      const YAML::Node transect = transects[i];
      const std::string field = "transects[" + std::to_string(i) + "]";
      if (!transect.IsSequence() || transect.size() != 2) {
        return Bad(file, transect, field, "expected [start, end]");
      }
      std::string ends[2];
      for (std::size_t j = 0; j < 2; ++j) {
        auto end = ReadName(file, transect[j], field);
        if (!end.ok()) return Unexpected(end.error());
        if (declared.count(*end) == 0) {
          return Bad(file, transect[j], field,
                     "'" + *end + "' is not a waypoint");
        }
        ends[j] = *end;
      }
      if (ends[0] == ends[1]) {
        return Bad(file, transect, field, "start and end are the same");
      }
      mission.transects.emplace_back(ends[0], ends[1]);
    }
  }
  return mission;
}

Expected<Mission> LoadMission(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return Unexpected(ErrorCode::kIo, path + ": cannot read the mission file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return ParseMission(text.str(), path);
}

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
      mission.waypoints.push_back({atom.args[0].name, {}});
    } else if (atom.name == "transect" && atom.arity() == 2 && atoms) {
      mission.transects.emplace_back(atom.args[0].name, atom.args[1].name);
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
        it->position[i] = std::strtod(coordinate.name.c_str(), nullptr);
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

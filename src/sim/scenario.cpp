#include "nmr_deliberation/sim/scenario.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <utility>

#include "yaml_fields.h"

namespace nmr_deliberation::sim {

namespace {

using yaml_fields::CheckKeys;
using yaml_fields::FieldError;
using yaml_fields::ReadNumber;
using yaml_fields::ReadString;
using yaml_fields::RequiredNumber;
using yaml_fields::RequiredString;

constexpr std::array<std::pair<FaultKind, std::string_view>, 11> kFaultNames = {
    {
        {FaultKind::kUsblLoss, "usbl_loss"},
        {FaultKind::kGpsFailure, "gps_failure"},
        {FaultKind::kLocalizationDrift, "localization_drift"},
        {FaultKind::kSensorFailure, "sensor_failure"},
        {FaultKind::kWaterIngress, "water_ingress"},
        {FaultKind::kBatteryDrop, "battery_drop"},
        {FaultKind::kSkillFailure, "skill_failure"},
        {FaultKind::kCameraFailure, "camera_failure"},
        {FaultKind::kMotorFailure, "motor_failure"},
        {FaultKind::kSilence, "silence"},
        {FaultKind::kStatusLoss, "status_loss"},
    }};

bool TakesDuration(FaultKind kind) {
  return kind == FaultKind::kUsblLoss || kind == FaultKind::kGpsFailure ||
         kind == FaultKind::kLocalizationDrift || kind == FaultKind::kSilence ||
         kind == FaultKind::kStatusLoss;
}

std::string RemoveSpaces(std::string text) {
  text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
  return text;
}

// Cognitive complexity 62: one check per field of each kind of fault.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Expected<Fault> FaultFromYaml(const YAML::Node& node, const std::string& source,
                              const std::string& field) {
  if (!node.IsMap()) {
    return FieldError(source, node, field,
                      "expected a mapping such as {at: 10, fault: usbl_loss}");
  }
  Fault fault;
  fault.line = static_cast<int>(node.Mark().line) + 1;
  auto name = RequiredString(source, node, "fault", field + ".fault");
  if (!name) {
    return Unexpected(name.error());
  }
  const auto kind = FaultFromName(*name);
  if (!kind) {
    std::string names;
    for (const auto& entry : kFaultNames) {
      names += (names.empty() ? "" : ", ") + std::string(entry.second);
    }
    return FieldError(
        source, node["fault"], field + ".fault",
        "unknown fault '" + *name + "' (expected one of: " + names + ")");
  }
  fault.kind = *kind;

  std::vector<std::string_view> allowed = {"at", "when_skill_starts", "after",
                                           "fault"};
  switch (fault.kind) {
    case FaultKind::kUsblLoss:
    case FaultKind::kGpsFailure:
    case FaultKind::kSilence:
    case FaultKind::kStatusLoss:
      allowed.push_back("duration");
      break;
    case FaultKind::kLocalizationDrift:
      allowed.push_back("duration");
      allowed.push_back("rate");
      break;
    case FaultKind::kSensorFailure:
      allowed.push_back("sensor");
      break;
    case FaultKind::kBatteryDrop:
      allowed.push_back("to");
      break;
    case FaultKind::kSkillFailure:
      allowed.push_back("skill");
      break;
    case FaultKind::kWaterIngress:
    case FaultKind::kCameraFailure:
    case FaultKind::kMotorFailure:
      break;
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      return FieldError(source, entry.first, field + "." + key,
                        "not a field of a " + *name + " fault");
    }
  }

  const bool timed = node["at"].IsDefined();
  const bool triggered = node["when_skill_starts"].IsDefined();
  if (timed == triggered) {
    return FieldError(source, node, field,
                      "give exactly one of 'at' (sim time, s) and "
                      "'when_skill_starts' (a skill term)");
  }
  if (timed) {
    auto at = RequiredNumber(source, node, "at", field + ".at");
    if (!at) {
      return Unexpected(at.error());
    }
    if (*at < 0.0) {
      return FieldError(source, node["at"], field + ".at",
                        "must not be negative");
    }
    fault.at = *at;
    if (node["after"].IsDefined()) {
      return FieldError(source, node["after"], field + ".after",
                        "only with 'when_skill_starts'");
    }
  } else {
    auto term = ReadString(source, node["when_skill_starts"],
                           field + ".when_skill_starts");
    if (!term) {
      return Unexpected(term.error());
    }
    fault.when_skill_starts = RemoveSpaces(*term);
    if (fault.when_skill_starts.empty()) {
      return FieldError(source, node["when_skill_starts"],
                        field + ".when_skill_starts", "empty skill term");
    }
    if (node["after"].IsDefined()) {
      auto after = RequiredNumber(source, node, "after", field + ".after");
      if (!after) {
        return Unexpected(after.error());
      }
      if (*after < 0.0) {
        return FieldError(source, node["after"], field + ".after",
                          "must not be negative");
      }
      fault.after = *after;
    }
  }

  if (node["duration"].IsDefined()) {
    auto duration =
        RequiredNumber(source, node, "duration", field + ".duration");
    if (!duration) {
      return Unexpected(duration.error());
    }
    if (*duration <= 0.0) {
      return FieldError(source, node["duration"], field + ".duration",
                        "must be positive");
    }
    fault.duration = *duration;
  } else if (fault.kind == FaultKind::kSilence ||
             fault.kind == FaultKind::kStatusLoss) {
    return FieldError(source, node, field + ".duration",
                      "a " + std::string(FaultName(fault.kind)) +
                          " fault needs a duration (s)");
  }
  if (!TakesDuration(fault.kind) && fault.duration) {
    return FieldError(source, node, field + ".duration",
                      "not a field of a " + *name + " fault");
  }

  switch (fault.kind) {
    case FaultKind::kLocalizationDrift: {
      auto rate = RequiredNumber(source, node, "rate", field + ".rate");
      if (!rate) {
        return Unexpected(rate.error());
      }
      if (*rate <= 0.0) {
        return FieldError(source, node["rate"], field + ".rate",
                          "must be positive (m/s)");
      }
      fault.rate = *rate;
      break;
    }
    case FaultKind::kSensorFailure: {
      auto sensor = RequiredString(source, node, "sensor", field + ".sensor");
      if (!sensor) {
        return Unexpected(sensor.error());
      }
      const auto id = ResourceFromName(*sensor);
      if (!id || (*id != ResourceId::kTemperatureSensor &&
                  *id != ResourceId::kPressureSensor &&
                  *id != ResourceId::kLeakSensor)) {
        return FieldError(source, node["sensor"], field + ".sensor",
                          "unknown sensor '" + *sensor +
                              "' (expected temperature_sensor, "
                              "pressure_sensor or leak_sensor)");
      }
      fault.sensor = *id;
      break;
    }
    case FaultKind::kBatteryDrop: {
      auto to = RequiredNumber(source, node, "to", field + ".to");
      if (!to) {
        return Unexpected(to.error());
      }
      if (*to < 0.0 || *to > 100.0) {
        return FieldError(source, node["to"], field + ".to",
                          "a percentage in [0, 100]");
      }
      fault.to = *to;
      break;
    }
    case FaultKind::kSkillFailure: {
      auto skill = RequiredString(source, node, "skill", field + ".skill");
      if (!skill) {
        return Unexpected(skill.error());
      }
      fault.skill = RemoveSpaces(*skill);
      if (fault.skill.empty()) {
        return FieldError(source, node["skill"], field + ".skill",
                          "empty skill name");
      }
      break;
    }
    default:
      break;
  }
  return fault;
}

Expected<Scenario> ScenarioFromYaml(const YAML::Node& root,
                                    const std::string& source) {
  if (auto keys =
          CheckKeys(source, root, "", {"description", "initial", "faults"});
      !keys) {
    return Unexpected(keys.error());
  }
  Scenario scenario;
  scenario.source = source;
  if (root["description"].IsDefined()) {
    auto description = ReadString(source, root["description"], "description");
    if (!description) {
      return Unexpected(description.error());
    }
    scenario.description = *description;
  }

  const YAML::Node initial = root["initial"];
  if (initial.IsDefined() && !initial.IsNull()) {
    if (!initial.IsMap()) {
      return FieldError(source, initial, "initial", "expected a mapping");
    }
    if (auto keys = CheckKeys(source, initial, "initial",
                              {"battery", "place", "vertical_mode"});
        !keys) {
      return Unexpected(keys.error());
    }
    if (initial["battery"].IsDefined()) {
      auto battery = ReadNumber(source, initial["battery"], "initial.battery");
      if (!battery) {
        return Unexpected(battery.error());
      }
      if (*battery < 0.0 || *battery > 100.0) {
        return FieldError(source, initial["battery"], "initial.battery",
                          "a percentage in [0, 100]");
      }
      scenario.initial.battery = *battery;
    }
    if (initial["place"].IsDefined()) {
      auto place = ReadString(source, initial["place"], "initial.place");
      if (!place) {
        return Unexpected(place.error());
      }
      scenario.initial.place = *place;
    }
    if (initial["vertical_mode"].IsDefined()) {
      auto mode =
          ReadString(source, initial["vertical_mode"], "initial.vertical_mode");
      if (!mode) {
        return Unexpected(mode.error());
      }
      const auto parsed = VerticalModeFromName(*mode);
      if (!parsed || (*parsed != VerticalMode::kSurface &&
                      *parsed != VerticalMode::kUnderwater)) {
        return FieldError(
            source, initial["vertical_mode"], "initial.vertical_mode",
            "expected surface or underwater, got '" + *mode + "'");
      }
      scenario.initial.vertical_mode = *parsed;
    }
  }

  const YAML::Node faults = root["faults"];
  if (faults.IsDefined() && !faults.IsNull()) {
    if (!faults.IsSequence()) {
      return FieldError(source, faults, "faults", "expected a list of faults");
    }
    for (std::size_t i = 0; i < faults.size(); ++i) {
      auto fault =
          FaultFromYaml(faults[i], source, "faults[" + std::to_string(i) + "]");
      if (!fault) {
        return Unexpected(fault.error());
      }
      scenario.faults.push_back(*fault);
    }
  }
  return scenario;
}

}  // namespace

std::string_view FaultName(FaultKind kind) {
  for (const auto& entry : kFaultNames) {
    if (entry.first == kind) {
      return entry.second;
    }
  }
  std::abort();
}

std::optional<FaultKind> FaultFromName(std::string_view name) {
  for (const auto& entry : kFaultNames) {
    if (entry.second == name) {
      return entry.first;
    }
  }
  return std::nullopt;
}

Expected<Scenario> ParseScenario(const std::string& text,
                                 const std::string& source) {
  auto root = yaml_fields::ParseDocument(text, source);
  if (!root) {
    return Unexpected(root.error());
  }
  return ScenarioFromYaml(*root, source);
}

Expected<Scenario> LoadScenario(const std::string& path) {
  auto root = yaml_fields::LoadDocument(path);
  if (!root) {
    return Unexpected(root.error());
  }
  return ScenarioFromYaml(*root, path);
}

}  // namespace nmr_deliberation::sim

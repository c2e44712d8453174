#include "nmr_deliberation/sim/vehicle_config.h"

#include <string_view>

#include "yaml_fields.h"

namespace nmr_deliberation::sim {

namespace {

struct Field {
  std::string_view name;
  double VehicleConfig::*member;
  bool may_be_zero;  // drains may be zero; speeds and distances may not
};

constexpr Field kFields[] = {
    {"cruise_speed", &VehicleConfig::cruise_speed, false},
    {"transect_speed", &VehicleConfig::transect_speed, false},
    {"dive_rate", &VehicleConfig::dive_rate, false},
    {"surface_rate", &VehicleConfig::surface_rate, false},
    {"float_rate", &VehicleConfig::float_rate, false},
    {"survey_depth", &VehicleConfig::survey_depth, false},
    {"surface_depth", &VehicleConfig::surface_depth, false},
    {"place_tolerance", &VehicleConfig::place_tolerance, false},
    {"usbl_min_depth", &VehicleConfig::usbl_min_depth, false},
    {"usbl_range", &VehicleConfig::usbl_range, false},
    {"gps_precision", &VehicleConfig::gps_precision, false},
    {"usbl_precision", &VehicleConfig::usbl_precision, false},
    {"precision_growth", &VehicleConfig::precision_growth, true},
    {"initial_precision", &VehicleConfig::initial_precision, false},
    {"localization_threshold", &VehicleConfig::localization_threshold, false},
    {"battery_initial", &VehicleConfig::battery_initial, false},
    {"drain_per_metre", &VehicleConfig::drain_per_metre, true},
    {"drain_per_second", &VehicleConfig::drain_per_second, true},
    {"camera_drain_per_second", &VehicleConfig::camera_drain_per_second, true},
    {"camera_switch_time", &VehicleConfig::camera_switch_time, true},
};

Expected<VehicleConfig> FromYaml(const YAML::Node& root,
                                 const std::string& source) {
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (const Field& field : kFields) {
      known = known || field.name == key;
    }
    if (!known) {
      return yaml_fields::FieldError(source, entry.first, key,
                                     "unknown vehicle parameter");
    }
  }
  VehicleConfig config;
  for (const Field& field : kFields) {
    const YAML::Node node = root[std::string(field.name)];
    if (!node.IsDefined()) {
      return yaml_fields::FieldError(source, root, field.name,
                                     "missing vehicle parameter");
    }
    auto value = yaml_fields::ReadNumber(source, node, field.name);
    if (!value) {
      return Unexpected(value.error());
    }
    if (*value < 0.0 || (*value == 0.0 && !field.may_be_zero)) {
      return yaml_fields::FieldError(
          source, node, field.name,
          field.may_be_zero ? "must not be negative" : "must be positive");
    }
    config.*field.member = *value;
  }
  if (config.battery_initial > 100.0) {
    return yaml_fields::FieldError(source, root["battery_initial"],
                                   "battery_initial",
                                   "a percentage cannot exceed 100");
  }
  if (config.surface_depth >= config.usbl_min_depth ||
      config.usbl_min_depth >= config.survey_depth) {
    return yaml_fields::FieldError(
        source, root["usbl_min_depth"], "usbl_min_depth",
        "need surface_depth < usbl_min_depth < survey_depth");
  }
  if (config.gps_precision >= config.localization_threshold ||
      config.usbl_precision >= config.localization_threshold) {
    return yaml_fields::FieldError(
        source, root["localization_threshold"], "localization_threshold",
        "must exceed gps_precision and usbl_precision");
  }
  return config;
}

}  // namespace

Expected<VehicleConfig> ParseVehicleConfig(const std::string& text,
                                           const std::string& source) {
  auto root = yaml_fields::ParseDocument(text, source);
  if (!root) {
    return Unexpected(root.error());
  }
  return FromYaml(*root, source);
}

Expected<VehicleConfig> LoadVehicleConfig(const std::string& path) {
  auto root = yaml_fields::LoadDocument(path);
  if (!root) {
    return Unexpected(root.error());
  }
  return FromYaml(*root, path);
}

}  // namespace nmr_deliberation::sim

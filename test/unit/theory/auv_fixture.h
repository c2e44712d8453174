// What the AUV theory tests share: one engine per process holding the
// shipped theory (rules/auv/*.pl in file-name order, as the decision node
// loads it), the mission facts of config/missions/two_transects.yaml, and a
// builder of observation cases in the W_obs vocabulary of
// doc/skill_layer_contract.md.
#ifndef NMR_DELIBERATION_TEST_UNIT_THEORY_AUV_FIXTURE_H_
#define NMR_DELIBERATION_TEST_UNIT_THEORY_AUV_FIXTURE_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::theory_testing {

inline const char* kRulesDir = NMR_SOURCE_DIR "/rules/auv";
inline const char* kDomainFile = NMR_SOURCE_DIR "/pddl/auv_domain.pddl";
inline const char* kMissionFile =
    NMR_SOURCE_DIR "/config/missions/two_transects.yaml";

// The .pl files of rules/auv, sorted by name (the node's load order).
inline std::vector<std::string> TheoryFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kRulesDir)) {
    if (entry.path().extension() == ".pl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline void Die(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

// The process's engine with the AUV theory loaded, and what loading said.
struct LoadedTheory {
  std::unique_ptr<reasoning::Engine> engine;
  reasoning::TheoryInfo info;
};

inline LoadedTheory& Theory() {
  static LoadedTheory theory = [] {
    reasoning::EngineOptions options;
    options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
    auto created = reasoning::Engine::Create(options);
    if (!created) Die("cannot create the engine: " + ToString(created.error()));
    LoadedTheory loaded;
    loaded.engine = std::move(created).value();
    auto info = loaded.engine->LoadTheory(TheoryFiles());
    if (!info) Die("cannot load rules/auv: " + ToString(info.error()));
    loaded.info = *info;
    return loaded;
  }();
  return theory;
}

inline const decision::Mission& TwoTransects() {
  static const decision::Mission mission = [] {
    auto loaded = decision::LoadMission(kMissionFile);
    if (!loaded) Die("cannot load the mission: " + ToString(loaded.error()));
    return *loaded;
  }();
  return mission;
}

// The resource states of a nominal vehicle at home at the surface, in the
// contract's order.
inline const std::vector<std::pair<std::string, std::string>>&
NominalResources() {
  static const std::vector<std::pair<std::string, std::string>> resources = {
      {"gps", "captured"},
      {"usbl", "not_captured"},
      {"localization", "precise"},
      {"camera", "off"},
      {"vertical_mode", "surface"},
      {"motors", "idle"},
      {"temperature_sensor", "ok"},
      {"pressure_sensor", "ok"},
      {"leak_sensor", "ok"},
      {"water_ingress", "dry"},
      {"place", "home"}};
  return resources;
}

// One observation case: the resource states the skill layer publishes (a
// nominal vehicle at home at the surface unless changed), the battery, and
// any other literal (was/2, skill/2, succeeded/1, failed/1, next_action/1,
// decision_failure/1). The mission facts are always added.
class Obs {
 public:
  Obs() = default;

  Obs& Set(const std::string& resource, const std::string& state) {
    resources_[resource] = state;
    return *this;
  }
  // The resource is stale: absent from W_obs.
  Obs& Stale(const std::string& resource) {
    resources_.erase(resource);
    return *this;
  }
  Obs& Battery(double percent) {
    battery_ = percent;
    has_battery_ = true;
    return *this;
  }
  Obs& NoData() {
    has_battery_ = false;
    return *this;
  }
  Obs& Add(const std::string& literal) {
    extra_.push_back(literal);
    return *this;
  }
  // Underwater with the USBL, as during the survey.
  Obs& Underwater() {
    return Set("vertical_mode", "underwater")
        .Set("gps", "not_captured")
        .Set("usbl", "captured")
        .Add("was(usbl,captured)");
  }
  Obs& At(const std::string& place) { return Set("place", place); }
  // No resource, no datum: what W_obs holds when the skill layer is silent.
  Obs& Silent() {
    resources_.clear();
    has_battery_ = false;
    return *this;
  }

  std::vector<std::string> Literals() const {
    std::vector<std::string> literals;
    for (const auto& [resource, state] : resources_) {
      literals.push_back("resource(" + resource + "," + state + ")");
    }
    if (has_battery_) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "data(battery,%g)", battery_);
      literals.push_back(buffer);
    }
    literals.insert(literals.end(), extra_.begin(), extra_.end());
    const auto facts = TwoTransects().Facts();
    literals.insert(literals.end(), facts.begin(), facts.end());
    return literals;
  }

 private:
  std::map<std::string, std::string> resources_{NominalResources().begin(),
                                                NominalResources().end()};
  double battery_ = 100.0;
  bool has_battery_ = true;
  std::vector<std::string> extra_{"was(gps,captured)"};
};

// The priority extension of `literals`; a failure or an inconsistent
// Cl(W_obs) is a test failure (reported, and an empty extension returned).
inline reasoning::Extension ExtensionOf(
    const std::vector<std::string>& literals) {
  reasoning::Engine& engine = *Theory().engine;
  auto set = engine.SetObservations(literals);
  EXPECT_TRUE(set.ok()) << (set.ok() ? "" : ToString(set.error()));
  if (!set.ok()) return {};
  auto result = engine.ComputeExtension();
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : ToString(result.error()));
  if (!result.ok()) return {};
  EXPECT_FALSE(result->inconsistency.has_value())
      << "inconsistent: " << result->inconsistency->positive.literal << " ("
      << result->inconsistency->positive.rule << ") against "
      << result->inconsistency->negative.literal << " ("
      << result->inconsistency->negative.rule << ")";
  return result->extension;
}

inline reasoning::Extension ExtensionOf(const Obs& obs) {
  return ExtensionOf(obs.Literals());
}

inline std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : " ") + item;
  return out;
}

}  // namespace nmr_deliberation::theory_testing

#endif  // NMR_DELIBERATION_TEST_UNIT_THEORY_AUV_FIXTURE_H_

// The skill node's pure parts: parameter validation and message conversion
// (no roscore needed).
#include "nmr_deliberation/node/auv_sim_node.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace nmr_deliberation::node {
namespace {

using Parameters = std::map<std::string, XmlRpc::XmlRpcValue>;

TEST(AuvSimOptionsTest, DefaultsComeFromThePackage) {
  auto options = AuvSimOptionsFromParameters({}, "/pkg");
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->mission, "/pkg/config/missions/two_transects.yaml");
  EXPECT_EQ(options->vehicle, "/pkg/config/auv_sim.yaml");
  EXPECT_EQ(options->scenario, "");
  EXPECT_DOUBLE_EQ(options->time_scale, 1.0);
  EXPECT_DOUBLE_EQ(options->step, 0.05);
  EXPECT_DOUBLE_EQ(options->publish_period, 0.2);
  EXPECT_TRUE(options->publish_clock);
}

TEST(AuvSimOptionsTest, ReadsEveryParameter) {
  Parameters parameters;
  parameters["mission"] = std::string("m.yaml");
  parameters["scenario"] = std::string("s.yaml");
  parameters["vehicle"] = std::string("v.yaml");
  parameters["time_scale"] = 20;  // an integer is a number too
  parameters["step"] = 0.1;
  parameters["publish_period"] = 0.5;
  parameters["publish_clock"] = false;
  auto options = AuvSimOptionsFromParameters(parameters, "");
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->mission, "m.yaml");
  EXPECT_EQ(options->scenario, "s.yaml");
  EXPECT_EQ(options->vehicle, "v.yaml");
  EXPECT_DOUBLE_EQ(options->time_scale, 20.0);
  EXPECT_DOUBLE_EQ(options->step, 0.1);
  EXPECT_DOUBLE_EQ(options->publish_period, 0.5);
  EXPECT_FALSE(options->publish_clock);
}

// config/auv_sim_node.yaml, which sim.launch loads, holds the node's
// defaults, and every parameter it documents (set or commented out) is one
// the node knows.
TEST(AuvSimOptionsTest, ShippedTemplateHoldsTheDefaults) {
  const std::string path = NMR_SOURCE_DIR "/config/auv_sim_node.yaml";
  Parameters parameters;
  for (const auto& entry : YAML::LoadFile(path)) {
    const std::string name = entry.first.as<std::string>();
    const std::string text = entry.second.as<std::string>();
    if (text == "true" || text == "false") {
      parameters[name] = text == "true";
    } else {
      parameters[name] = entry.second.as<double>();
    }
  }
  EXPECT_EQ(parameters.size(), 4u);
  auto options = AuvSimOptionsFromParameters(parameters, "/pkg");
  ASSERT_TRUE(options.ok()) << path << ": " << options.error().message;
  const AuvSimNodeOptions defaults;
  EXPECT_DOUBLE_EQ(options->time_scale, defaults.time_scale);
  EXPECT_DOUBLE_EQ(options->step, defaults.step);
  EXPECT_DOUBLE_EQ(options->publish_period, defaults.publish_period);
  EXPECT_EQ(options->publish_clock, defaults.publish_clock);

  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  const std::string content = text.str();
  const std::regex commented("^# ([a-z_]+): /path", std::regex::multiline);
  int paths = 0;
  for (std::sregex_iterator it(content.begin(), content.end(), commented), end;
       it != end; ++it) {
    Parameters one;
    one[(*it)[1].str()] = std::string("/some/file.yaml");
    auto known = AuvSimOptionsFromParameters(one, "/pkg");
    EXPECT_TRUE(known.ok()) << (*it)[1].str() << ": " << known.error().message;
    ++paths;
  }
  EXPECT_EQ(paths, 3);
}

TEST(AuvSimOptionsTest, RefusesUnknownWrongTypedAndOutOfRange) {
  auto error_of = [](const std::string& name,
                     const XmlRpc::XmlRpcValue& value) {
    Parameters parameters;
    parameters[name] = value;
    auto options = AuvSimOptionsFromParameters(parameters, "/pkg");
    return options.ok() ? std::string() : options.error().message;
  };
  EXPECT_EQ(error_of("speed", 2.0),
            "~speed: unknown parameter (expected mission, scenario, vehicle, "
            "time_scale, step, publish_period, publish_clock)");
  EXPECT_EQ(error_of("publish_clock", std::string("no")),
            "~publish_clock: expected a boolean, got a string");
  EXPECT_EQ(error_of("time_scale", std::string("fast")),
            "~time_scale: expected a number, got a string");
  EXPECT_EQ(error_of("mission", 3),
            "~mission: expected a path (string), got "
            "an integer");
  EXPECT_EQ(error_of("step", 0.0).rfind("~step: must be a positive", 0), 0u);
  EXPECT_EQ(error_of("step", 2.0).rfind("~step: must not exceed", 0), 0u);
  EXPECT_EQ(error_of("time_scale", -1.0).rfind("~time_scale: must be", 0), 0u);
  auto no_package = AuvSimOptionsFromParameters({}, "");
  ASSERT_FALSE(no_package.ok());
  EXPECT_EQ(no_package.error().message,
            "~mission: required (path of a mission file)");
}

TEST(AuvSimConversionTest, MessagesCarryTheSimulatorsValues) {
  const auto resources =
      ToResourceStatesMsg({{"gps", "captured"}, {"place", "home"}}, 12.5);
  EXPECT_EQ(resources.header.stamp, ros::Time(12, 500000000));
  ASSERT_EQ(resources.resources.size(), 2u);
  EXPECT_EQ(resources.resources[1].name, "place");
  EXPECT_EQ(resources.resources[1].state, "home");

  const auto data = ToDataValuesMsg(
      {{"position", {1.0, 2.0, 3.0}}, {"battery", {80.0}}}, 3.0);
  ASSERT_EQ(data.data.size(), 2u);
  EXPECT_EQ(data.data[0].values, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(data.header.stamp, ros::Time(3, 0));

  sim::SkillStatusEvent event{sim::SkillCall{7, "move_to", {"home", "boat"}},
                              sim::SkillStatus::kFailure,
                              "move_to(home,boat): motors are in failure",
                              4.25};
  const auto status = ToSkillStatusMsg(event);
  EXPECT_EQ(status.id, 7u);
  EXPECT_EQ(status.skill, "move_to");
  EXPECT_EQ(status.args, (std::vector<std::string>{"home", "boat"}));
  EXPECT_EQ(status.status, SkillStatus::FAILURE);
  EXPECT_EQ(status.reason, event.reason);
  EXPECT_EQ(status.header.stamp, ros::Time(4, 250000000));
  event.status = sim::SkillStatus::kInterrupted;
  EXPECT_EQ(ToSkillStatusMsg(event).status, SkillStatus::INTERRUPTED);
  event.status = sim::SkillStatus::kRunning;
  EXPECT_EQ(ToSkillStatusMsg(event).status, SkillStatus::RUNNING);
  event.status = sim::SkillStatus::kSuccess;
  EXPECT_EQ(ToSkillStatusMsg(event).status, SkillStatus::SUCCESS);

  SkillTrigger trigger;
  trigger.id = 9;
  trigger.skill = "do_transect";
  trigger.args = {"t1_start", "t1_end"};
  const sim::SkillCall call = FromSkillTriggerMsg(trigger);
  EXPECT_EQ(call.id, 9u);
  EXPECT_EQ(sim::SkillTerm(call), "do_transect(t1_start,t1_end)");

  EXPECT_EQ(ToClockMsg(1250.5).clock, ros::Time(1250, 500000000));
}

TEST(AuvSimBuildTest, BuildsFromTheShippedFilesAndNamesABadOne) {
  AuvSimNodeOptions options;
  const std::string config = std::string(NMR_SOURCE_DIR) + "/config";
  options.mission = config + "/missions/two_transects.yaml";
  options.vehicle = config + "/auv_sim.yaml";
  options.scenario = config + "/scenarios/paper_run.yaml";
  auto simulator = BuildSimulator(options);
  ASSERT_TRUE(simulator.ok()) << simulator.error().message;
  EXPECT_EQ(simulator->mission().name, "two_transects");
  options.scenario = config + "/scenarios/no_such_scenario.yaml";
  auto missing = BuildSimulator(options);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no_such_scenario.yaml"),
            std::string::npos);
}

}  // namespace
}  // namespace nmr_deliberation::node

// Message conversion of the decision node: no master, no node handle.
#include "nmr_deliberation/node/msg_conversion.h"

#include <gtest/gtest.h>

#include "nmr_deliberation/decision/deliberation.h"
#include "nmr_deliberation/node/parameters.h"

namespace nmr_deliberation::node {
namespace {

TEST(MsgConversionTest, ResourcesAndDataUseTheHeaderStampOrTheReceiptTime) {
  decision::ObservationStore store;
  ResourceStates resources;
  resources.header.stamp = ros::Time(10.0);
  ResourceState gps;
  gps.name = "gps";
  gps.state = "captured";
  resources.resources.push_back(gps);
  ASSERT_TRUE(AddToStore(resources, ros::Time(50.0), store).ok());
  DataValues data;  // stamp left zero: the receipt time counts
  DataValue battery;
  battery.name = "battery";
  battery.values = {75.0};
  data.data.push_back(battery);
  ASSERT_TRUE(AddToStore(data, ros::Time(12.0), store).ok());
  EXPECT_EQ(
      store.Literals(12.5, 3.0),
      (std::vector<std::string>{"resource(gps,captured)", "data(battery,75.0)",
                                "was(gps,captured)"}));
  EXPECT_EQ(
      store.Literals(13.5, 3.0),
      (std::vector<std::string>{"data(battery,75.0)", "was(gps,captured)"}));
}

TEST(MsgConversionTest, SkillStatuses) {
  decision::ObservationStore store;
  SkillStatus status;
  status.id = 3;
  status.skill = "move_to";
  status.args = {"home", "t1_start"};
  status.status = SkillStatus::FAILURE;
  status.reason = "motors failed";
  // A status of a trigger this node never sent is not stored.
  EXPECT_EQ(*AddToStore(status, store), decision::StatusUse::kNotSent);
  EXPECT_FALSE(store.LatestSkill().has_value());
  store.RecordTrigger(3, decision::SkillCall{"move_to", {"home", "t1_start"}},
                      1.0);
  EXPECT_EQ(*AddToStore(status, store), decision::StatusUse::kStored);
  ASSERT_TRUE(store.LatestSkill().has_value());
  EXPECT_EQ(store.LatestSkill()->reason, "motors failed");
  EXPECT_EQ(store.LatestSkill()->state, decision::SkillState::kFailure);
  status.id = 4;
  status.status = 0;  // not a SkillStatus constant
  EXPECT_FALSE(AddToStore(status, store)->has_value());
  EXPECT_EQ(store.LatestSkill()->id, 3u);
  EXPECT_EQ(ToSkillState(SkillStatus::RUNNING), decision::SkillState::kRunning);
  EXPECT_EQ(ToSkillState(SkillStatus::SUCCESS), decision::SkillState::kSuccess);
  EXPECT_EQ(ToSkillState(SkillStatus::INTERRUPTED),
            decision::SkillState::kInterrupted);
}

// A stray byte in any string field: the whole message is dropped, naming
// the field, and W_obs stays what it was (SWI-Prolog could not be given it).
TEST(MsgConversionTest, MessagesWithTextThatIsNotUtf8AreNotStored) {
  decision::ObservationStore store;
  DataValues data;
  data.header.stamp = ros::Time(1.0);
  DataValue battery;
  battery.name = "battery";
  battery.values = {75.0};
  DataValue corrupt;
  corrupt.name =
      "dep\xff"
      "t";
  corrupt.values = {2.0};
  data.data = {battery, corrupt};
  auto data_use = AddToStore(data, ros::Time(1.0), store);
  ASSERT_FALSE(data_use.ok());
  EXPECT_EQ(data_use.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(data_use.error().message,
            "data[1].name: not UTF-8 text (byte 0xff at column 4)");

  ResourceStates resources;
  resources.header.stamp = ros::Time(1.0);
  ResourceState gps;
  gps.name = "gps";
  gps.state = "captured";
  ResourceState place;
  place.name = "place";
  place.state = "h\xc3ome";  // a lead byte without its continuation
  resources.resources = {gps, place};
  auto resource_use = AddToStore(resources, ros::Time(1.0), store);
  ASSERT_FALSE(resource_use.ok());
  EXPECT_EQ(resource_use.error().message,
            "resources[1].state: not UTF-8 text (byte 0xc3 at column 2)");
  EXPECT_TRUE(store.Literals(1.0, 3.0).empty());
  EXPECT_FALSE(store.HasReceived());

  store.RecordTrigger(3, decision::SkillCall{"move_to", {"home", "t1_start"}},
                      1.0);
  SkillStatus status;
  status.id = 3;
  status.skill = "move_to";
  status.args = {"home", "t1_start"};
  status.status = SkillStatus::FAILURE;
  status.reason = "motor \xe2\x28 failed";
  auto status_use = AddToStore(status, store);
  ASSERT_FALSE(status_use.ok());
  EXPECT_EQ(status_use.error().message,
            "reason: not UTF-8 text (byte 0xe2 at column 7)");
  status.reason = "";
  status.args[1] = "t1\x80";
  status_use = AddToStore(status, store);
  ASSERT_FALSE(status_use.ok());
  EXPECT_EQ(status_use.error().message,
            "args[1]: not UTF-8 text (byte 0x80 at column 3)");
  ASSERT_TRUE(store.LatestSkill().has_value());
  EXPECT_FALSE(store.LatestSkill()->state.has_value());

  // UTF-8 beyond ASCII is text like any other.
  battery.name = "batter\xc3\xa9";
  data.data = {battery};
  EXPECT_TRUE(AddToStore(data, ros::Time(1.0), store).ok());
}

TEST(MsgConversionTest, DecisionAndTrigger) {
  decision::Decision d;
  d.cycle = 9;
  d.stamp = 42.25;
  d.observations = {"resource(place,home)"};
  d.blocked_defaults = {{"d", "c", "~c", "w"}};
  d.outcome = decision::Outcome::kPlan;
  d.action = "move_to";
  d.action_args = {"home", "t1_start"};
  d.fallback_cause = "";
  d.trigger_id = 5;
  d.planning_ms = 3.5;
  d.total_ms = 4.0;
  d.inferences = 77;
  d.rules_hash = "abc";
  const nmr_deliberation::Decision msg = ToMsg(d);
  EXPECT_EQ(msg.header.stamp.toSec(), 42.25);
  EXPECT_EQ(msg.cycle, 9u);
  EXPECT_EQ(msg.observations, d.observations);
  ASSERT_EQ(msg.blocked_defaults.size(), 1u);
  EXPECT_EQ(msg.blocked_defaults[0].blocking_literal, "~c");
  EXPECT_EQ(msg.blocked_defaults[0].blocking_rule, "w");
  EXPECT_EQ(msg.outcome, nmr_deliberation::Decision::OUTCOME_PLAN);
  EXPECT_EQ(msg.action_args, d.action_args);
  EXPECT_EQ(msg.trigger_id, 5u);
  EXPECT_EQ(msg.planning_ms, 3.5);
  EXPECT_EQ(msg.total_ms, 4.0);
  EXPECT_EQ(msg.inferences, 77);
  EXPECT_EQ(msg.rules_hash, "abc");
  const SkillTrigger trigger = ToTrigger(d, ros::Time(42.25));
  EXPECT_EQ(trigger.id, 5u);
  EXPECT_EQ(trigger.skill, "move_to");
  EXPECT_EQ(trigger.args, d.action_args);
  EXPECT_EQ(trigger.header.stamp.toSec(), 42.25);
}

TEST(MsgConversionTest, TheCoreOutcomesAreTheMessageConstants) {
  const std::vector<std::pair<decision::Outcome, std::string>> outcomes = {
      {decision::Outcome::kSafety, nmr_deliberation::Decision::OUTCOME_SAFETY},
      {decision::Outcome::kPlan, nmr_deliberation::Decision::OUTCOME_PLAN},
      {decision::Outcome::kOverride,
       nmr_deliberation::Decision::OUTCOME_OVERRIDE},
      {decision::Outcome::kFallback,
       nmr_deliberation::Decision::OUTCOME_FALLBACK},
      {decision::Outcome::kContinue,
       nmr_deliberation::Decision::OUTCOME_CONTINUE},
      {decision::Outcome::kMissionComplete,
       nmr_deliberation::Decision::OUTCOME_MISSION_COMPLETE}};
  for (const auto& [outcome, constant] : outcomes) {
    EXPECT_EQ(decision::OutcomeName(outcome), constant);
    EXPECT_EQ(decision::OutcomeFromName(constant), outcome) << constant;
  }
  EXPECT_FALSE(decision::OutcomeFromName("").has_value());
  EXPECT_FALSE(decision::OutcomeFromName("Plan").has_value());
}

TEST(ParametersTest, ThePackageDefaultsAndTheShippedConfigAreValid) {
  const decision::Options defaults = decision::DefaultOptions(NMR_SOURCE_DIR);
  EXPECT_EQ(defaults.rules_dir, NMR_SOURCE_DIR "/rules/auv");
  EXPECT_EQ(defaults.planner_command, "ffplan -o {domain} -f {problem}");
  // config/decision_node.yaml's values, as rosparam loads them.
  const decision::ParameterMap shipped = {
      {"rate", 1.0},
      {"planner_command", std::string("ffplan -o {domain} -f {problem}")},
      {"planner_timeout", 1.0},
      {"max_observation_age", 3.0},
      {"status_timeout", 3.0},
      {"trace_file", std::string("")},
      {"diagnostics_window", 60},
      {"trace_max_size", 100.0},
      {"clock_timeout", 3.0},
      {"fallback_error_cycles", 5}};
  auto options =
      decision::OptionsFromParameters(shipped, defaults, "/bin/true");
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_EQ(options->planner_argv.front(), "/bin/true");
  EXPECT_EQ(options->contract, NMR_SOURCE_DIR "/config/contract/auv.yaml");
}

TEST(ParametersTest, TheContractNamesTheResourcesTheStoreAccepts) {
  auto known = decision::LoadKnownResources(
      NMR_SOURCE_DIR "/config/contract/auv.yaml", {"home", "t1_start"});
  ASSERT_TRUE(known.ok()) << known.error().message;
  EXPECT_EQ(known->states.size(), 11u);
  decision::ObservationStore store;
  store.SetKnownResources(*known);
  ResourceStates msg;
  for (const auto& [name, state] :
       std::vector<std::pair<std::string, std::string>>{
           {"gps", "captured"},
           {"place", "t1_start"},
           {"sonar", "on"},
           {"Gps X", "captured"},
           {"camera", "smoke"},
           {"place", "atlantis"}}) {
    ResourceState resource;
    resource.name = name;
    resource.state = state;
    msg.resources.push_back(resource);
  }
  msg.header.stamp = ros::Time(1.0);
  const auto stored = AddToStore(msg, ros::Time(1.0), store);
  ASSERT_TRUE(stored.ok()) << stored.error().message;
  const std::vector<RefusedResource>& refused = *stored;
  ASSERT_EQ(refused.size(), 4u);
  EXPECT_EQ(refused[0].name, "sonar");
  EXPECT_EQ(refused[0].use, decision::ResourceUse::kUnknownName);
  EXPECT_EQ(refused[1].name, "Gps X");
  EXPECT_EQ(refused[2].use, decision::ResourceUse::kUnknownState);
  EXPECT_EQ(refused[3].state, "atlantis");
  EXPECT_EQ(refused[3].use, decision::ResourceUse::kUnknownState);
  // The place left W_obs with its unknown state; what it was stays.
  EXPECT_EQ(
      store.Literals(1.0, 3.0),
      (std::vector<std::string>{"resource(gps,captured)", "was(gps,captured)",
                                "was(place,t1_start)"}));

  auto none = decision::LoadKnownResources("", {});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->states.empty());
  auto missing = decision::LoadKnownResources("/nonexistent/auv.yaml", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/auv.yaml"),
            std::string::npos)
      << missing.error().message;
}

}  // namespace
}  // namespace nmr_deliberation::node

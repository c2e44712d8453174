// The contract file: the shipped one loads with every part the README
// describes; a malformed one is refused naming the file, the line and the
// field.
#include "nmr_deliberation/contract/contract.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace nmr_deliberation::contract {
namespace {

const std::string kShipped =
    std::string(NMR_SOURCE_DIR) + "/config/contract/auv.yaml";

constexpr const char* kSmall = R"(name: small
resources:
  gps:
    states: [captured, not_captured]
    meaning: a fix
  place:
    states: [in_transit]
    waypoints: true
    meaning: where
data:
  battery:
    unit: percent
    min: 0
    max: 100
    meaning: charge
skills:
  dive:
    parameters: []
    meaning: down
skill_statuses: [running, success]
decision_failure_causes: [unsolvable]
literals:
  - form: resource(R, S)
    produced_by: observation
    args: [resource, state]
    meaning: latest state
)";

std::string ErrorOf(const std::string& text) {
  auto contract = ParseContract(text, "c.yaml");
  return contract.ok() ? "" : contract.error().message;
}

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in the fixture";
    return text;
  }
  return text.replace(at, from.size(), to);
}

TEST(ContractTest, ParsesEveryPart) {
  auto contract = ParseContract(kSmall, "c.yaml");
  ASSERT_TRUE(contract.ok()) << contract.error().message;
  EXPECT_EQ(contract->name, "small");
  ASSERT_NE(contract->FindResource("gps"), nullptr);
  EXPECT_TRUE(contract->FindResource("gps")->HasState("not_captured"));
  EXPECT_FALSE(contract->FindResource("gps")->HasState("captued"));
  EXPECT_TRUE(contract->FindResource("place")->waypoints);
  EXPECT_EQ(contract->FindResource("gps")->line, 3);
  const Datum* battery = contract->FindDatum("battery");
  ASSERT_NE(battery, nullptr);
  EXPECT_EQ(battery->size(), 1u);
  EXPECT_EQ(*battery->max, 100.0);
  ASSERT_NE(contract->FindSkill("dive"), nullptr);
  EXPECT_TRUE(contract->FindSkill("dive")->parameters.empty());
  const LiteralForm* resource = contract->FindLiteral("resource", 2);
  ASSERT_NE(resource, nullptr);
  EXPECT_EQ(resource->producer, Producer::kObservation);
  EXPECT_EQ(resource->args[1], ArgKind::kState);
  EXPECT_EQ(contract->FindLiteral("resource", 3), nullptr);
  EXPECT_EQ(resource->cases, Cases::kAnySubset);  // an observation's default
}

TEST(ContractTest, CasesOfALiteralForm) {
  auto contract = ParseContract(
      Replace(
          kSmall, "    args: [resource, state]\n",
          "    args: [resource, state]\n    cases: one_per_first_argument\n"),
      "c.yaml");
  ASSERT_TRUE(contract.ok()) << contract.error().message;
  EXPECT_EQ(contract->FindLiteral("resource", 2)->cases,
            Cases::kOnePerFirstArgument);
  EXPECT_EQ(ErrorOf(Replace(kSmall, "    args: [resource, state]\n",
                            "    args: [resource, state]\n    cases: many\n")),
            "c.yaml:26: literals.cases: 'many' is not one of fixed, "
            "one_per_first_argument, at_most_one, any_subset, "
            "one_per_request");
  auto shipped = LoadContract(kShipped);
  ASSERT_TRUE(shipped.ok()) << shipped.error().message;
  EXPECT_EQ(shipped->FindLiteral("resource", 2)->cases,
            Cases::kOnePerFirstArgument);
  EXPECT_EQ(shipped->FindLiteral("was", 2)->cases, Cases::kAnySubset);
  EXPECT_EQ(shipped->FindLiteral("skill", 2)->cases, Cases::kAtMostOne);
  EXPECT_EQ(shipped->FindLiteral("next_action", 1)->cases,
            Cases::kOnePerRequest);
  EXPECT_EQ(shipped->FindLiteral("waypoint", 1)->cases, Cases::kFixed);
}

TEST(ContractTest, ShippedContractHoldsTheReadmeTables) {
  auto contract = LoadContract(kShipped);
  ASSERT_TRUE(contract.ok()) << contract.error().message;
  EXPECT_EQ(contract->resources.size(), 11u);
  EXPECT_EQ(contract->data.size(), 3u);
  EXPECT_EQ(contract->FindDatum("position")->size(), 3u);
  EXPECT_EQ(contract->skills.size(), 10u);
  EXPECT_EQ(contract->FindSkill("move_to")->parameters.size(), 2u);
  EXPECT_EQ(contract->decision_failure_causes.size(), 7u);
  for (auto [name, arity] : {std::pair<const char*, std::size_t>{"resource", 2},
                             {"was", 2},
                             {"data", 2},
                             {"data", 4},
                             {"skill", 2},
                             {"succeeded", 1},
                             {"failed", 1}}) {
    const LiteralForm* form = contract->FindLiteral(name, arity);
    ASSERT_NE(form, nullptr) << name << "/" << arity;
    EXPECT_EQ(form->producer, Producer::kObservation) << name;
  }
  for (auto [name, arity] : {std::pair<const char*, std::size_t>{"waypoint", 1},
                             {"transect", 2},
                             {"waypoint_at", 4}}) {
    ASSERT_NE(contract->FindLiteral(name, arity), nullptr) << name;
    EXPECT_EQ(contract->FindLiteral(name, arity)->producer, Producer::kMission);
  }
  EXPECT_EQ(contract->FindLiteral("next_action", 1)->producer,
            Producer::kCycleAdds);
  EXPECT_EQ(contract->FindLiteral("decision_failure", 1)->producer,
            Producer::kCycleAdds);
  EXPECT_EQ(contract->FindLiteral("do_safe", 1)->producer,
            Producer::kCycleReads);
  EXPECT_EQ(contract->FindLiteral("goal", 1)->producer, Producer::kCycleReads);
}

TEST(ContractTest, UnknownKeyNamesFileLineAndField) {
  EXPECT_EQ(ErrorOf(Replace(kSmall, "    meaning: a fix\n",
                            "    meaning: a fix\n    colour: red\n")),
            "c.yaml:6: resources.gps.colour: unknown key (expected one of: "
            "states, waypoints, meaning)");
  EXPECT_EQ(ErrorOf(std::string(kSmall) + "extra: 1\n"),
            "c.yaml:27: extra: unknown key (expected one of: name, "
            "resources, data, skills, skill_statuses, "
            "decision_failure_causes, literals)");
}

TEST(ContractTest, MalformedPartsNameTheirLine) {
  EXPECT_EQ(ErrorOf(Replace(kSmall, "[captured, not_captured]",
                            "[captured, captured]")),
            "c.yaml:4: resources.gps.states: 'captured' is listed twice");
  EXPECT_EQ(ErrorOf(Replace(kSmall, "    min: 0\n", "    min: 200\n")),
            "c.yaml:14: data.battery.max: is below min");
  EXPECT_EQ(
      ErrorOf(Replace(kSmall, "args: [resource, state]", "args: [resource]")),
      "c.yaml:25: literals.args: 1 kinds for the 2 arguments of "
      "resource(R, S)");
  EXPECT_EQ(ErrorOf(Replace(kSmall, "args: [resource, state]",
                            "args: [state, resource]")),
            "c.yaml:25: literals.args: state must follow a resource argument");
  EXPECT_EQ(ErrorOf(Replace(kSmall, "produced_by: observation",
                            "produced_by: robot")),
            "c.yaml:24: literals.produced_by: 'robot' is not one of "
            "observation, mission, cycle_adds, cycle_reads");
  EXPECT_EQ(
      ErrorOf(Replace(kSmall, "form: resource(R, S)", "form: Resource(R)")),
      "c.yaml:23: literals.form: 'Resource(R)' is not of the form "
      "name(Arg, ...)");
  EXPECT_EQ(ErrorOf(Replace(kSmall, "    meaning: down\n", "")),
            "c.yaml:18: skills.dive.meaning: missing string");
}

TEST(ContractTest, UnreadableFileIsAnIoError) {
  auto contract = LoadContract("/nonexistent/contract.yaml");
  ASSERT_FALSE(contract.ok());
  EXPECT_EQ(contract.error().code, ErrorCode::kIo);
  EXPECT_NE(contract.error().message.find("/nonexistent/contract.yaml"),
            std::string::npos);
}

}  // namespace
}  // namespace nmr_deliberation::contract

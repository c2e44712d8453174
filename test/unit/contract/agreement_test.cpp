// The contract file, the simulated AUV, the PDDL domain and the decision
// cycle agree: the same resources with the same states, the same data, the
// same skills (one PDDL action per skill, with as many parameters), the
// same statuses and failure causes.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/decision/decision.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/sim/auv_simulator.h"
#include "nmr_deliberation/sim/mission.h"
#include "nmr_deliberation/sim/resources.h"
#include "nmr_deliberation/sim/scenario.h"
#include "nmr_deliberation/sim/skill.h"
#include "nmr_deliberation/sim/skill_executor.h"
#include "nmr_deliberation/sim/vehicle_config.h"

namespace nmr_deliberation {
namespace {

const std::string kRoot = NMR_SOURCE_DIR;

contract::Contract Shipped() {
  auto contract = contract::LoadContract(kRoot + "/config/contract/auv.yaml");
  if (!contract.ok()) {
    ADD_FAILURE() << contract.error().message;
    return {};
  }
  return *contract;
}

template <typename State>
std::vector<std::string> Names(std::initializer_list<State> states) {
  std::vector<std::string> names;
  for (State state : states) names.emplace_back(sim::StateName(state));
  return names;
}

// Every state of each resource machine of the simulator.
std::vector<std::string> SimStates(sim::ResourceId id) {
  using namespace sim;
  switch (id) {
    case ResourceId::kGps:
    case ResourceId::kUsbl:
      return Names({CaptureState::kCaptured, CaptureState::kNotCaptured});
    case ResourceId::kLocalization:
      return Names(
          {LocalizationState::kPrecise, LocalizationState::kImprecise});
    case ResourceId::kCamera:
      return Names(
          {CameraState::kOff, CameraState::kOn, CameraState::kFailure});
    case ResourceId::kVerticalMode:
      return Names({VerticalMode::kSurface, VerticalMode::kDiving,
                    VerticalMode::kUnderwater, VerticalMode::kSurfacing});
    case ResourceId::kMotors:
      return Names(
          {MotorsState::kIdle, MotorsState::kRunning, MotorsState::kFailure});
    case ResourceId::kTemperatureSensor:
    case ResourceId::kPressureSensor:
    case ResourceId::kLeakSensor:
      return Names({SensorState::kOk, SensorState::kFailure});
    case ResourceId::kWaterIngress:
      return Names({WaterIngressState::kDry, WaterIngressState::kDetected});
    case ResourceId::kPlace:
      return {std::string(PlaceMachine::kInTransit)};
  }
  return {};
}

sim::AuvSimulator NominalSimulator() {
  auto mission =
      sim::LoadMission(kRoot + "/config/missions/two_transects.yaml");
  auto config = sim::LoadVehicleConfig(kRoot + "/config/auv_sim.yaml");
  auto scenario = sim::LoadScenario(kRoot + "/config/scenarios/nominal.yaml");
  if (!mission.ok() || !config.ok() || !scenario.ok()) std::abort();
  auto simulator = sim::AuvSimulator::Create(*mission, *config, *scenario);
  if (!simulator.ok()) std::abort();
  return std::move(*simulator);
}

TEST(ContractAgreementTest, SimulatorResourcesAndStates) {
  const contract::Contract contract = Shipped();
  ASSERT_EQ(contract.resources.size(), sim::kAllResources.size());
  for (std::size_t i = 0; i < sim::kAllResources.size(); ++i) {
    const sim::ResourceId id = sim::kAllResources[i];
    const contract::Resource& resource = contract.resources[i];
    EXPECT_EQ(resource.name, sim::ResourceName(id));
    EXPECT_EQ(resource.states, SimStates(id)) << resource.name;
    EXPECT_EQ(resource.waypoints, id == sim::ResourceId::kPlace)
        << resource.name;
  }
  // What the running simulator publishes is in the contract.
  const sim::AuvSimulator simulator = NominalSimulator();
  for (const auto& [name, state] : simulator.ResourceStates()) {
    const contract::Resource* resource = contract.FindResource(name);
    ASSERT_NE(resource, nullptr) << name;
    EXPECT_TRUE(resource->HasState(state) ||
                (resource->waypoints &&
                 simulator.mission().FindWaypoint(state) != nullptr))
        << name << " " << state;
  }
}

TEST(ContractAgreementTest, SimulatorData) {
  const contract::Contract contract = Shipped();
  const sim::AuvSimulator simulator = NominalSimulator();
  const auto data = simulator.Data();
  ASSERT_EQ(data.size(), contract.data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const contract::Datum& datum = contract.data[i];
    EXPECT_EQ(data[i].name, datum.name);
    EXPECT_EQ(data[i].values.size(), datum.size()) << datum.name;
    for (double value : data[i].values) {
      EXPECT_GE(value, datum.min.value_or(value)) << datum.name;
      EXPECT_LE(value, datum.max.value_or(value)) << datum.name;
    }
  }
  // data/2 carries one number, data/4 three: the contract has a form for
  // each size of datum it lists.
  for (const contract::Datum& datum : contract.data) {
    EXPECT_NE(contract.FindLiteral("data", datum.size() + 1), nullptr)
        << datum.name;
  }
}

TEST(ContractAgreementTest, SimulatorSkillsAndStatuses) {
  const contract::Contract contract = Shipped();
  const auto& skills = sim::SkillExecutor::Skills();
  ASSERT_EQ(skills.size(), contract.skills.size());
  for (std::size_t i = 0; i < skills.size(); ++i) {
    EXPECT_EQ(skills[i].name, contract.skills[i].name);
    EXPECT_EQ(skills[i].arity, contract.skills[i].parameters.size())
        << contract.skills[i].name;
  }
  // The executor knows each contract skill, with its arity and no other.
  sim::AuvSimulator simulator = NominalSimulator();
  sim::AuvState state{
      sim::Vehicle({0, 0, 0}),
      sim::Resources({"home"}, "home", sim::VerticalMode::kSurface)};
  std::vector<sim::SkillStatusEvent> events;
  sim::SkillContext context{simulator.mission(), simulator.config(), state, 0.0,
                            events};
  for (const contract::Skill& skill : contract.skills) {
    sim::SkillCall call{
        1, skill.name,
        std::vector<std::string>(skill.parameters.size(), "home")};
    const std::string failure =
        sim::SkillExecutor::PreconditionFailure(call, context);
    EXPECT_EQ(failure.find("unknown skill"), std::string::npos) << failure;
    EXPECT_EQ(failure.find(" takes "), std::string::npos) << failure;
    call.args.push_back("home");
    EXPECT_NE(
        sim::SkillExecutor::PreconditionFailure(call, context).find(" takes "),
        std::string::npos)
        << skill.name;
  }
  std::vector<std::string> statuses;
  for (auto status :
       {sim::SkillStatus::kRunning, sim::SkillStatus::kSuccess,
        sim::SkillStatus::kFailure, sim::SkillStatus::kInterrupted}) {
    statuses.emplace_back(sim::SkillStatusName(status));
  }
  EXPECT_EQ(statuses, contract.skill_statuses);
}

TEST(ContractAgreementTest, DomainActionsAreTheSkills) {
  const contract::Contract contract = Shipped();
  auto domain = planning::ParseDomainFile(kRoot + "/pddl/auv_domain.pddl");
  ASSERT_TRUE(domain.ok()) << domain.error().message;
  std::set<std::string> actions;
  for (const planning::Action& action : domain->actions) {
    actions.insert(action.name);
    const contract::Skill* skill = contract.FindSkill(action.name);
    ASSERT_NE(skill, nullptr) << "PDDL action " << action.name;
    EXPECT_EQ(action.parameters.size(), skill->parameters.size())
        << action.name;
    for (const planning::TypedName& parameter : action.parameters) {
      EXPECT_EQ(parameter.types, std::vector<std::string>{"waypoint"})
          << action.name << " " << parameter.name;
    }
  }
  for (const contract::Skill& skill : contract.skills) {
    EXPECT_EQ(actions.count(skill.name), 1u) << "skill " << skill.name;
  }
}

TEST(ContractAgreementTest, DecisionFailureCauses) {
  const contract::Contract contract = Shipped();
  std::vector<std::string> causes;
  for (decision::FailureCause cause : decision::kFailureCauses) {
    causes.emplace_back(decision::FailureCauseName(cause));
  }
  EXPECT_EQ(causes, contract.decision_failure_causes);
}

}  // namespace
}  // namespace nmr_deliberation

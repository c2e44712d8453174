#include "nmr_deliberation/node/auv_sim_node.h"

#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include <ros/package.h>

#include "nmr_deliberation/node/parameters.h"

namespace nmr_deliberation::node {

namespace {

constexpr const char* kNumberParams[] = {"time_scale", "step",
                                         "publish_period"};
constexpr const char* kPathParams[] = {"mission", "scenario", "vehicle"};

std::string TypeName(const XmlRpc::XmlRpcValue& value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a number";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a dictionary";
    default:
      return "a value of another type";
  }
}

Unexpected ParamError(const std::string& name, const std::string& what) {
  return Unexpected(ErrorCode::kInvalidArgument, "~" + name + ": " + what);
}

std::uint8_t ToStatusConstant(sim::SkillStatus status) {
  switch (status) {
    case sim::SkillStatus::kRunning:
      return SkillStatus::RUNNING;
    case sim::SkillStatus::kSuccess:
      return SkillStatus::SUCCESS;
    case sim::SkillStatus::kFailure:
      return SkillStatus::FAILURE;
    case sim::SkillStatus::kInterrupted:
      return SkillStatus::INTERRUPTED;
  }
  return 0;
}

}  // namespace

Expected<AuvSimNodeOptions> AuvSimOptionsFromParameters(
    const std::map<std::string, XmlRpc::XmlRpcValue>& parameters,
    const std::string& package_dir) {
  AuvSimNodeOptions options;
  if (!package_dir.empty()) {
    options.mission = package_dir + "/config/missions/two_transects.yaml";
    options.vehicle = package_dir + "/config/auv_sim.yaml";
  }
  for (const auto& [name, value] : parameters) {
    bool known = false;
    for (const char* path : kPathParams) {
      if (name != path) {
        continue;
      }
      known = true;
      if (value.getType() != XmlRpc::XmlRpcValue::TypeString) {
        return ParamError(name,
                          "expected a path (string), got " + TypeName(value));
      }
      const std::string text =
          static_cast<std::string>(const_cast<XmlRpc::XmlRpcValue&>(value));
      if (name == "mission") {
        options.mission = text;
      } else if (name == "scenario") {
        options.scenario = text;
      } else {
        options.vehicle = text;
      }
    }
    for (const char* number : kNumberParams) {
      if (name != number) {
        continue;
      }
      known = true;
      auto& mutable_value = const_cast<XmlRpc::XmlRpcValue&>(value);
      double parsed = 0.0;
      if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
        parsed = static_cast<double>(mutable_value);
      } else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) {
        parsed = static_cast<int>(mutable_value);
      } else {
        return ParamError(name, "expected a number, got " + TypeName(value));
      }
      if (!std::isfinite(parsed) || parsed <= 0.0) {
        return ParamError(name, "must be a positive number of seconds, got " +
                                    std::to_string(parsed));
      }
      if (name == "time_scale") {
        options.time_scale = parsed;
      } else if (name == "step") {
        options.step = parsed;
      } else {
        options.publish_period = parsed;
      }
    }
    if (name == "publish_clock") {
      known = true;
      if (value.getType() != XmlRpc::XmlRpcValue::TypeBoolean) {
        return ParamError(name, "expected a boolean, got " + TypeName(value));
      }
      options.publish_clock =
          static_cast<bool>(const_cast<XmlRpc::XmlRpcValue&>(value));
    }
    if (!known) {
      return ParamError(name,
                        "unknown parameter (expected mission, scenario, "
                        "vehicle, time_scale, step, publish_period, "
                        "publish_clock)");
    }
  }
  if (options.mission.empty()) {
    return ParamError("mission", "required (path of a mission file)");
  }
  if (options.vehicle.empty()) {
    return ParamError("vehicle", "required (path of config/auv_sim.yaml)");
  }
  if (options.step > 1.0) {
    return ParamError("step", "must not exceed the 1 s decision period, got " +
                                  std::to_string(options.step));
  }
  return options;
}

Expected<AuvSimNodeOptions> LoadAuvSimNodeOptions(
    const ros::NodeHandle& private_node) {
  std::vector<std::string> all_names;
  if (!private_node.getParamNames(all_names)) {
    return Unexpected(ErrorCode::kIo,
                      "cannot list the parameters of the parameter server");
  }
  const std::string prefix = private_node.getNamespace() + "/";
  std::set<std::string> names;
  for (const std::string& full : all_names) {
    if (full.compare(0, prefix.size(), prefix) == 0) {
      const std::string relative = full.substr(prefix.size());
      names.insert(relative.substr(0, relative.find('/')));
    }
  }
  std::map<std::string, XmlRpc::XmlRpcValue> parameters;
  for (const std::string& name : names) {
    XmlRpc::XmlRpcValue value;
    if (!private_node.getParam(name, value)) {
      return Unexpected(ErrorCode::kIo, "~" + name + ": cannot be read");
    }
    parameters[name] = value;
  }
  auto options = AuvSimOptionsFromParameters(
      parameters, ros::package::getPath("nmr_deliberation"));
  if (!options) {
    return Unexpected(options.error().code,
                      options.error().message +
                          ParameterServerHint(private_node.getNamespace()));
  }
  return options;
}

Expected<sim::AuvSimulator> BuildSimulator(const AuvSimNodeOptions& options) {
  auto mission = sim::LoadMission(options.mission);
  if (!mission) {
    return Unexpected(mission.error());
  }
  auto vehicle = sim::LoadVehicleConfig(options.vehicle);
  if (!vehicle) {
    return Unexpected(vehicle.error());
  }
  sim::Scenario scenario;
  if (!options.scenario.empty()) {
    auto loaded = sim::LoadScenario(options.scenario);
    if (!loaded) {
      return Unexpected(loaded.error());
    }
    scenario = std::move(loaded).value();
  }
  return sim::AuvSimulator::Create(std::move(mission).value(), *vehicle,
                                   scenario);
}

ResourceStates ToResourceStatesMsg(
    const std::vector<std::pair<std::string, std::string>>& states,
    double sim_time) {
  ResourceStates msg;
  msg.header.stamp = ros::Time(sim_time);
  for (const auto& [name, state] : states) {
    ResourceState resource;
    resource.name = name;
    resource.state = state;
    msg.resources.push_back(resource);
  }
  return msg;
}

DataValues ToDataValuesMsg(const std::vector<sim::DataReading>& data,
                           double sim_time) {
  DataValues msg;
  msg.header.stamp = ros::Time(sim_time);
  for (const sim::DataReading& reading : data) {
    DataValue value;
    value.name = reading.name;
    value.values = reading.values;
    msg.data.push_back(value);
  }
  return msg;
}

SkillStatus ToSkillStatusMsg(const sim::SkillStatusEvent& event) {
  SkillStatus msg;
  msg.header.stamp = ros::Time(event.time);
  msg.id = event.call.id;
  msg.skill = event.call.name;
  msg.args = event.call.args;
  msg.status = ToStatusConstant(event.status);
  msg.reason = event.reason;
  return msg;
}

sim::SkillCall FromSkillTriggerMsg(const SkillTrigger& msg) {
  return sim::SkillCall{msg.id, msg.skill, msg.args};
}

rosgraph_msgs::Clock ToClockMsg(double sim_time) {
  rosgraph_msgs::Clock msg;
  msg.clock = ros::Time(sim_time);
  return msg;
}

AuvSimNode::AuvSimNode(ros::NodeHandle& node, const AuvSimNodeOptions& options,
                       sim::AuvSimulator simulator)
    : options_(options), sim_(std::move(simulator)) {
  if (options_.publish_clock) {
    clock_pub_ = node.advertise<rosgraph_msgs::Clock>("/clock", 10);
  }
  // Relative names: the skill layer of the node's namespace (one per
  // vehicle in a fleet).
  resources_pub_ = node.advertise<ResourceStates>("skill_layer/resources", 10);
  data_pub_ = node.advertise<DataValues>("skill_layer/data", 10);
  status_pub_ = node.advertise<SkillStatus>("skill_layer/status", 100);
  trigger_sub_ =
      node.subscribe("skill_layer/trigger", 100, &AuvSimNode::OnTrigger, this);
}

void AuvSimNode::OnTrigger(const SkillTrigger::ConstPtr& msg) {
  const sim::SkillCall call = FromSkillTriggerMsg(*msg);
  ROS_INFO("t=%.2f trigger %lu: %s", sim_.time(),
           static_cast<unsigned long>(call.id), sim::SkillTerm(call).c_str());
  sim_.Trigger(call);
}

void AuvSimNode::PublishStatus(const sim::SkillStatusEvent& event) {
  status_pub_.publish(ToSkillStatusMsg(event));
}

void AuvSimNode::StepOnce() {
  sim_.Step(options_.step);
  if (options_.publish_clock) {
    clock_pub_.publish(ToClockMsg(sim_.time()));
  }
  for (const sim::FaultEvent& fault : sim_.TakeFaultEvents()) {
    ROS_WARN("t=%.2f fault: %s", fault.time, fault.description.c_str());
  }
  const bool silent = sim_.silent();
  if (silent != was_silent_) {
    ROS_WARN("t=%.2f the skill layer %s", sim_.time(),
             silent ? "goes silent" : "speaks again");
  }
  was_silent_ = silent;
  const bool statuses_lost = sim_.statuses_lost();
  if (statuses_lost != statuses_were_lost_) {
    ROS_WARN("t=%.2f skill statuses %s", sim_.time(),
             statuses_lost ? "are lost from now" : "are published again");
  }
  statuses_were_lost_ = statuses_lost;
  for (const sim::SkillStatusEvent& event : sim_.TakeStatusEvents()) {
    ROS_INFO("t=%.2f %s (id %lu): %s%s%s", event.time,
             sim::SkillTerm(event.call).c_str(),
             static_cast<unsigned long>(event.call.id),
             std::string(sim::SkillStatusName(event.status)).c_str(),
             event.reason.empty() ? "" : ": ", event.reason.c_str());
    if (!silent && !statuses_lost) {
      PublishStatus(event);
    }
  }
  if (sim_.time() + 1e-9 >= next_publish_) {
    if (!silent) {
      resources_pub_.publish(
          ToResourceStatesMsg(sim_.ResourceStates(), sim_.time()));
      data_pub_.publish(ToDataValuesMsg(sim_.Data(), sim_.time()));
      // The current execution's status every period, not only on a
      // change, so that a lost status is made good within one period.
      if (!statuses_lost && sim_.latest_status()) {
        PublishStatus(*sim_.latest_status());
      }
    }
    while (next_publish_ <= sim_.time() + 1e-9) {
      next_publish_ += options_.publish_period;
    }
  }
}

void AuvSimNode::Run() {
  if (!options_.publish_clock) {
    FollowClock();
    return;
  }
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.step / options_.time_scale));
  auto deadline = Clock::now();
  while (ros::ok()) {
    ros::spinOnce();
    StepOnce();
    deadline += period;
    const auto now = Clock::now();
    if (deadline > now) {
      std::this_thread::sleep_until(deadline);
    } else if (now - deadline > std::chrono::seconds(1)) {
      // Far behind (a slow machine or a huge time_scale): run as fast as
      // possible without trying to catch up in a burst.
      deadline = now;
    }
  }
}

void AuvSimNode::FollowClock() {
  // ros::Time::now() is the latest /clock (roscpp receives it on a thread of
  // its own); step until the simulation has caught up with it.
  while (ros::ok()) {
    ros::spinOnce();
    const double now = ros::Time::now().toSec();
    while (ros::ok() && sim_.time() + options_.step <= now + 1e-9) {
      StepOnce();
    }
    ros::WallDuration(0.001).sleep();
  }
}

int RunAuvSimNode() {
  ros::NodeHandle node;
  ros::NodeHandle private_node("~");
  auto options = LoadAuvSimNodeOptions(private_node);
  if (!options) {
    ROS_ERROR("auv_sim_node: %s", ToString(options.error()).c_str());
    return 2;
  }
  if (!options->publish_clock && !ros::Time::isSimTime()) {
    ROS_ERROR(
        "auv_sim_node: ~publish_clock false follows /clock, which needs "
        "/use_sim_time true");
    return 2;
  }
  auto simulator = BuildSimulator(*options);
  if (!simulator) {
    ROS_ERROR("auv_sim_node: %s", ToString(simulator.error()).c_str());
    return 2;
  }
  ROS_INFO(
      "auv_sim_node: mission %s, scenario %s, vehicle %s, time_scale %g, "
      "step %g s, publish_period %g s, %s",
      options->mission.c_str(),
      options->scenario.empty() ? "(none)" : options->scenario.c_str(),
      options->vehicle.c_str(), options->time_scale, options->step,
      options->publish_period,
      options->publish_clock ? "publishes /clock" : "follows /clock");
  AuvSimNode sim_node(node, *options, std::move(simulator).value());
  sim_node.Run();
  return 0;
}

}  // namespace nmr_deliberation::node

#include "nmr_deliberation/node/parameters.h"

#include <unistd.h>

#include <filesystem>
#include <set>
#include <system_error>

#include <ros/package.h>

#include <xmlrpcpp/XmlRpcValue.h>
#include "nmr_deliberation/contract/contract.h"

namespace nmr_deliberation::node {
namespace {

decision::ParameterValue FromXmlRpc(XmlRpc::XmlRpcValue& value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(value);
    case XmlRpc::XmlRpcValue::TypeInt:
      return static_cast<int>(value);
    case XmlRpc::XmlRpcValue::TypeDouble:
      return static_cast<double>(value);
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(value);
    case XmlRpc::XmlRpcValue::TypeArray:
      return decision::OtherValue{"a list"};
    case XmlRpc::XmlRpcValue::TypeStruct:
      return decision::OtherValue{"a dictionary"};
    default:
      return decision::OtherValue{"a value of another type"};
  }
}

}  // namespace

namespace {

// The package's executable `name`: next to this one, else where the build
// put it (`built`, may be empty), else `name` to look up on PATH.
std::string PackageExecutable(const std::string& name,
                              const std::string& built) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto next_to_us = self.parent_path() / name;
    if (::access(next_to_us.c_str(), X_OK) == 0) return next_to_us.string();
  }
  if (!built.empty() && ::access(built.c_str(), X_OK) == 0) return built;
  return name;
}

}  // namespace

std::string FfplanPath() {
#ifdef NMR_FFPLAN_PATH
  return PackageExecutable("ffplan", NMR_FFPLAN_PATH);
#else
  return PackageExecutable("ffplan", "");
#endif
}

std::string NmrEvalPath() {
#ifdef NMR_EVAL_PATH
  return PackageExecutable("nmr_eval", NMR_EVAL_PATH);
#else
  return PackageExecutable("nmr_eval", "");
#endif
}

std::string NmrLintPath() {
#ifdef NMR_LINT_PATH
  return PackageExecutable("nmr_lint", NMR_LINT_PATH);
#else
  return PackageExecutable("nmr_lint", "");
#endif
}

decision::Options DefaultOptions(const std::string& package_dir) {
  decision::Options options;
  if (!package_dir.empty()) {
    options.rules_dir = package_dir + "/rules/auv";
    options.nmr_dir = package_dir + "/rules/nmr";
    options.domain = package_dir + "/pddl/auv_domain.pddl";
    options.mission = package_dir + "/config/missions/two_transects.yaml";
    options.contract = package_dir + "/config/contract/auv.yaml";
  }
  options.planner_command = "ffplan -o {domain} -f {problem}";
  return options;
}

Expected<decision::Options> LoadOptions(const ros::NodeHandle& private_node) {
  std::vector<std::string> all_names;
  if (!private_node.getParamNames(all_names)) {
    return Unexpected(ErrorCode::kIo,
                      "cannot list the parameters of the parameter server");
  }
  const std::string prefix = private_node.getNamespace() + "/";
  std::set<std::string> names;
  for (const auto& full : all_names) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string relative = full.substr(prefix.size());
    names.insert(relative.substr(0, relative.find('/')));
  }
  decision::ParameterMap parameters;
  for (const auto& name : names) {
    XmlRpc::XmlRpcValue value;
    if (!private_node.getParam(name, value)) {
      return Unexpected(ErrorCode::kIo, "~" + name + ": cannot be read");
    }
    parameters[name] = FromXmlRpc(value);
  }
  const std::string package_dir = ros::package::getPath("nmr_deliberation");
  auto options = decision::OptionsFromParameters(
      parameters, DefaultOptions(package_dir), FfplanPath());
  if (!options) {
    return Unexpected(options.error().code,
                      options.error().message +
                          ParameterServerHint(private_node.getNamespace()));
  }
  return options;
}

Expected<decision::KnownResources> LoadKnownResources(
    const std::string& contract_file,
    const std::vector<std::string>& waypoints) {
  decision::KnownResources known;
  if (contract_file.empty()) return known;
  auto contract = contract::LoadContract(contract_file);
  if (!contract.ok()) return Unexpected(contract.error());
  for (const contract::Resource& resource : contract->resources) {
    std::set<std::string>& states = known.states[resource.name];
    states.insert(resource.states.begin(), resource.states.end());
    if (resource.waypoints)
      states.insert(decision::KnownResources::kAnyWaypoint);
  }
  known.waypoints.insert(waypoints.begin(), waypoints.end());
  return known;
}

}  // namespace nmr_deliberation::node

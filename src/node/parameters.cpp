#include "nmr_deliberation/node/parameters.h"

#include <unistd.h>

#include <filesystem>
#include <set>
#include <system_error>

#include <ros/package.h>

#include <xmlrpcpp/XmlRpcValue.h>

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

std::string FfplanPath() {
#ifdef NMR_FFPLAN_PATH
  return decision::PackageExecutable("ffplan", NMR_FFPLAN_PATH);
#else
  return decision::PackageExecutable("ffplan", "");
#endif
}

std::string NmrEvalPath() {
#ifdef NMR_EVAL_PATH
  return decision::PackageExecutable("nmr_eval", NMR_EVAL_PATH);
#else
  return decision::PackageExecutable("nmr_eval", "");
#endif
}

std::string NmrLintPath() {
#ifdef NMR_LINT_PATH
  return decision::PackageExecutable("nmr_lint", NMR_LINT_PATH);
#else
  return decision::PackageExecutable("nmr_lint", "");
#endif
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
      parameters, decision::DefaultOptions(package_dir), FfplanPath());
  if (!options) {
    return Unexpected(options.error().code,
                      options.error().message +
                          ParameterServerHint(private_node.getNamespace()));
  }
  return options;
}

}  // namespace nmr_deliberation::node

// Reads the decision node's private parameters from the parameter server
// into decision::Options; the checks themselves are ROS-free
// (decision::OptionsFromParameters).
#ifndef NMR_DELIBERATION_NODE_PARAMETERS_H_
#define NMR_DELIBERATION_NODE_PARAMETERS_H_

#include <string>

#include <ros/node_handle.h>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/options.h"

namespace nmr_deliberation::node {

// The built ffplan: next to this executable (devel or install space), else
// the path it had at build time, else "ffplan" (looked up on PATH).
std::string FfplanPath();
// The built nmr_eval, found the same way (the live theory's checker).
std::string NmrEvalPath();

// Defaults from the package's folder: rules/auv, rules/nmr,
// pddl/auv_domain.pddl, config/missions/two_transects.yaml, and the
// planner command "ffplan -o {domain} -f {problem}".
decision::Options DefaultOptions(const std::string& package_dir);

// Every private parameter of `private_node` (a nested one counts as its
// top-level name), converted and checked. Errors name the parameter.
Expected<decision::Options> LoadOptions(const ros::NodeHandle& private_node);

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_PARAMETERS_H_

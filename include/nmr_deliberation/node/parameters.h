// Reads the decision node's private parameters from the parameter server
// into decision::Options; the checks themselves are ROS-free
// (decision::OptionsFromParameters).
#ifndef NMR_DELIBERATION_NODE_PARAMETERS_H_
#define NMR_DELIBERATION_NODE_PARAMETERS_H_

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/options.h"

namespace nmr_deliberation::node {

// The built ffplan: next to this executable (devel or install space), else
// the path it had at build time, else "ffplan" (looked up on PATH).
std::string FfplanPath();
// The built nmr_eval and nmr_lint, found the same way (the live theory's
// checks).
std::string NmrEvalPath();
std::string NmrLintPath();

// Every private parameter of `private_node` (a nested one counts as its
// top-level name), converted and checked. Errors name the parameter, and
// end with ParameterServerHint.
Expected<decision::Options> LoadOptions(const ros::NodeHandle& private_node);

// What to add to an error about a private parameter of the node whose
// private namespace is `private_namespace` (e.g. "/auv1/decision_node"):
// the parameter stays on the master after the node stops, so every later
// start would fail the same way until it is deleted. (Inline: the
// simulator's node uses it without linking the decision node.)
inline std::string ParameterServerHint(const std::string& private_namespace) {
  return ". Private parameters stay on the master after the node stops: "
         "`rosparam list " +
         private_namespace + "` shows them, `rosparam delete " +
         private_namespace +
         "/NAME` removes one (the package's launch files clear them at "
         "every start)";
}

}  // namespace nmr_deliberation::node

#endif  // NMR_DELIBERATION_NODE_PARAMETERS_H_

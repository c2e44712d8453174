// The decision node (doc/decision_node.md).
#include <ros/ros.h>

#include "nmr_deliberation/node/decision_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "decision_node");
  return nmr_deliberation::node::RunDecisionNode();
}

// The simulated AUV's skill node (see nmr_deliberation/node/auv_sim_node.h).
#include "nmr_deliberation/node/auv_sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "auv_sim_node");
  return nmr_deliberation::node::RunAuvSimNode();
}

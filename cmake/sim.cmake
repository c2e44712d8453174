# Simulated AUV: core library (ROS-free) and its skill node.

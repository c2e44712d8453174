# Simulated AUV (ROS-free core).

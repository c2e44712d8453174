# Decision layer: the deliberation cycle (ROS-free).

# Reasoning layer: the embedded SWI-Prolog default-logic engine (ROS-free).

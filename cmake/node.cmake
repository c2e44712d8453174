# ROS nodes: the only code that includes ros/ros.h.

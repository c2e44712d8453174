# Planning layer: PDDL parser, grounding, FF search, ffplan, planner client
# (ROS-free).

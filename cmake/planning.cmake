# Planning layer: PDDL parser, grounding, FF search, ffplan, planner client
# (ROS-free).
add_library(nmr_planning
  src/planning/pddl_parser.cpp
)
target_include_directories(nmr_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_planning PUBLIC nmr_common)
nmr_target_defaults(nmr_planning)
set_target_properties(nmr_planning PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS nmr_planning
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# Decision layer: the deliberation cycle (ROS-free).
add_library(nmr_decision
  src/decision/clock.cpp
  src/decision/decision.cpp
  src/decision/deliberator.cpp
  src/decision/mission.cpp
  src/decision/observation_store.cpp
  src/decision/options.cpp
  src/decision/planner.cpp
  src/decision/problem_writer.cpp
  src/decision/stage_statistics.cpp
  src/decision/term.cpp
  src/decision/trace_writer.cpp
)
target_include_directories(nmr_decision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_decision
  PUBLIC nmr_common nmr_planning nmr_planner_client
  PRIVATE yaml-cpp)
if(TARGET nmr_reasoning)
  target_link_libraries(nmr_decision PUBLIC nmr_reasoning)
endif()
nmr_target_defaults(nmr_decision)
set_target_properties(nmr_decision PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS nmr_decision
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

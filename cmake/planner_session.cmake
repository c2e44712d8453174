# The planner kept running between problems: ffplan_serve (ffplan, one
# problem per request on stdin/stdout), PlannerSession (its client) and the
# decision layer's SessionPlanner.
add_executable(ffplan_serve src/planning/ffplan_serve_main.cpp
  src/planning/ffplan_allocator.cpp)
target_link_libraries(ffplan_serve PRIVATE nmr_planning)
nmr_target_defaults(ffplan_serve)
set_target_properties(ffplan_serve PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ffplan_serve
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The process plumbing (child_process.cpp) comes with nmr_planner_client.
add_library(nmr_planner_session src/planning/planner_session.cpp)
target_link_libraries(nmr_planner_session PUBLIC nmr_common nmr_planner_client)
set_target_properties(nmr_planner_session PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planner_session)
install(TARGETS nmr_planner_session
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# The cycle's planner through a session (nmr_decision is cmake/decision.cmake's).
target_sources(nmr_decision PRIVATE src/decision/session_planner.cpp)
target_link_libraries(nmr_decision PUBLIC nmr_planner_session)

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(planner_session_test SANITIZE
    SOURCES test/unit/planning/planner_session_test.cpp
    LIBRARIES nmr_planner_session GTest::gmock)
  # The server and, for comparison, ffplan run fresh.
  if(TARGET ffplan)
    add_dependencies(planner_session_test ffplan ffplan_serve)
    target_compile_definitions(planner_session_test PRIVATE
      NMR_FFPLAN="$<TARGET_FILE:ffplan>"
      NMR_FFPLAN_SERVE="$<TARGET_FILE:ffplan_serve>")
  endif()
endif()

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(decision_session_planner_test SANITIZE
    SOURCES test/unit/decision/session_planner_test.cpp
    LIBRARIES nmr_decision GTest::gmock)
  if(TARGET ffplan_serve)
    add_dependencies(decision_session_planner_test ffplan ffplan_serve)
    target_compile_definitions(decision_session_planner_test PRIVATE
      NMR_FFPLAN_SERVE="$<TARGET_FILE:ffplan_serve>")
  endif()
endif()

# planner_spawn_bench --session SERVER (cmake/planning_client.cmake) compares
# RunPlanner with PlannerSession.
target_link_libraries(planner_spawn_bench PRIVATE nmr_planner_session)

# The planner's clients (ROS-free): running a planner as a child process and
# reading FF's output (nmr_planner_client), and keeping ffplan_serve running
# between problems (nmr_planner_session).
add_library(nmr_planner_client src/planning/planner_client.cpp
  src/planning/child_process.cpp)
# plan.h, the Plan it answers.
target_link_libraries(nmr_planner_client PUBLIC nmr_common nmr_pddl)
set_target_properties(nmr_planner_client PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planner_client)

# The process plumbing (child_process.cpp) comes with nmr_planner_client.
add_library(nmr_planner_session src/planning/planner_session.cpp)
target_link_libraries(nmr_planner_session PUBLIC nmr_common nmr_planner_client)
set_target_properties(nmr_planner_session PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planner_session)

install(TARGETS nmr_planner_client nmr_planner_session
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(planner_client_test SANITIZE
    SOURCES test/unit/planning/planner_client_test.cpp
    LIBRARIES nmr_planner_client GTest::gmock)
  nmr_add_gtest(planner_session_test SANITIZE
    SOURCES test/unit/planning/planner_session_test.cpp
    LIBRARIES nmr_planner_session GTest::gmock)
  # With the package's planner in the build (cmake/planning.cmake), the
  # clients are also tested against it: ffplan started per problem and
  # ffplan_serve.
  if(TARGET ffplan)
    add_dependencies(planner_client_test ffplan)
    target_compile_definitions(planner_client_test PRIVATE
      NMR_FFPLAN="$<TARGET_FILE:ffplan>")
    add_dependencies(planner_session_test ffplan ffplan_serve)
    target_compile_definitions(planner_session_test PRIVATE
      NMR_FFPLAN="$<TARGET_FILE:ffplan>"
      NMR_FFPLAN_SERVE="$<TARGET_FILE:ffplan_serve>")
  endif()
endif()

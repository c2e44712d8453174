# The planner client: running a planner as a child process, reading FF output.
add_library(nmr_planner_client src/planning/planner_client.cpp
  src/planning/child_process.cpp)
target_link_libraries(nmr_planner_client PUBLIC nmr_common)
set_target_properties(nmr_planner_client PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planner_client)
install(TARGETS nmr_planner_client
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
# The planning layer's library (cmake/planning.cmake) carries the client, so
# that linking nmr_planning is enough to run a planner.
if(TARGET nmr_planning)
  target_link_libraries(nmr_planning PUBLIC nmr_planner_client)
endif()

# What spawning a planner costs the caller (a benchmark, not a test):
# planner_spawn_bench [--runs N] [--ballast-mb M]; its --session mode
# (cmake/planner_session.cmake links the session into it).
add_executable(planner_spawn_bench scripts/bench/spawn_overhead.cpp)
target_link_libraries(planner_spawn_bench PRIVATE nmr_planner_client)
nmr_target_defaults(planner_spawn_bench)

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(planner_client_test SANITIZE
    SOURCES test/unit/planning/planner_client_test.cpp
    LIBRARIES nmr_planner_client GTest::gmock)
  # With the package's planner in the build, the client is also tested
  # against it.
  if(TARGET ffplan)
    add_dependencies(planner_client_test ffplan)
    target_compile_definitions(planner_client_test PRIVATE
      NMR_FFPLAN="$<TARGET_FILE:ffplan>")
  endif()
endif()

# The planner client: running a planner as a child process, reading FF output.
add_library(nmr_planner_client src/planning/planner_client.cpp)
target_link_libraries(nmr_planner_client PUBLIC nmr_common)
set_target_properties(nmr_planner_client PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planner_client)
install(TARGETS nmr_planner_client
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(planner_client_test SANITIZE
    SOURCES test/unit/planning/planner_client_test.cpp
    LIBRARIES nmr_planner_client GTest::gmock)
endif()

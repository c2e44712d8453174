# The mission end to end: rostest scenarios that launch the simulated AUV
# with the decision node (launch/mission.launch) and check the Decision
# records and skill statuses with one GTest checker (test/rostest/).
# The scenarios are registered only once both nodes are targets of this
# build; the test of the report scripts needs no node.
if(CATKIN_ENABLE_TESTING)
  add_test(NAME mission_report_test
    COMMAND /usr/bin/python3 -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/rostest/mission_report_test.py)
endif()

if(CATKIN_ENABLE_TESTING AND TARGET decision_node AND TARGET auv_sim_node)
  find_package(rostest REQUIRED)

  # One checker binary; each .test file gives it its expectations as
  # <param>s. add_rostest_gtest registers the first scenario, add_rostest
  # the others (same binary).
  set(nmr_mission_scenarios
    test/rostest/paper_run.test
    test/rostest/nominal.test
    test/rostest/water_ingress.test
    test/rostest/temperature_sensor_failure.test
    test/rostest/pressure_sensor_failure.test
    test/rostest/battery_low.test
    test/rostest/never_georeferenced.test
    test/rostest/skill_layer_silent.test
    test/rostest/planner_timeout.test
    test/rostest/planner_missing.test
    test/rostest/planner_hangs_water_ingress.test
    test/rostest/status_loss.test
    test/rostest/fleet.test
    test/rostest/vehicle_and_shore.test
  )
  list(GET nmr_mission_scenarios 0 nmr_first_scenario)
  add_rostest_gtest(mission_checker ${nmr_first_scenario}
    test/rostest/mission_checker.cpp)
  target_include_directories(mission_checker PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(mission_checker ${catkin_LIBRARIES})
  add_dependencies(mission_checker ${PROJECT_NAME}_generate_messages_cpp)
  nmr_target_defaults(mission_checker)
  add_dependencies(mission_checker decision_node auv_sim_node)

  list(REMOVE_AT nmr_mission_scenarios 0)
  foreach(scenario ${nmr_mission_scenarios})
    add_rostest(${scenario} DEPENDENCIES mission_checker)
  endforeach()

  # The live theory during a mission: reload, refusal, what-if.
  add_rostest(test/rostest/live_theory.test
    DEPENDENCIES decision_node auv_sim_node nmr_eval)
  # The clock stopping and going back under the node: the simulator paused
  # and restarted mid-mission.
  add_rostest(test/rostest/clock_faults.test
    DEPENDENCIES decision_node auv_sim_node)

  # ctest -L rostest runs the scenarios alone.
  foreach(scenario ${nmr_first_scenario} ${nmr_mission_scenarios}
          test/rostest/live_theory.test test/rostest/clock_faults.test)
    string(REPLACE "/" "_" nmr_test_name ${scenario})
    set_tests_properties(_ctest_${PROJECT_NAME}_rostest_${nmr_test_name}
      PROPERTIES LABELS rostest)
  endforeach()
  # Two machines on one: the master and the checker ashore on 127.0.0.3,
  # the vehicle on 127.0.0.2 (the .test file's <env>).
  set_tests_properties(
    _ctest_${PROJECT_NAME}_rostest_test_rostest_vehicle_and_shore.test
    PROPERTIES ENVIRONMENT "ROS_HOSTNAME=127.0.0.3")
endif()

# The mission benchmark (a program that prints figures, not a test):
# nmr_bench_mission runs the node's decision cycle against the in-process
# simulated AUV and writes one CSV row per cycle; scripts/bench_mission
# drives it over generated missions.
if(TARGET nmr_decision AND TARGET nmr_sim)
  add_executable(nmr_bench_mission src/bench/bench_mission_main.cpp)
  target_link_libraries(nmr_bench_mission PRIVATE
    nmr_decision nmr_sim nmr_reasoning nmr_planning)
  target_compile_definitions(nmr_bench_mission PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_bench_mission)
  set_target_properties(nmr_bench_mission PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  foreach(planner ffplan ffplan_serve)
    if(TARGET ${planner})
      add_dependencies(nmr_bench_mission ${planner})
    endif()
  endforeach()
endif()

# The soak (scripts/soak): the decision cycle with ffplan_serve over many
# cycles of changing observations, sampling resident memory and cycle time.
if(TARGET nmr_decision)
  add_executable(nmr_soak src/bench/soak_main.cpp)
  target_link_libraries(nmr_soak PRIVATE nmr_decision nmr_reasoning
    nmr_planning)
  target_compile_definitions(nmr_soak PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_soak)
  set_target_properties(nmr_soak PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  foreach(planner ffplan ffplan_serve)
    if(TARGET ${planner})
      add_dependencies(nmr_soak ${planner})
    endif()
  endforeach()
endif()

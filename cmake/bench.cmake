# The benchmarks: programs that print figures, not tests (src/bench/).

# The mission benchmark:
# nmr_bench_mission runs the node's decision cycle against the in-process
# simulated AUV and writes one CSV row per cycle; scripts/bench_mission
# drives it over generated missions.
if(TARGET nmr_decision AND TARGET nmr_sim)
  add_executable(nmr_bench_mission src/bench/bench_mission_main.cpp)
  target_link_libraries(nmr_bench_mission PRIVATE
    nmr_decision nmr_sim nmr_reasoning)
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
  target_link_libraries(nmr_soak PRIVATE nmr_decision nmr_reasoning)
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

# The engine benchmark (a program that prints figures, not a test).
if(TARGET nmr_reasoning)
  add_executable(nmr_bench_engine src/bench/bench_engine_main.cpp)
  target_link_libraries(nmr_bench_engine PRIVATE nmr_eval_support nmr_reasoning)
  target_compile_definitions(nmr_bench_engine PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_bench_engine)
  set_target_properties(nmr_bench_engine PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  # The search for extensions against clingo (scripts/bench_extensions).
  add_executable(nmr_bench_extensions src/bench/bench_extensions_main.cpp)
  target_link_libraries(nmr_bench_extensions PRIVATE nmr_eval_support
    nmr_reasoning)
  target_compile_definitions(nmr_bench_extensions PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_bench_extensions)
  set_target_properties(nmr_bench_extensions PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# What spawning a planner costs the caller:
# planner_spawn_bench [--runs N] [--ballast-mb M], and --session SERVER,
# which compares RunPlanner with PlannerSession.
add_executable(planner_spawn_bench src/bench/planner_spawn_bench_main.cpp)
target_link_libraries(planner_spawn_bench PRIVATE nmr_planner_client
  nmr_planner_session)
nmr_target_defaults(planner_spawn_bench)
set_target_properties(planner_spawn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

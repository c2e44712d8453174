# Decision layer: the deliberation cycle (ROS-free).
add_library(nmr_decision
  src/decision/clock.cpp
  src/decision/decision.cpp
  src/decision/health.cpp
  src/decision/deliberator.cpp
  src/decision/live_theory.cpp
  src/decision/mission.cpp
  src/decision/observation_store.cpp
  src/decision/options.cpp
  src/decision/planner.cpp
  src/decision/problem_writer.cpp
  src/decision/stage_statistics.cpp
  src/decision/term.cpp
  src/decision/trace_reader.cpp
  src/decision/trace_writer.cpp
)
target_include_directories(nmr_decision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_decision
  PUBLIC nmr_common nmr_reasoning nmr_planning nmr_planner_client
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
nmr_target_defaults(nmr_decision)
set_target_properties(nmr_decision PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS nmr_decision
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(decision_term_test SANITIZE
    SOURCES test/unit/decision/term_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_observation_store_test SANITIZE
    SOURCES test/unit/decision/observation_store_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_mission_test SANITIZE
    SOURCES test/unit/decision/mission_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_problem_writer_test SANITIZE
    SOURCES test/unit/decision/problem_writer_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_options_test SANITIZE
    SOURCES test/unit/decision/options_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_health_test SANITIZE
    SOURCES test/unit/decision/health_test.cpp
    LIBRARIES nmr_decision)
  nmr_add_gtest(decision_trace_writer_test SANITIZE
    SOURCES test/unit/decision/trace_writer_test.cpp
    LIBRARIES nmr_decision)
endif()

# The cycle against the embedded engine (no sanitizers: SWI-Prolog inside).
if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(decision_deliberator_test
    SOURCES test/unit/decision/deliberator_test.cpp
    LIBRARIES nmr_decision)
  # The live theory's checks run the built nmr_eval.
  target_compile_definitions(decision_deliberator_test PRIVATE
    NMR_EVAL="$<TARGET_FILE:nmr_eval>" NMR_LINT="$<TARGET_FILE:nmr_lint>")
  add_dependencies(decision_deliberator_test nmr_eval nmr_lint)
endif()

# The fuzzer of the observation store and its literals, read by the engine
# (cmake/fuzz.cmake).
nmr_add_fuzz_target(observations
  SOURCES test/fuzz/observation_fuzzer.cpp
  LIBRARIES nmr_decision nmr_reasoning
  DICT test/fuzz/observations.dict
  MAX_LEN 16384
  REGRESSION_RUNS 1000)
if(TARGET fuzz_observations)
  target_compile_definitions(fuzz_observations PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

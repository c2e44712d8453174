# Tests and benchmark of the reasoning engine, and nmr_eval, the theory
# evaluator for rule designers.

# nmr_eval's command line, observation file and report formats: no Prolog.
add_library(nmr_eval_support STATIC
  src/reasoning/eval_options.cpp
  src/reasoning/eval_report.cpp)
target_include_directories(nmr_eval_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/reasoning)
target_link_libraries(nmr_eval_support PUBLIC nmr_common)
nmr_target_defaults(nmr_eval_support)

if(TARGET nmr_reasoning)
  add_executable(nmr_eval
    src/reasoning/nmr_eval_main.cpp
    src/reasoning/eval_run.cpp)
  target_link_libraries(nmr_eval PRIVATE nmr_eval_support nmr_reasoning)
  # The source tree's rules/nmr, used when the executable is not installed.
  target_compile_definitions(nmr_eval PRIVATE
    NMR_DEFAULT_NMR_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules/nmr")
  nmr_target_defaults(nmr_eval)
  set_target_properties(nmr_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  install(TARGETS nmr_eval
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  # The brute-force reference of the extension semantics, checked on its own.
  nmr_add_gtest(reasoning_brute_force_test SANITIZE
    SOURCES test/unit/reasoning/brute_force_test.cpp
            test/unit/reasoning/brute_force.cpp
    LIBRARIES nmr_common)
  nmr_add_gtest(reasoning_eval_support_test SANITIZE
    SOURCES test/unit/reasoning/eval_options_test.cpp
            test/unit/reasoning/eval_report_test.cpp
    LIBRARIES nmr_eval_support)
endif()

# Tests that embed SWI-Prolog: one Engine per binary, never sanitized.
if(CATKIN_ENABLE_TESTING AND TARGET nmr_reasoning)
  nmr_add_gtest(reasoning_paper_examples_test
    SOURCES test/unit/reasoning/paper_examples_test.cpp
    LIBRARIES nmr_reasoning)
  nmr_add_gtest(reasoning_semantics_test
    SOURCES test/unit/reasoning/semantics_test.cpp
    LIBRARIES nmr_reasoning)
  nmr_add_gtest(reasoning_bad_input_test
    SOURCES test/unit/reasoning/bad_input_test.cpp
    LIBRARIES nmr_reasoning)
  # nmr_decision: the decision_failure causes the node reports.
  nmr_add_gtest(reasoning_shipped_rules_test
    SOURCES test/unit/reasoning/shipped_rules_test.cpp
    LIBRARIES nmr_reasoning nmr_decision)
  nmr_add_gtest(reasoning_reference_check_test
    SOURCES test/unit/reasoning/reference_check_test.cpp
            test/unit/reasoning/brute_force.cpp
    LIBRARIES nmr_reasoning)
  nmr_add_gtest(reasoning_extension_search_test
    SOURCES test/unit/reasoning/extension_search_test.cpp
    LIBRARIES nmr_reasoning nmr_eval_support)
  nmr_add_gtest(reasoning_endurance_test
    SOURCES test/unit/reasoning/endurance_test.cpp
    LIBRARIES nmr_reasoning nmr_eval_support)
  nmr_add_gtest(reasoning_eval_run_test
    SOURCES test/unit/reasoning/eval_run_test.cpp
            src/reasoning/eval_run.cpp
    LIBRARIES nmr_reasoning nmr_eval_support)
  # A runaway evaluation must end in a resource error, not hang CI.
  set_tests_properties(
    _ctest_${PROJECT_NAME}_gtest_reasoning_bad_input_test
    PROPERTIES TIMEOUT 300)
  add_test(NAME reasoning_nmr_eval_cli
    COMMAND ${PYTHON_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/reasoning/nmr_eval_cli_test.py
            $<TARGET_FILE:nmr_eval> ${CMAKE_CURRENT_SOURCE_DIR})
  # The extensions against clingo's answer sets (skipped without clingo).
  add_test(NAME reasoning_asp_differential
    COMMAND ${PYTHON_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/reasoning/asp_differential_test.py
            $<TARGET_FILE:nmr_eval> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(reasoning_asp_differential PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The engine benchmark (a program that prints figures, not a test).
if(TARGET nmr_reasoning)
  add_executable(nmr_bench_engine src/reasoning/bench_engine_main.cpp)
  target_link_libraries(nmr_bench_engine PRIVATE nmr_eval_support nmr_reasoning)
  target_compile_definitions(nmr_bench_engine PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_bench_engine)
  set_target_properties(nmr_bench_engine PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  # The search for extensions against clingo (scripts/bench_extensions).
  add_executable(nmr_bench_extensions src/reasoning/bench_extensions_main.cpp)
  target_link_libraries(nmr_bench_extensions PRIVATE nmr_eval_support
    nmr_reasoning)
  target_compile_definitions(nmr_bench_extensions PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(nmr_bench_extensions)
  set_target_properties(nmr_bench_extensions PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# The fuzzer of the rule reader and the engine (cmake/fuzz.cmake).
nmr_add_fuzz_target(engine
  SOURCES test/fuzz/engine_fuzzer.cpp
  LIBRARIES nmr_reasoning
  SEEDS test/data/theories rules
  DICT test/fuzz/engine.dict
  MAX_LEN 65536
  # Each input loads a theory into SWI-Prolog under ASan, about one a
  # second: the corpus and 150 mutations keep the regression run near three
  # minutes, and reach the mutation that found io_message/2 missing.
  REGRESSION_RUNS 150)
if(TARGET fuzz_engine)
  target_compile_definitions(fuzz_engine PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

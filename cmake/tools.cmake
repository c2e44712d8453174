# The rule designers' tools (doc/rule_designers.md): nmr_lint, nmr_check.
# ROS-free; they read the skill-layer contract (nmr_contract), the planning
# domain (nmr_pddl) and run the engine (nmr_reasoning).
add_library(nmr_tools_support STATIC
  src/tools/check_run.cpp
  src/tools/check_space.cpp
  src/tools/lint_run.cpp
  src/tools/vocabulary.cpp
)
target_include_directories(nmr_tools_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/tools)
target_link_libraries(nmr_tools_support PUBLIC
  nmr_eval_support nmr_contract nmr_pddl nmr_reasoning nmr_decision)
nmr_target_defaults(nmr_tools_support)

add_executable(nmr_lint src/tools/nmr_lint_main.cpp)
target_link_libraries(nmr_lint PRIVATE nmr_tools_support)
target_compile_definitions(nmr_lint PRIVATE
  NMR_DEFAULT_NMR_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules/nmr")
nmr_target_defaults(nmr_lint)
set_target_properties(nmr_lint PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

add_executable(nmr_check src/tools/nmr_check_main.cpp)
target_link_libraries(nmr_check PRIVATE nmr_tools_support)
target_compile_definitions(nmr_check PRIVATE
  NMR_DEFAULT_NMR_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules/nmr")
nmr_target_defaults(nmr_check)
set_target_properties(nmr_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS nmr_lint nmr_check
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(tools_lint_test
    SOURCES test/unit/tools/lint_test.cpp
    LIBRARIES nmr_tools_support)
  add_test(NAME tools_lint_cli
    COMMAND ${PYTHON_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/tools/lint_cli_test.py
            $<TARGET_FILE:nmr_lint> ${CMAKE_CURRENT_SOURCE_DIR})
  # Runs nmr_check on rules/auv/properties/safety.pl over the AUV contract (no
  # property may fail), on a copy with a broken safety rule (the
  # counterexample must be found) and on bad input.
  add_test(NAME tools_check_cli
    COMMAND ${PYTHON_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/tools/check_cli_test.py
            $<TARGET_FILE:nmr_check> $<TARGET_FILE:nmr_eval>
            ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(tools_check_cli PROPERTIES TIMEOUT 1800)
endif()

# The planner (ROS-free): grounding, FF search, ffplan and ffplan_serve, on
# top of nmr_pddl (cmake/pddl.cmake).
#
# The sources are compiled once, into an object library that both the shared
# library nmr_planning and the ffplan executable use: ffplan then needs no
# shared library of its own and is linked statically (libc too: no dynamic
# loader, no relocations), which keeps its start-up short (most planning
# problems take milliseconds; a static start costs about 0.7 ms less here).
add_library(nmr_planning_objects OBJECT
  src/planning/grounding.cpp
  src/planning/grounding/budget.cpp
  src/planning/grounding/facts.cpp
  src/planning/grounding/finish.cpp
  src/planning/grounding/instantiate.cpp
  src/planning/grounding/normal_form.cpp
  src/planning/grounding/normalise.cpp
  src/planning/heuristic.cpp
  src/planning/search.cpp
  src/planning/symmetry.cpp
  src/planning/ffplan.cpp
)
target_include_directories(nmr_planning_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(nmr_planning_objects PUBLIC nmr_common)
set_target_properties(nmr_planning_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_planning_objects)

add_library(nmr_planning $<TARGET_OBJECTS:nmr_planning_objects>)
target_include_directories(nmr_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_planning PUBLIC nmr_common nmr_pddl)
nmr_target_defaults(nmr_planning)

add_executable(ffplan src/planning/ffplan_main.cpp
  src/planning/ffplan_allocator.cpp
  $<TARGET_OBJECTS:nmr_pddl_objects>
  $<TARGET_OBJECTS:nmr_planning_objects>)
target_include_directories(ffplan PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ffplan PRIVATE nmr_common)
nmr_target_defaults(ffplan)
if(NOT NMR_SANITIZE AND NOT NMR_FUZZ)
  target_link_options(ffplan PRIVATE -static)
endif()
set_target_properties(ffplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS nmr_planning
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS ffplan
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ffplan kept running between problems: one problem per request on
# stdin/stdout (its client is PlannerSession, cmake/planning_client.cmake).
add_executable(ffplan_serve src/planning/ffplan_serve_main.cpp
  src/planning/ffplan_allocator.cpp)
target_link_libraries(ffplan_serve PRIVATE nmr_planning)
nmr_target_defaults(ffplan_serve)
set_target_properties(ffplan_serve PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ffplan_serve
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(test grounding search symmetry ffplan hostile_input)
    nmr_add_gtest(planning_${test}_test SANITIZE
      SOURCES test/unit/planning/${test}_test.cpp
      LIBRARIES nmr_planning)
  endforeach()
  # The installed executable itself, on a plan and on an unsolvable problem.
  add_test(NAME ffplan_executable_plan
    COMMAND ffplan -o ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/ipc/gripper/domain.pddl
                   -f ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/ipc/gripper/p01.pddl)
  set_tests_properties(ffplan_executable_plan PROPERTIES
    PASS_REGULAR_EXPRESSION "ff: found legal plan as follows")
  add_test(NAME ffplan_executable_unsolvable
    COMMAND ffplan -o ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/fork/domain.pddl
                   -f ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/fork/unsolvable.pddl)
  set_tests_properties(ffplan_executable_unsolvable PROPERTIES WILL_FAIL TRUE)
  # Exit 5, internal error: out of memory, on childsnack p01 searched without
  # symmetry pruning under a 40 MB address-space limit (the search fills it
  # long before any plan, whatever the machine's speed).
  add_test(NAME ffplan_executable_out_of_memory
    COMMAND sh -c "ulimit -v 40000; err=$(\"$0\" -E -S -o \"$1\" -f \"$2\" 2>&1 >/dev/null); code=$?; echo \"exit $code: $err\"; [ $code -eq 5 ] && echo \"$err\" | grep -q 'ff: internal error: out of memory'"
      $<TARGET_FILE:ffplan>
      ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/ipc/childsnack-sat14-strips/domain.pddl
      ${CMAKE_CURRENT_SOURCE_DIR}/test/data/pddl/ipc/childsnack-sat14-strips/p01.pddl)
  # -t bounds the whole run: a domain file that never comes (a FIFO nobody
  # writes to blocks open() for ever) ends with exit 4 by the watchdog.
  add_test(NAME ffplan_executable_time_limit_while_reading
    COMMAND sh -c "d=$(mktemp -d); mkfifo \"$d/domain.pddl\"; \"$0\" -t 0.5 -o \"$d/domain.pddl\" -f \"$d/domain.pddl\" 2>\"$d/err\"; code=$?; err=$(cat \"$d/err\"); rm -rf \"$d\"; echo \"exit $code: $err\"; [ $code -eq 4 ] && [ \"$err\" = 'ff: time limit of 0.5 seconds reached, no plan found' ]"
      $<TARGET_FILE:ffplan>)
  set_tests_properties(ffplan_executable_time_limit_while_reading PROPERTIES
    TIMEOUT 60)
  # 400,000 nested lists: exit 2 naming file, line and column, no crash.
  add_test(NAME ffplan_executable_deep_nesting
    COMMAND sh -c "d=$(mktemp -d); f=\"$d/deep.pddl\"; { printf '%400000s' '' | tr ' ' '('; printf '%400000s' '' | tr ' ' ')'; } >\"$f\"; err=$(\"$0\" -o \"$f\" -f \"$f\" 2>&1 >/dev/null); code=$?; rm -rf \"$d\"; echo \"exit $code: $err\"; [ $code -eq 2 ] && [ \"$err\" = \"$f:1:1001: syntax error: lists nested deeper than 1000 levels\" ]"
      $<TARGET_FILE:ffplan>)
endif()

# The fuzzer of the PDDL parser, grounding and validator (cmake/fuzz.cmake).
nmr_add_fuzz_target(pddl
  SOURCES test/fuzz/pddl_fuzzer.cpp
  LIBRARIES nmr_planning
  SEEDS test/data/pddl pddl
  DICT test/fuzz/pddl.dict
  MAX_LEN 65536
  # The 385 inputs of the corpus are most of the regression run's time
  # (about 3.5 minutes with 500 mutations on a busy machine).
  REGRESSION_RUNS 200)

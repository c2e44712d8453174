cmake_minimum_required(VERSION 3.16)
project(nmr_deliberation VERSION 0.1.0 LANGUAGES CXX)

option(NMR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NMR_FUZZ "Build the libFuzzer targets (clang++; cmake/fuzz.cmake)" OFF)
# compile_commands.json in the build folder, for scripts/tidy (clang-tidy)
# and editors.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# catkin snapshots the environment of the devel space when it is found
# (catkin_generated/setup_cached.sh, which ctest runs every test under), and
# it puts a folder on PYTHONPATH only if the folder exists then. On a first
# configure the generated Python messages do not exist yet, so a Python test
# node would not find nmr_deliberation.msg: create the folder first.
if(NOT DEFINED CATKIN_DEVEL_PREFIX)
  set(CATKIN_DEVEL_PREFIX ${CMAKE_BINARY_DIR}/devel)
endif()
file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/python3/dist-packages)
find_package(catkin REQUIRED COMPONENTS
  roscpp
  roslib
  std_msgs
  diagnostic_msgs
  rosgraph_msgs
  message_generation
)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SWIPL REQUIRED IMPORTED_TARGET swipl)

add_message_files(
  FILES
  BlockedDefault.msg
  DataValue.msg
  DataValues.msg
  Decision.msg
  ResourceState.msg
  ResourceStates.msg
  SkillStatus.msg
  SkillTrigger.msg
)
add_service_files(
  FILES
  Explain.srv
  GetExtension.srv
  ReloadRules.srv
  RollbackRules.srv
  WhatIf.srv
  Reset.srv
)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  # Every library installed (cmake/*.cmake), so that a package depending on
  # this one links what it includes.
  LIBRARIES nmr_contract nmr_reasoning nmr_pddl nmr_planning
            nmr_planner_client nmr_planner_session nmr_decision nmr_sim
            nmr_decision_node nmr_auv_sim_node
  CATKIN_DEPENDS roscpp roslib std_msgs diagnostic_msgs rosgraph_msgs
                 message_runtime
  # include/nmr_deliberation/sim/*.h include <Eigen/Core>
  DEPENDS EIGEN3
)

# Compile options every target of this package gets: C++17, warnings as
# errors, and the sanitizers when NMR_SANITIZE is on; with NMR_FUZZ, the
# sanitizers and libFuzzer's coverage instrumentation.
function(nmr_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(NMR_FUZZ)
    target_compile_options(${target} PRIVATE
      -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  elseif(NMR_SANITIZE)
    target_compile_options(${target} PRIVATE
      -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# nmr_add_gtest(NAME SOURCES src... [LIBRARIES lib...] [SANITIZE])
# A GTest unit test. SANITIZE marks a test that runs under ASan/UBSan: the
# target `sanitize_tests` builds those, and they carry the ctest label
# `sanitize` (scripts/test runs them in a second, sanitized build).
if(CATKIN_ENABLE_TESTING)
  add_custom_target(sanitize_tests)
endif()
function(nmr_add_gtest name)
  cmake_parse_arguments(arg "SANITIZE" "" "SOURCES;LIBRARIES" ${ARGN})
  catkin_add_gtest(${name} ${arg_SOURCES}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} ${arg_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NMR_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  nmr_target_defaults(${name})
  if(arg_SANITIZE)
    add_dependencies(sanitize_tests ${name})
    set_tests_properties(_ctest_${PROJECT_NAME}_gtest_${name}
      PROPERTIES LABELS sanitize)
  endif()
endfunction()

add_library(nmr_common INTERFACE)
target_include_directories(nmr_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(nmr_common INTERFACE cxx_std_17)

# Each layer of doc/design.md lists its sources, executables and tests in a file
# of its own.
include(cmake/fuzz.cmake)
include(cmake/contract.cmake)
include(cmake/reasoning.cmake)
include(cmake/reasoning_tests.cmake)
include(cmake/pddl.cmake)
include(cmake/planning.cmake)
include(cmake/planning_client.cmake)
include(cmake/theory.cmake)
include(cmake/decision.cmake)
include(cmake/sim.cmake)
include(cmake/node.cmake)
include(cmake/mission.cmake)
include(cmake/bench.cmake)
include(cmake/tools.cmake)
include(cmake/replay.cmake)

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(common_expected_test SANITIZE
    SOURCES test/unit/common/expected_test.cpp
    LIBRARIES nmr_common)
  nmr_add_gtest(common_private_dir_test SANITIZE
    SOURCES test/unit/common/private_dir_test.cpp
    LIBRARIES nmr_common)
  nmr_add_gtest(common_arguments_test SANITIZE
    SOURCES test/unit/common/arguments_test.cpp
    LIBRARIES nmr_common)
  # Every relative link of README.md and doc/ names a file and heading
  # that exist.
  add_test(NAME docs_links_test
    COMMAND /usr/bin/python3 -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/docs/links_test.py
            ${CMAKE_CURRENT_SOURCE_DIR})
  # README.md, doc/, config/ and launch/ name the skill layer's topics
  # relative, as the nodes use them.
  add_test(NAME docs_topic_names_test
    COMMAND /usr/bin/python3 -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/docs/topic_names_test.py
            ${CMAKE_CURRENT_SOURCE_DIR})
  # package.xml, the find_package calls, the scripts' imports and
  # scripts/debian-packages.txt name the same dependencies.
  add_test(NAME package_dependencies_test
    COMMAND /usr/bin/python3 -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/package/dependencies_test.py
            ${CMAKE_CURRENT_SOURCE_DIR})
  # The launch files as roslaunch loads them: clear_params, every
  # parameter an argument, one clock in a fleet.
  add_test(NAME launch_files_test
    COMMAND /usr/bin/python3 -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/package/launch_files_test.py
            ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(launch_files_test PROPERTIES
    ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR}")
endif()

install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY rules pddl config launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The scripts the launch files run, and the report with its modules.
# Installed as they are (catkin_install_python would also put a relay of
# each in the devel space, where rosrun then finds two of them: the relay
# and the script in the package's scripts/).
install(PROGRAMS
  scripts/mission_monitor
  scripts/start_after_subscribers
  scripts/mission_report
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/mission_timeline.py scripts/plot_mission.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Reasoning layer: the embedded SWI-Prolog default-logic engine (ROS-free).
add_library(nmr_reasoning
  src/reasoning/engine.cpp
  src/reasoning/extension.cpp)
target_include_directories(nmr_reasoning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_reasoning PUBLIC nmr_common PRIVATE PkgConfig::SWIPL)
nmr_target_defaults(nmr_reasoning)
install(TARGETS nmr_reasoning
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Embeds SWI-Prolog: not run under the sanitizers.
  nmr_add_gtest(reasoning_engine_test
    SOURCES test/unit/reasoning/engine_test.cpp
    LIBRARIES nmr_reasoning)
  nmr_add_gtest(reasoning_engine_lifecycle_test
    SOURCES test/unit/reasoning/engine_lifecycle_test.cpp
    LIBRARIES nmr_reasoning)
endif()

if(CATKIN_ENABLE_TESTING)
  # The plunit tests of the engine's Prolog modules (rules/nmr/*.plt).
  find_program(NMR_SWIPL_EXECUTABLE swipl REQUIRED)
  add_test(NAME reasoning_plunit
    COMMAND ${NMR_SWIPL_EXECUTABLE} -q --on-error=status
            -g "load_test_files([]),run_tests" -t halt
            ${CMAKE_CURRENT_SOURCE_DIR}/rules/nmr/engine.pl)
endif()

# PDDL as data (ROS-free): the parsed domain and problem (pddl.h), the
# parser, the writer, plans and the plan validator. A library of its own, so
# that the decision layer reads the domain and checks a plan without the
# grounding and search of the planner (cmake/planning.cmake).
#
# Compiled once, into an object library that the shared library nmr_pddl and
# the statically linked ffplan (cmake/planning.cmake) both use.
add_library(nmr_pddl_objects OBJECT
  src/planning/pddl_parser.cpp
  src/planning/pddl_writer.cpp
  src/planning/plan.cpp
  src/planning/validator.cpp
)
target_include_directories(nmr_pddl_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(nmr_pddl_objects PUBLIC nmr_common)
set_target_properties(nmr_pddl_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
nmr_target_defaults(nmr_pddl_objects)

add_library(nmr_pddl $<TARGET_OBJECTS:nmr_pddl_objects>)
target_include_directories(nmr_pddl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nmr_pddl PUBLIC nmr_common)
nmr_target_defaults(nmr_pddl)
install(TARGETS nmr_pddl
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(planning_pddl_parser_test SANITIZE
    SOURCES test/unit/planning/pddl_parser_test.cpp
    LIBRARIES nmr_pddl)
endif()

# ROS nodes: the only code that includes ros/ros.h.

# The decision node's bridge: message conversion, parameters, the node.
add_library(nmr_decision_node
  src/node/decision_node.cpp
  src/node/msg_conversion.cpp
  src/node/parameters.cpp
)
target_include_directories(nmr_decision_node PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(nmr_decision_node SYSTEM PUBLIC
  ${catkin_INCLUDE_DIRS})
target_link_libraries(nmr_decision_node PUBLIC nmr_decision nmr_contract
  ${catkin_LIBRARIES})
add_dependencies(nmr_decision_node
  ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
if(TARGET ffplan)
  # Where the node finds ffplan when it is not next to its own executable.
  target_compile_definitions(nmr_decision_node PRIVATE
    NMR_FFPLAN_PATH="$<TARGET_FILE:ffplan>")
endif()
if(TARGET nmr_eval)
  # Likewise nmr_eval and nmr_lint (cmake/tools.cmake), which check a theory
  # before a reload.
  target_compile_definitions(nmr_decision_node PRIVATE
    NMR_EVAL_PATH="$<TARGET_FILE:nmr_eval>"
    NMR_LINT_PATH="$<TARGET_FILE:nmr_lint>")
endif()
nmr_target_defaults(nmr_decision_node)
set_target_properties(nmr_decision_node PROPERTIES
  POSITION_INDEPENDENT_CODE ON)

add_executable(decision_node src/node/decision_node_main.cpp)
target_link_libraries(decision_node PRIVATE nmr_decision_node)
if(TARGET ffplan)
  add_dependencies(decision_node ffplan ffplan_serve)
endif()
if(TARGET nmr_eval)
  add_dependencies(decision_node nmr_eval nmr_lint)
endif()
nmr_target_defaults(decision_node)

install(TARGETS nmr_decision_node decision_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(node_msg_conversion_test
    SOURCES test/unit/node/msg_conversion_test.cpp
    LIBRARIES nmr_decision_node)
  # The decision node's service answers, without a master.
  nmr_add_gtest(node_decision_node_test
    SOURCES test/unit/node/decision_node_test.cpp
    LIBRARIES nmr_decision_node)
endif()

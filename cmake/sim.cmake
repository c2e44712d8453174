# Simulated AUV: core library (ROS-free) and its skill node.

add_library(nmr_sim
  src/sim/auv_simulator.cpp
  src/sim/resources.cpp
  src/sim/scenario.cpp
  src/sim/skill.cpp
  src/sim/skill_executor.cpp
  src/sim/vehicle.cpp
  src/sim/vehicle_config.cpp
)
target_include_directories(nmr_sim
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src/sim
    # yaml_fields.h, the YAML field readers nmr_contract holds.
    ${CMAKE_CURRENT_SOURCE_DIR}/src/contract
)
target_link_libraries(nmr_sim
  PUBLIC nmr_common nmr_contract Eigen3::Eigen
  PRIVATE yaml-cpp
)
nmr_target_defaults(nmr_sim)
set_target_properties(nmr_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS nmr_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(sim_vehicle_test SANITIZE
    SOURCES test/unit/sim/vehicle_test.cpp
    LIBRARIES nmr_sim)
  nmr_add_gtest(sim_resources_test SANITIZE
    SOURCES test/unit/sim/resources_test.cpp
    LIBRARIES nmr_sim)
  nmr_add_gtest(sim_config_test SANITIZE
    SOURCES test/unit/sim/config_test.cpp
    LIBRARIES nmr_sim)
  nmr_add_gtest(sim_skills_test SANITIZE
    SOURCES test/unit/sim/skills_test.cpp
    LIBRARIES nmr_sim)
  nmr_add_gtest(sim_faults_test SANITIZE
    SOURCES test/unit/sim/faults_test.cpp
    LIBRARIES nmr_sim)
  nmr_add_gtest(sim_mission_run_test SANITIZE
    SOURCES test/unit/sim/mission_run_test.cpp
    LIBRARIES nmr_sim)
endif()

# The skill node: the ROS bridge (a library, so that its pure conversions
# and parameter checks are unit-tested) and its executable.
add_library(nmr_auv_sim_node
  src/node/auv_sim_node.cpp
)
target_include_directories(nmr_auv_sim_node PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CATKIN_DEVEL_PREFIX}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(nmr_auv_sim_node SYSTEM PUBLIC
  ${catkin_INCLUDE_DIRS})
target_link_libraries(nmr_auv_sim_node PUBLIC nmr_sim ${catkin_LIBRARIES})
add_dependencies(nmr_auv_sim_node
  ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
nmr_target_defaults(nmr_auv_sim_node)
set_target_properties(nmr_auv_sim_node PROPERTIES
  POSITION_INDEPENDENT_CODE ON)

add_executable(auv_sim_node src/node/auv_sim_node_main.cpp)
target_link_libraries(auv_sim_node PRIVATE nmr_auv_sim_node)
nmr_target_defaults(auv_sim_node)

install(TARGETS nmr_auv_sim_node auv_sim_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Links roscpp, so not under the sanitizers.
  nmr_add_gtest(sim_node_test
    SOURCES test/unit/sim/auv_sim_node_test.cpp
    LIBRARIES nmr_auv_sim_node yaml-cpp)
endif()

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(sim_random_run_test SANITIZE
    SOURCES test/unit/sim/random_run_test.cpp
    LIBRARIES nmr_sim)
endif()

# Simulated AUV: the core library (ROS-free); its skill node is
# cmake/node.cmake's.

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

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(sim_random_run_test SANITIZE
    SOURCES test/unit/sim/random_run_test.cpp
    LIBRARIES nmr_sim)
endif()

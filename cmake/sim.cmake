# Simulated AUV: core library (ROS-free) and its skill node.

add_library(nmr_sim
  src/sim/auv_simulator.cpp
  src/sim/mission.cpp
  src/sim/resources.cpp
  src/sim/scenario.cpp
  src/sim/skill.cpp
  src/sim/skill_executor.cpp
  src/sim/vehicle.cpp
  src/sim/vehicle_config.cpp
  src/sim/yaml_fields.cpp
)
target_include_directories(nmr_sim
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src/sim
)
target_link_libraries(nmr_sim
  PUBLIC nmr_common Eigen3::Eigen
  PRIVATE yaml-cpp
)
nmr_target_defaults(nmr_sim)
set_target_properties(nmr_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS nmr_sim
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

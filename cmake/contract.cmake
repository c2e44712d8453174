# The skill-layer contract as data (config/contract/*.yaml) and the mission
# files (config/missions/*.yaml): a ROS-free library of its own, which the
# simulator, the decision code and the designer tools link without depending
# on each other. It also holds the YAML field readers that the simulator's
# configuration files share.
add_library(nmr_contract
  src/contract/contract.cpp
  src/contract/mission.cpp
  src/contract/yaml_fields.cpp
)
target_include_directories(nmr_contract
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src/contract
)
target_link_libraries(nmr_contract PUBLIC nmr_common Eigen3::Eigen PRIVATE yaml-cpp)
nmr_target_defaults(nmr_contract)
set_target_properties(nmr_contract PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS nmr_contract
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(contract_test SANITIZE
    SOURCES test/unit/contract/contract_test.cpp
    LIBRARIES nmr_contract)
  nmr_add_gtest(contract_mission_test SANITIZE
    SOURCES test/unit/contract/mission_test.cpp
    LIBRARIES nmr_contract)
endif()

# The contract against the simulator, the PDDL domain and the decision
# cycle's failure causes. nmr_sim, nmr_pddl and nmr_decision are defined
# in later files; a link to them resolves at generation time.
if(CATKIN_ENABLE_TESTING)
  nmr_add_gtest(contract_agreement_test
    SOURCES test/unit/contract/agreement_test.cpp
    LIBRARIES nmr_contract nmr_sim nmr_pddl nmr_decision)
endif()

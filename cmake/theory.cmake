# The AUV theory and domain: checks that every shipped rule and PDDL file loads and behaves.
#
# The tests embed SWI-Prolog (one engine per test binary): not run under the
# sanitizers. They read the shipped rules/auv/*.pl, pddl/auv_domain.pddl and
# config/missions/two_transects.yaml.
# nmr_decision (mission facts, problem writer) is defined later, in
# cmake/decision.cmake; a link to it resolves at generation time.
if(CATKIN_ENABLE_TESTING AND TARGET nmr_reasoning)
  nmr_add_gtest(auv_theory_test
    SOURCES test/unit/theory/auv_theory_test.cpp
            test/unit/theory/auv_properties_test.cpp
    LIBRARIES nmr_reasoning nmr_decision GTest::gmock)
endif()

# The theory with the domain and the package's planner, cycle by cycle, and
# decision::Deliberator running the same cycle.
if(CATKIN_ENABLE_TESTING AND TARGET nmr_reasoning AND TARGET ffplan)
  nmr_add_gtest(auv_cycle_test
    SOURCES test/unit/theory/auv_cycle_test.cpp
    LIBRARIES nmr_reasoning nmr_decision nmr_planning GTest::gmock)
  add_dependencies(auv_cycle_test ffplan)
  target_compile_definitions(auv_cycle_test PRIVATE
    NMR_FFPLAN="$<TARGET_FILE:ffplan>")
endif()

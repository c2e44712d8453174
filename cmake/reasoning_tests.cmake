# Tests and benchmark of the reasoning engine.

if(CATKIN_ENABLE_TESTING)
  # The brute-force reference of the extension semantics, checked on its own.
  nmr_add_gtest(reasoning_brute_force_test SANITIZE
    SOURCES test/unit/reasoning/brute_force_test.cpp
            test/unit/reasoning/brute_force.cpp
    LIBRARIES nmr_common)
endif()

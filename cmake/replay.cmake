# nmr_replay, the decision replay for rule designers (doc/replay.md): the
# cycles of a decision trace run again with other rule files.
if(TARGET nmr_decision AND TARGET nmr_eval_support)
  # replay.h sits next to its two users: no include folder to export.
  add_library(nmr_replay_support STATIC src/decision/replay.cpp)
  target_link_libraries(nmr_replay_support
    PUBLIC nmr_decision PRIVATE nlohmann_json::nlohmann_json)
  nmr_target_defaults(nmr_replay_support)

  add_executable(nmr_replay src/decision/nmr_replay_main.cpp)
  target_link_libraries(nmr_replay PRIVATE nmr_replay_support nmr_eval_support)
  target_compile_definitions(nmr_replay PRIVATE
    NMR_DEFAULT_NMR_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules/nmr"
    NMR_DEFAULT_FFPLAN="$<TARGET_FILE:ffplan>")
  nmr_target_defaults(nmr_replay)
  set_target_properties(nmr_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  add_dependencies(nmr_replay ffplan)
  if(TARGET ffplan_serve)
    add_dependencies(nmr_replay ffplan_serve)
  endif()
  install(TARGETS nmr_replay
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING AND TARGET nmr_replay)
  # nmr_replay on a trace of the demo (test/data/replay/README.md): the
  # shipped rules change nothing, rule changes exactly their cycles, bad
  # traces are named.
  add_test(NAME decision_nmr_replay_cli
    COMMAND ${PYTHON_EXECUTABLE} -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/decision/nmr_replay_cli_test.py
            $<TARGET_FILE:nmr_replay> ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(CATKIN_ENABLE_TESTING AND TARGET nmr_replay)
  # scripts/bag_to_trace: a bag of Decision messages becomes a trace that
  # replays; it imports the package's generated Python messages.
  add_test(NAME decision_bag_to_trace
    COMMAND ${PYTHON_EXECUTABLE} -B
            ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/decision/bag_to_trace_test.py
            $<TARGET_FILE:nmr_replay> ${CMAKE_CURRENT_SOURCE_DIR}
            ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
endif()

# libFuzzer targets, built when NMR_FUZZ is on (with clang++: configure with
# -DNMR_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; scripts/fuzz does). Every target
# of the package is then compiled with coverage instrumentation for libFuzzer
# and with ASan and UBSan (nmr_target_defaults), so that the libraries a fuzz
# target links are explored and checked too.
#
# nmr_add_fuzz_target(NAME
#                     SOURCES src...
#                     [LIBRARIES lib...]
#                     [SEEDS dir...]
#                     [DICT file]
#                     [MAX_LEN bytes]
#                     [REGRESSION_RUNS n])
# declares the fuzzer fuzz_NAME (sources usually in test/fuzz/). Its corpus is
# test/fuzz/corpus/NAME/, committed: the inputs a campaign found that reach new
# code, minimised with -merge=1, and every input that ever crashed it. SEEDS
# are folders of inputs read (recursively, never written) at the start of a
# campaign. The target `fuzz_targets` builds every fuzzer; scripts/fuzz runs
# campaigns. With CATKIN_ENABLE_TESTING, the ctest test fuzz_NAME_regression
# (label `fuzz`) runs every input of the corpus, then REGRESSION_RUNS
# (default 1000) mutations of it with a fixed seed: a crash input kept in the
# corpus fails it until the fault is fixed.
#
# Each fuzzer's options are written next to it, in fuzz_NAME.options (one
# "key value" a line: dict, max_len, corpus, seeds), for scripts/fuzz.
if(NOT NMR_FUZZ)
  function(nmr_add_fuzz_target)
  endfunction()
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "NMR_FUZZ needs clang++ (libFuzzer): configure with "
    "-DCMAKE_CXX_COMPILER=clang++, found ${CMAKE_CXX_COMPILER_ID}")
endif()

add_custom_target(fuzz_targets)

function(nmr_add_fuzz_target name)
  cmake_parse_arguments(arg "" "DICT;MAX_LEN;REGRESSION_RUNS"
    "SOURCES;LIBRARIES;SEEDS" ${ARGN})
  if(NOT arg_MAX_LEN)
    set(arg_MAX_LEN 65536)
  endif()
  if(NOT arg_REGRESSION_RUNS)
    set(arg_REGRESSION_RUNS 1000)
  endif()
  set(target fuzz_${name})
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  nmr_target_defaults(${target})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_targets ${target})

  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/corpus/${name})
  set(options "corpus ${corpus}\nmax_len ${arg_MAX_LEN}\n")
  if(arg_DICT)
    string(APPEND options "dict ${CMAKE_CURRENT_SOURCE_DIR}/${arg_DICT}\n")
  endif()
  foreach(seed ${arg_SEEDS})
    string(APPEND options "seeds ${CMAKE_CURRENT_SOURCE_DIR}/${seed}\n")
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${target}.options "${options}")

  if(CATKIN_ENABLE_TESTING)
    set(dict_arg "")
    if(arg_DICT)
      set(dict_arg -dict=${CMAKE_CURRENT_SOURCE_DIR}/${arg_DICT})
    endif()
    add_test(NAME ${target}_regression
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/regression
              $<TARGET_FILE:${target}> ${corpus} ${arg_REGRESSION_RUNS}
              -max_len=${arg_MAX_LEN} ${dict_arg})
    set_tests_properties(${target}_regression PROPERTIES LABELS fuzz)
  endif()
endfunction()

# Fuzzing (docs/fuzzing.md). The entry functions of fuzz/entries are a small library that the
# normal test suite links too (tests/unit/io/test_fuzz_regressions.cpp feeds fuzz/regressions/
# and fuzz/corpus/ through them); the libFuzzer targets fuzz_<reader> are built only with
# UAVDYN_BUILD_FUZZERS=ON under clang (preset `fuzz`, which instruments the library with
# -fsanitize=fuzzer-no-link,address,undefined).

add_library(uavdyn_fuzz_entries STATIC entries/feed_scenario.cpp entries/feed_tables.cpp
                                       entries/feed_geodesy_lines.cpp ${PROJECT_SOURCE_DIR}/apps/uavdyn/line_reader.cpp
                                       ${PROJECT_SOURCE_DIR}/apps/uavdyn/geo_conversions.cpp)
target_include_directories(uavdyn_fuzz_entries PUBLIC entries
                           PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/apps/uavdyn)
target_link_libraries(uavdyn_fuzz_entries PUBLIC uavdyn PRIVATE fmt::fmt yaml-cpp uavdyn_warnings)

if(UAVDYN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UAVDYN_BUILD_FUZZERS needs clang (libFuzzer): use the preset `fuzz` (clang++-14)")
  endif()
  set(UAVDYN_FUZZ_TARGETS scenario airframe control_table geodesy_lines csv_log)
  foreach(target ${UAVDYN_FUZZ_TARGETS})
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE uavdyn_fuzz_entries uavdyn_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(fuzzers)
  list(TRANSFORM UAVDYN_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE fuzz_executables)
  add_dependencies(fuzzers ${fuzz_executables})
endif()

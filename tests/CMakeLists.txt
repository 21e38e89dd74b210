# Tests: one GoogleTest executable per area of tests/unit, one for tests/reference, plus the CLI
# runs of tests/cli and the find_package consumer of tests/consumer.
find_package(GTest REQUIRED)
include(GoogleTest)

set(UAVDYN_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Shared test support (allocation counting); linked into every test program.
add_library(uavdyn_test_support STATIC support/allocation_counter.cpp)
target_include_directories(uavdyn_test_support PUBLIC support)
target_link_libraries(uavdyn_test_support PRIVATE uavdyn_warnings)

function(uavdyn_add_test_dir name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE uavdyn uavdyn_test_support GTest::gtest GTest::gtest_main uavdyn_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE UAVDYN_TEST_DATA_DIR="${UAVDYN_TEST_DATA_DIR}"
                                             UAVDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

file(GLOB unit_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(area_dir ${unit_areas})
  if(IS_DIRECTORY ${area_dir})
    get_filename_component(area ${area_dir} NAME)
    set(extra_libs "")
    if(EXISTS ${area_dir}/libs.cmake)
      include(${area_dir}/libs.cmake) # may set extra_libs
    endif()
    uavdyn_add_test_dir(test_${area} ${area_dir} ${extra_libs})
  endif()
endforeach()

set(extra_libs "")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reference/libs.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/reference/libs.cmake)
endif()
uavdyn_add_test_dir(test_reference ${CMAKE_CURRENT_SOURCE_DIR}/reference ${extra_libs})

add_subdirectory(cli)
add_subdirectory(consumer)

# The layering of the library (docs/architecture.md): an upward include fails, and the check itself
# is shown to catch one.
add_test(NAME layering.NoUpwardIncludes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering.TheCheckCatchesAnUpwardInclude
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py --self-test)
set_tests_properties(layering.NoUpwardIncludes layering.TheCheckCatchesAnUpwardInclude PROPERTIES LABELS unit)

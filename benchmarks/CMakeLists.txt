# Google Benchmark programs; each reports ns per call or steps per second.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE uavdyn benchmark::benchmark benchmark::benchmark_main uavdyn_warnings)
  target_compile_definitions(${name} PRIVATE UAVDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# bench_sitl drives a real `uavdyn sitl` process: the CLI of this build tree unless $UAVDYN_CLI.
if(TARGET bench_sitl AND TARGET uavdyn_cli)
  target_compile_definitions(bench_sitl PRIVATE UAVDYN_CLI_PATH="$<TARGET_FILE:uavdyn_cli>")
  add_dependencies(bench_sitl uavdyn_cli)
endif()

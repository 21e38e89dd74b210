# Extra libraries of test_loop: the loop area's internal headers (src/loop/internal), for the
# test of fast_atan2 (test_fast_atan2.cpp).
if(NOT TARGET uavdyn_loop_internal_headers)
  add_library(uavdyn_loop_internal_headers INTERFACE)
  target_include_directories(uavdyn_loop_internal_headers INTERFACE ${PROJECT_SOURCE_DIR}/src)
endif()
set(extra_libs uavdyn_loop_internal_headers)

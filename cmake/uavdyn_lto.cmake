# Link-time optimization of Release builds. The derivative evaluation runs through small functions
# in many translation units (air data, gust, mixer, atmosphere, wind, gravity); LTO inlines them
# across units (BM_AerosondeRk4Step about 13 % faster when it was added). The library's objects
# are fat (machine code besides the IR), so the installed archive also links into projects built
# without LTO.
#
# uavdyn_lto(TARGET) turns it on for one target: the library and the programs whose speed users get
# (the CLI, the benchmarks; pybind11_add_module does the same for the Python module itself). The
# test programs link the fat objects' machine code without it: each of their LTO links took 30 to
# 60 s of CI's release build, for code that only checks results.
option(UAVDYN_LTO "Link-time optimization in Release builds" ON)
set(UAVDYN_LTO_ACTIVE OFF)
if(UAVDYN_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT UAVDYN_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT uavdyn_ipo_supported OUTPUT uavdyn_ipo_output LANGUAGES CXX)
  if(uavdyn_ipo_supported)
    set(UAVDYN_LTO_ACTIVE ON)
    set(UAVDYN_FAT_LTO_OBJECTS $<$<CXX_COMPILER_ID:GNU>:-ffat-lto-objects>)
  else()
    message(WARNING "UAVDYN_LTO: link-time optimization is not supported here: ${uavdyn_ipo_output}")
  endif()
endif()

function(uavdyn_lto target)
  if(UAVDYN_LTO_ACTIVE)
    set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endfunction()

# Link-time optimization of Release builds. The derivative evaluation runs through small functions
# in many translation units (air data, gust, mixer, atmosphere, wind, gravity); LTO inlines them
# across units (BM_AerosondeRk4Step about 13 % faster when it was added). The library's objects
# are fat (machine code besides the IR), so the installed archive also links into projects built
# without LTO.
option(UAVDYN_LTO "Link-time optimization in Release builds" ON)
if(UAVDYN_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT UAVDYN_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT uavdyn_ipo_supported OUTPUT uavdyn_ipo_output LANGUAGES CXX)
  if(uavdyn_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    set(UAVDYN_FAT_LTO_OBJECTS $<$<CXX_COMPILER_ID:GNU>:-ffat-lto-objects>)
  else()
    message(WARNING "UAVDYN_LTO: link-time optimization is not supported here: ${uavdyn_ipo_output}")
  endif()
endif()

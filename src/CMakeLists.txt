# The uavdyn library: one folder per area, sources found by glob so that areas stay independent.
find_package(yaml-cpp REQUIRED)
# libxml2 reads DAVE-ML (src/daveml/parse.cpp): Debian's standard XML parser, with the line of every
# element (xmlGetLineNo) for the error messages and no network or external-entity access. Not
# linked: parse.cpp opens it when the first DAVE-ML file is read (src/daveml/internal/
# libxml2_library.hpp), since linking it (with ICU) cost every process about 2 ms of start-up.
find_package(LibXml2 REQUIRED)
uavdyn_soname(UAVDYN_LIBXML2_SONAME "${LIBXML2_LIBRARY}")
set(UAVDYN_LIBXML2_SONAME "${UAVDYN_LIBXML2_SONAME}" PARENT_SCOPE)  # the .deb depends on its package
file(GLOB_RECURSE UAVDYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(uavdyn ${UAVDYN_SOURCES})
add_library(uavdyn::uavdyn ALIAS uavdyn)
target_include_directories(uavdyn
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavdyn PUBLIC Eigen3::Eigen PRIVATE fmt::fmt yaml-cpp ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:uavdyn_warnings>)
target_include_directories(uavdyn SYSTEM PRIVATE ${LIBXML2_INCLUDE_DIRS})
set_property(SOURCE daveml/parse.cpp APPEND PROPERTY COMPILE_DEFINITIONS UAVDYN_LIBXML2_SONAME="${UAVDYN_LIBXML2_SONAME}")
target_compile_features(uavdyn PUBLIC cxx_std_20)
set_target_properties(uavdyn PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(uavdyn PRIVATE ${UAVDYN_FAT_LTO_OBJECTS})  # empty without LTO (cmake/uavdyn_lto.cmake)
# The library never reads errno: sqrt compiles to the instruction alone, without the branch to the
# library call that would set errno for a negative argument (the result is the same NaN).
target_compile_options(uavdyn PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)

# HDF5 (Debian's libhdf5-dev, the C API) for the ensemble's saved trajectories (uavdyn mc
# --trajectories, src/ensemble/trajectory_file.cpp). Without it the library builds and the
# trajectory file is refused with a message.
option(UAVDYN_WITH_HDF5 "Write ensemble trajectories as HDF5 when libhdf5 is found (uavdyn mc --trajectories)" ON)
set(UAVDYN_HAVE_HDF5 OFF)
if(UAVDYN_WITH_HDF5)
  enable_language(C)  # FindHDF5 checks the C wrapper
  find_package(HDF5 COMPONENTS C)
  if(HDF5_FOUND)
    set(UAVDYN_HAVE_HDF5 ON)
    message(STATUS "uavdyn mc: HDF5 ${HDF5_VERSION} found: --trajectories writes HDF5")
    # The shared libhdf5 by path (not the imported target, so that the exported package needs no
    # find_dependency(HDF5)); the rest of HDF5_C_LIBRARIES (zlib, curl, static libdl.a ...) are
    # its own dependencies, needed only to link HDF5 statically.
    set(UAVDYN_HDF5_LIBRARIES ${HDF5_C_LIBRARIES})
    list(FILTER UAVDYN_HDF5_LIBRARIES INCLUDE REGEX "hdf5")
    list(GET UAVDYN_HDF5_LIBRARIES 0 UAVDYN_HDF5_LIBRARY)
    # Not linked: trajectory_file.cpp loads it with dlopen when a trajectory file is written
    # (src/ensemble/internal/hdf5_library.hpp), since linking it (with libcurl, GnuTLS, Kerberos ...)
    # was most of every process's start-up.
    uavdyn_soname(UAVDYN_HDF5_SONAME "${UAVDYN_HDF5_LIBRARY}")
    message(STATUS "uavdyn mc: HDF5 loaded at run time as ${UAVDYN_HDF5_SONAME}")
    set(UAVDYN_HDF5_SONAME "${UAVDYN_HDF5_SONAME}" PARENT_SCOPE)  # the .deb recommends its package
    target_include_directories(uavdyn SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
    target_compile_definitions(uavdyn PRIVATE UAVDYN_HAVE_HDF5 ${HDF5_C_DEFINITIONS})
    set_property(SOURCE ensemble/trajectory_file.cpp APPEND PROPERTY COMPILE_DEFINITIONS
                 UAVDYN_HDF5_SONAME="${UAVDYN_HDF5_SONAME}")
  else()
    message(STATUS "uavdyn mc: HDF5 not found: no --trajectories (apt-get install libhdf5-dev, or "
                   "-DUAVDYN_WITH_HDF5=OFF to silence this)")
  endif()
endif()

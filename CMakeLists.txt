cmake_minimum_required(VERSION 3.25)
project(uavdyn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Six-degree-of-freedom flight dynamics of fixed-wing UAVs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Built as a subproject (add_subdirectory, FetchContent) uavdyn builds the library and the CLI
# only: the tests, benchmarks, Python module and package tests default to off there.
option(UAVDYN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(UAVDYN_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(UAVDYN_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(UAVDYN_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(UAVDYN_BUILD_PYTHON "Build the Python package (pybind11 module uavdyn._uavdyn)" ${PROJECT_IS_TOP_LEVEL})
# The wheel, the Debian package and the add_subdirectory/FetchContent consumers (tests/packaging,
# CTest label "packaging"): minutes of build on two cores, so CI runs them once, in the release
# preset (the debug-asan preset turns them off).
if(PROJECT_IS_TOP_LEVEL AND NOT UAVDYN_SANITIZE)
  set(packaging_tests_default ON)
else()
  set(packaging_tests_default OFF)
endif()
option(UAVDYN_PACKAGING_TESTS "With the tests: build and test the wheel, the Debian package and the embedded consumers"
       ${packaging_tests_default})
option(UAVDYN_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; preset fuzz)" OFF)
option(UAVDYN_WITH_MPI "Build the CLI's mc command with MPI when found (mpirun -n R uavdyn mc; docs/mpi.md)" ON)

include(GNUInstallDirs)
include(cmake/uavdyn_warnings.cmake)
include(cmake/uavdyn_lto.cmake)
include(cmake/uavdyn_soname.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

# MPI is for the CLI only (apps/uavdyn): the core library never depends on it.
set(UAVDYN_HAVE_MPI OFF)
if(UAVDYN_WITH_MPI)
  enable_language(C)  # FindMPI's C component needs the C compiler to check the wrapper
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(UAVDYN_HAVE_MPI ON)
    set(_mpi_libraries ${MPI_C_LIBRARIES})
    list(FILTER _mpi_libraries INCLUDE REGEX "/lib(mpi|mpich)[^/]*$")
    list(APPEND _mpi_libraries ${MPI_C_LIBRARIES})  # the first one when none is named libmpi*
    list(GET _mpi_libraries 0 _mpi_library)
    uavdyn_soname(UAVDYN_MPI_SONAME "${_mpi_library}")  # opened with dlopen (apps/uavdyn/mpi_library.hpp)
    message(STATUS "uavdyn mc: MPI ${MPI_C_VERSION} found (${MPIEXEC_EXECUTABLE}): runs split across ranks")
  else()
    message(STATUS "uavdyn mc: MPI not found: the mc command runs on one machine (apt-get install libopenmpi-dev "
                   "openmpi-bin, or -DUAVDYN_WITH_MPI=OFF to silence this)")
  endif()
else()
  message(STATUS "uavdyn mc: UAVDYN_WITH_MPI=OFF: the mc command runs on one machine")
endif()

add_subdirectory(src)
add_subdirectory(apps/uavdyn)
# The fuzz targets' entry functions: the fuzzers and the regression test of the suite call them.
if(UAVDYN_BUILD_TESTS OR UAVDYN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(UAVDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UAVDYN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(UAVDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/uavdyn_install.cmake)
if(PROJECT_IS_TOP_LEVEL)
  include(cmake/uavdyn_cpack.cmake)  # cpack -G DEB; a parent project packages itself
endif()
if(UAVDYN_BUILD_TESTS AND UAVDYN_PACKAGING_TESTS)
  add_subdirectory(tests/packaging)
endif()

# The uavdyn command-line tool: main.cpp plus one file per subcommand.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB UAVDYN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(uavdyn_cli ${UAVDYN_CLI_SOURCES})
set_target_properties(uavdyn_cli PROPERTIES OUTPUT_NAME uavdyn RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# `uavdyn --version`: the one version of the project (project() in the top CMakeLists.txt).
target_compile_definitions(uavdyn_cli PRIVATE UAVDYN_VERSION="${PROJECT_VERSION}")
target_link_libraries(uavdyn_cli PRIVATE uavdyn CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json uavdyn_warnings)
if(UAVDYN_HAVE_MPI)
  # mpirun -n R uavdyn mc: the runs split across ranks (mc_mpi.cpp); the other commands never touch MPI.
  # The C API only: no C++ bindings (Open MPI and MPICH pull them into C++ code otherwise).
  # Not linked: mc_mpi.cpp opens the library by its soname under a launcher (mpi_library.hpp).
  target_compile_definitions(uavdyn_cli PRIVATE UAVDYN_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  set_property(SOURCE mc_mpi.cpp APPEND PROPERTY COMPILE_DEFINITIONS UAVDYN_MPI_SONAME="${UAVDYN_MPI_SONAME}")
  target_include_directories(uavdyn_cli SYSTEM PRIVATE ${MPI_C_INCLUDE_DIRS})
  target_compile_options(uavdyn_cli PRIVATE ${MPI_C_COMPILE_OPTIONS})
endif()

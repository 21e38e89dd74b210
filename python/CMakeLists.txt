# The Python package `uavdyn`: the pybind11 extension uavdyn._uavdyn (one bind_<area>.cpp per area,
# module.cpp calls them) and the pure-Python layer of python/uavdyn/. Both land in
# ${CMAKE_CURRENT_BINARY_DIR}/uavdyn, so that PYTHONPATH=<build dir>/python imports the package
# straight from the build tree (build/release/python with the release preset).

# The interpreter whose NumPy, pytest and matplotlib the tests use: Debian's /usr/bin/python3
# unless told otherwise (-DPython3_EXECUTABLE=...; setup.py passes the one that runs pip).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the uavdyn module")
endif()
# Development.Module, not Development: an extension module needs the headers only, and build
# environments (manylinux, pip's isolation) often have no libpython to embed.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# Say which interpreter the module is for: `python3` on a user's PATH may be another one.
message(STATUS "uavdyn: the Python module is built for ${Python3_EXECUTABLE}; run Python with that interpreter")
find_package(pybind11 2.10 CONFIG REQUIRED)

set(UAVDYN_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR})
set(UAVDYN_PYTHON_PACKAGE_DIR ${UAVDYN_PYTHON_DIR}/uavdyn)

file(GLOB UAVDYN_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_uavdyn MODULE ${UAVDYN_BINDING_SOURCES})
target_link_libraries(_uavdyn PRIVATE uavdyn fmt::fmt uavdyn_warnings)
set_target_properties(_uavdyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UAVDYN_PYTHON_PACKAGE_DIR})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # pybind11 links release modules with -flto; let GCC pick the LTRANS jobs itself instead of
  # warning "using serial compilation".
  target_link_options(_uavdyn PRIVATE -flto=auto)
endif()
target_link_options(_uavdyn PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python files, copied next to the module at build time (edit them in python/uavdyn/).
file(GLOB_RECURSE UAVDYN_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn
     ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/*.py ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/py.typed)
set(copied "")
foreach(f ${UAVDYN_PYTHON_FILES})
  add_custom_command(OUTPUT ${UAVDYN_PYTHON_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/${f}
                             ${UAVDYN_PYTHON_PACKAGE_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/${f}
                     COMMENT "Copying python/uavdyn/${f}")
  list(APPEND copied ${UAVDYN_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(uavdyn_python_files ALL DEPENDS ${copied})
add_dependencies(_uavdyn uavdyn_python_files)

# uavdyn.__version__: the project version (project() in the top CMakeLists.txt), the one place it
# is written; setup.py writes the same file into the wheel.
file(CONFIGURE OUTPUT ${UAVDYN_PYTHON_PACKAGE_DIR}/_version.py @ONLY
     CONTENT "# Generated from the project version (CMakeLists.txt); do not edit.\n__version__ = \"@PROJECT_VERSION@\"\n")

# Installed with the rest (cmake --install, cpack -G DEB): the package into the dist-packages folder
# of Debian's python3 under the prefix (/usr: lib/python3/dist-packages, any other prefix such as
# /usr/local: lib/python3.X/dist-packages), component "python". pip install . builds the wheel with
# setup.py instead, which takes the module from this build.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_pythondir lib/python3/dist-packages)
else()
  set(default_pythondir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(UAVDYN_INSTALL_PYTHONDIR ${default_pythondir} CACHE STRING
    "Folder (relative to the prefix) that cmake --install puts the Python package uavdyn into")
install(TARGETS _uavdyn LIBRARY DESTINATION ${UAVDYN_INSTALL_PYTHONDIR}/uavdyn COMPONENT python)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/uavdyn/ DESTINATION ${UAVDYN_INSTALL_PYTHONDIR}/uavdyn
        COMPONENT python FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed"
        PATTERN "__pycache__" EXCLUDE)
install(FILES ${UAVDYN_PYTHON_PACKAGE_DIR}/_version.py DESTINATION ${UAVDYN_INSTALL_PYTHONDIR}/uavdyn
        COMPONENT python)

# The Python tests, in CTest: pytest on python/tests with the build tree's package first on the
# path. An absolute test path, an empty PYTEST_ADDOPTS and conftest.py's collection guard make sure
# that the run collects the tests (pytest's exit code 5, "no tests collected", cannot occur).
if(UAVDYN_BUILD_TESTS)
  set(env
      "PYTHONPATH=${UAVDYN_PYTHON_DIR}"
      "PYTHONDONTWRITEBYTECODE=1"
      "PYTEST_ADDOPTS="
      "MPLBACKEND=Agg"
      "UAVDYN_CLI=$<TARGET_FILE:uavdyn_cli>"
      "UAVDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(UAVDYN_SANITIZE)
    # The interpreter is not instrumented: the sanitizer runtimes must be loaded first, and
    # CPython's own allocations at exit are not leaks of ours.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_lib
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_lib
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND env "LD_PRELOAD=${asan_lib}:${ubsan_lib}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  # The headless-browser tests of the replay page run as their own entry, beside the rest (ctest -j).
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests -q -p no:cacheprovider
                   --rootdir=${PROJECT_SOURCE_DIR} --ignore=${CMAKE_CURRENT_SOURCE_DIR}/tests/test_replay_browser.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python_pytest_browser
           COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_replay_browser.py -q
                   -p no:cacheprovider --rootdir=${PROJECT_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_pytest python_pytest_browser PROPERTIES ENVIRONMENT "${env}" LABELS python TIMEOUT 600)
endif()

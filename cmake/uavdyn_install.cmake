# Install rules and the exported package config used by find_package(uavdyn).
include(CMakePackageConfigHelpers)

install(TARGETS uavdyn EXPORT uavdynTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS uavdyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/uavdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT uavdynTargets NAMESPACE uavdyn:: FILE uavdynTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavdyn)

configure_package_config_file(cmake/uavdynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/uavdynConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavdyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/uavdynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uavdynConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/uavdynConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavdyn)

# Bundled data (data/airframes/*.yaml) and where the library looks for it: the installed
# share/uavdyn folder, then the source tree's data/ folder (for the build tree), after the
# environment variable UAVDYN_DATA_DIR (src/io/airframe_path.cpp, uavdyn/io/airframe_path.hpp).
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uavdyn)
# A wheel (setup.py) turns both off: it carries the airframes as package data and the Python
# package points UAVDYN_DATA_DIR at them, so that a file missing from the wheel cannot be hidden by
# the source tree it was built from.
option(UAVDYN_BUILTIN_DATA_DIRS "Build the installed share/uavdyn and the source data/ folders into the airframe look-up" ON)
if(UAVDYN_BUILTIN_DATA_DIRS)
  set_property(SOURCE src/io/airframe_path.cpp DIRECTORY src APPEND PROPERTY COMPILE_DEFINITIONS
               UAVDYN_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/uavdyn"
               UAVDYN_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # `uavdyn verify`'s data by the same rule (src/verify/verify_data.cpp, uavdyn/verify/verify_data.hpp).
  set_property(SOURCE src/verify/verify_data.cpp DIRECTORY src APPEND PROPERTY COMPILE_DEFINITIONS
               UAVDYN_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/uavdyn"
               UAVDYN_SOURCE_ROOT_DIR="${PROJECT_SOURCE_DIR}")
endif()

# `uavdyn verify`'s data (the NESC scenarios and the reference digests): the files of
# cmake/uavdyn_verify_data.txt, the one list that setup.py reads too, into share/uavdyn/verify.
# (Globbed when CMake configures: a new file of a listed pattern needs a reconfigure.)
file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/uavdyn_verify_data.txt _verify_lines REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/uavdyn_verify_data.txt)
foreach(_line IN LISTS _verify_lines)
  string(REGEX MATCH "^([^ ]+) +([^ ]+)$" _ok "${_line}")
  if(NOT _ok)
    message(FATAL_ERROR "cmake/uavdyn_verify_data.txt: '${_line}': expected 'GLOB FOLDER'")
  endif()
  file(GLOB _verify_files ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_1})
  if(NOT _verify_files)  # e.g. a source archive without tests/: `uavdyn verify` names what is missing
    message(WARNING "cmake/uavdyn_verify_data.txt: '${CMAKE_MATCH_1}' matches no file: not installed")
  else()
    install(FILES ${_verify_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/uavdyn/verify/${CMAKE_MATCH_2})
  endif()
endforeach()

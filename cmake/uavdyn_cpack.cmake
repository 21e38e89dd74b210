# cpack -G DEB (in a build dir): one Debian package with everything `cmake --install` installs: the
# library, its headers and CMake package files (find_package(uavdyn)), the uavdyn CLI, the bundled
# airframes (share/uavdyn) and, when built, the Python package for Debian's python3 (component
# "python", python/CMakeLists.txt).
#
# The package installs under the build's CMAKE_INSTALL_PREFIX (default /usr/local), the prefix whose
# share/uavdyn the library was built to look in; configure with -DCMAKE_INSTALL_PREFIX=/usr for a
# package that follows Debian's policy (docs/install.md).
set(CPACK_PACKAGE_NAME uavdyn)
set(CPACK_PACKAGE_VENDOR "uavdyn")
set(CPACK_PACKAGE_CONTACT "uavdyn maintainers <uavdyn@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})  # the one version (project() above)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # uavdyn_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries that the CLI and the module link (fmt, yaml-cpp) by dpkg-shlibdeps; the
# headers' and the CMake package's own dependencies (find_dependency in uavdynConfig.cmake) by name.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libfmt-dev, libyaml-cpp-dev")
if(UAVDYN_BUILD_PYTHON)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3, python3-numpy")
endif()
# libxml2, HDF5 and MPI are opened at run time (cmake/uavdyn_soname.cmake), so dpkg-shlibdeps does
# not see them: the package depends on the one that holds libxml2's soname (DAVE-ML files, `uavdyn
# verify`) and recommends those of HDF5's (`uavdyn mc --trajectories`) and MPI's (`mpirun uavdyn mc`).
if(UAVDYN_LIBXML2_SONAME)
  uavdyn_soname_package(_xml_package "${UAVDYN_LIBXML2_SONAME}")
  if(_xml_package)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", ${_xml_package}")
  endif()
endif()
set(_recommends "")
foreach(_soname IN ITEMS ${UAVDYN_HDF5_SONAME} ${UAVDYN_MPI_SONAME})
  uavdyn_soname_package(_package "${_soname}")
  if(_package)
    list(APPEND _recommends "${_package}")
  endif()
endforeach()
if(_recommends)
  list(JOIN _recommends ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
endif()
include(CPack)

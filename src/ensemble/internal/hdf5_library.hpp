#pragma once
// HDF5 loaded when first used, not when the program starts (issue #22, start-up): linking
// libhdf5 made every process that links uavdyn (the CLI, the Python module, the tests) map and
// relocate HDF5 and what it pulls in (libcurl, GnuTLS, Kerberos, LDAP: about 40 libraries), the
// largest part of `uavdyn sim`'s start-up. Include this after <hdf5.h>: it turns the HDF5 calls
// and globals that trajectory_file.cpp uses into calls through pointers from dlopen/dlsym of the
// library whose soname CMake found (UAVDYN_HDF5_SONAME), so the sources keep HDF5's own names.

#include <hdf5.h>

#include <stdexcept>
#include <string>

#include "uavdyn/core/shared_library.hpp"

namespace uavdyn::hdf5 {

/// The HDF5 functions and global identifiers that trajectory_file.cpp uses, from the library.
struct Library {
  SharedLibrary so{UAVDYN_HDF5_SONAME};  ///< usable() when every symbol below was found
  decltype(&::H5open) open = nullptr;
  decltype(&::H5check_version) check_version = nullptr;
  decltype(&::H5Eset_auto2) Eset_auto2 = nullptr;
  decltype(&::H5Screate) Screate = nullptr;
  decltype(&::H5Screate_simple) Screate_simple = nullptr;
  decltype(&::H5Sclose) Sclose = nullptr;
  decltype(&::H5Acreate2) Acreate2 = nullptr;
  decltype(&::H5Awrite) Awrite = nullptr;
  decltype(&::H5Aclose) Aclose = nullptr;
  decltype(&::H5Tcopy) Tcopy = nullptr;
  decltype(&::H5Tset_size) Tset_size = nullptr;
  decltype(&::H5Tset_cset) Tset_cset = nullptr;
  decltype(&::H5Tclose) Tclose = nullptr;
  decltype(&::H5Dcreate2) Dcreate2 = nullptr;
  decltype(&::H5Dwrite) Dwrite = nullptr;
  decltype(&::H5Dclose) Dclose = nullptr;
  decltype(&::H5Pcreate) Pcreate = nullptr;
  decltype(&::H5Pset_fapl_core) Pset_fapl_core = nullptr;
  decltype(&::H5Pset_obj_track_times) Pset_obj_track_times = nullptr;
  decltype(&::H5Pclose) Pclose = nullptr;
  decltype(&::H5Fcreate) Fcreate = nullptr;
  decltype(&::H5Fflush) Fflush = nullptr;
  decltype(&::H5Fget_file_image) Fget_file_image = nullptr;
  decltype(&::H5Fclose) Fclose = nullptr;
  hid_t* P_CLS_FILE_ACCESS_ID_g = nullptr;
  hid_t* P_CLS_FILE_CREATE_ID_g = nullptr;
  hid_t* P_CLS_DATASET_CREATE_ID_g = nullptr;
  hid_t* T_C_S1_g = nullptr;
  hid_t* T_NATIVE_UCHAR_g = nullptr;
  hid_t* T_NATIVE_DOUBLE_g = nullptr;
  hid_t* T_NATIVE_INT64_g = nullptr;
  hid_t* T_NATIVE_UINT64_g = nullptr;

  Library() {
    so.bind(open, "H5open");
    so.bind(check_version, "H5check_version");
    so.bind(Eset_auto2, "H5Eset_auto2");
    so.bind(Screate, "H5Screate");
    so.bind(Screate_simple, "H5Screate_simple");
    so.bind(Sclose, "H5Sclose");
    so.bind(Acreate2, "H5Acreate2");
    so.bind(Awrite, "H5Awrite");
    so.bind(Aclose, "H5Aclose");
    so.bind(Tcopy, "H5Tcopy");
    so.bind(Tset_size, "H5Tset_size");
    so.bind(Tset_cset, "H5Tset_cset");
    so.bind(Tclose, "H5Tclose");
    so.bind(Dcreate2, "H5Dcreate2");
    so.bind(Dwrite, "H5Dwrite");
    so.bind(Dclose, "H5Dclose");
    so.bind(Pcreate, "H5Pcreate");
    so.bind(Pset_fapl_core, "H5Pset_fapl_core");
    so.bind(Pset_obj_track_times, "H5Pset_obj_track_times");
    so.bind(Pclose, "H5Pclose");
    so.bind(Fcreate, "H5Fcreate");
    so.bind(Fflush, "H5Fflush");
    so.bind(Fget_file_image, "H5Fget_file_image");
    so.bind(Fclose, "H5Fclose");
    so.bind(P_CLS_FILE_ACCESS_ID_g, "H5P_CLS_FILE_ACCESS_ID_g");
    so.bind(P_CLS_FILE_CREATE_ID_g, "H5P_CLS_FILE_CREATE_ID_g");
    so.bind(P_CLS_DATASET_CREATE_ID_g, "H5P_CLS_DATASET_CREATE_ID_g");
    so.bind(T_C_S1_g, "H5T_C_S1_g");
    so.bind(T_NATIVE_UCHAR_g, "H5T_NATIVE_UCHAR_g");
    so.bind(T_NATIVE_DOUBLE_g, "H5T_NATIVE_DOUBLE_g");
    so.bind(T_NATIVE_INT64_g, "H5T_NATIVE_INT64_g");
    so.bind(T_NATIVE_UINT64_g, "H5T_NATIVE_UINT64_g");
  }
};

/// The library, loaded on the first call (thread-safe); never unloaded.
inline const Library& library() {
  static const Library lib;
  return lib;
}

/// The library, or std::runtime_error naming what could not be loaded.
inline const Library& loaded() {
  const Library& lib = library();
  if (!lib.so.usable()) {
    throw std::runtime_error("trajectories: HDF5 cannot be loaded: " + lib.so.error());
  }
  return lib;
}

}  // namespace uavdyn::hdf5

// HDF5's names, through the loaded library (the macros of <hdf5.h> such as H5T_NATIVE_DOUBLE
// expand to H5open() and the _g globals, which these names redirect too).
#define H5open (::uavdyn::hdf5::loaded().open)
#define H5check_version (::uavdyn::hdf5::loaded().check_version)
#define H5Eset_auto2 (::uavdyn::hdf5::loaded().Eset_auto2)
#define H5Screate (::uavdyn::hdf5::loaded().Screate)
#define H5Screate_simple (::uavdyn::hdf5::loaded().Screate_simple)
#define H5Sclose (::uavdyn::hdf5::loaded().Sclose)
#define H5Acreate2 (::uavdyn::hdf5::loaded().Acreate2)
#define H5Awrite (::uavdyn::hdf5::loaded().Awrite)
#define H5Aclose (::uavdyn::hdf5::loaded().Aclose)
#define H5Tcopy (::uavdyn::hdf5::loaded().Tcopy)
#define H5Tset_size (::uavdyn::hdf5::loaded().Tset_size)
#define H5Tset_cset (::uavdyn::hdf5::loaded().Tset_cset)
#define H5Tclose (::uavdyn::hdf5::loaded().Tclose)
#define H5Dcreate2 (::uavdyn::hdf5::loaded().Dcreate2)
#define H5Dwrite (::uavdyn::hdf5::loaded().Dwrite)
#define H5Dclose (::uavdyn::hdf5::loaded().Dclose)
#define H5Pcreate (::uavdyn::hdf5::loaded().Pcreate)
#define H5Pset_fapl_core (::uavdyn::hdf5::loaded().Pset_fapl_core)
#define H5Pset_obj_track_times (::uavdyn::hdf5::loaded().Pset_obj_track_times)
#define H5Pclose (::uavdyn::hdf5::loaded().Pclose)
#define H5Fcreate (::uavdyn::hdf5::loaded().Fcreate)
#define H5Fflush (::uavdyn::hdf5::loaded().Fflush)
#define H5Fget_file_image (::uavdyn::hdf5::loaded().Fget_file_image)
#define H5Fclose (::uavdyn::hdf5::loaded().Fclose)
#define H5P_CLS_FILE_ACCESS_ID_g (*::uavdyn::hdf5::loaded().P_CLS_FILE_ACCESS_ID_g)
#define H5P_CLS_FILE_CREATE_ID_g (*::uavdyn::hdf5::loaded().P_CLS_FILE_CREATE_ID_g)
#define H5P_CLS_DATASET_CREATE_ID_g (*::uavdyn::hdf5::loaded().P_CLS_DATASET_CREATE_ID_g)
#define H5T_C_S1_g (*::uavdyn::hdf5::loaded().T_C_S1_g)
#define H5T_NATIVE_UCHAR_g (*::uavdyn::hdf5::loaded().T_NATIVE_UCHAR_g)
#define H5T_NATIVE_DOUBLE_g (*::uavdyn::hdf5::loaded().T_NATIVE_DOUBLE_g)
#define H5T_NATIVE_INT64_g (*::uavdyn::hdf5::loaded().T_NATIVE_INT64_g)
#define H5T_NATIVE_UINT64_g (*::uavdyn::hdf5::loaded().T_NATIVE_UINT64_g)

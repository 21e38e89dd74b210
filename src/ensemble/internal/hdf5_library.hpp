#pragma once
// HDF5 loaded when first used, not when the program starts (issue #22, start-up): linking
// libhdf5 made every process that links uavdyn (the CLI, the Python module, the tests) map and
// relocate HDF5 and what it pulls in (libcurl, GnuTLS, Kerberos, LDAP: about 40 libraries), the
// largest part of `uavdyn sim`'s start-up. Include this after <hdf5.h>: it turns the HDF5 calls
// and globals that trajectory_file.cpp uses into calls through pointers from dlopen/dlsym of the
// library whose soname CMake found (UAVDYN_HDF5_SONAME), so the sources keep HDF5's own names.

#include <dlfcn.h>
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace uavdyn::hdf5 {

/// The HDF5 functions and global identifiers that trajectory_file.cpp uses, from the library.
struct Library {
  void* handle = nullptr;  ///< nullptr when the library could not be loaded (`error` says why)
  std::string error;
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
    handle = ::dlopen(UAVDYN_HDF5_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      error = why != nullptr ? why : "cannot be loaded";
      return;
    }
    const auto get = [this](auto& to, const char* name) {
      void* p = ::dlsym(handle, name);
      if (p == nullptr && error.empty()) {
        error = std::string(UAVDYN_HDF5_SONAME ": no symbol ") + name;
      }
      to = reinterpret_cast<std::remove_reference_t<decltype(to)>>(p);
    };
    get(open, "H5open");
    get(check_version, "H5check_version");
    get(Eset_auto2, "H5Eset_auto2");
    get(Screate, "H5Screate");
    get(Screate_simple, "H5Screate_simple");
    get(Sclose, "H5Sclose");
    get(Acreate2, "H5Acreate2");
    get(Awrite, "H5Awrite");
    get(Aclose, "H5Aclose");
    get(Tcopy, "H5Tcopy");
    get(Tset_size, "H5Tset_size");
    get(Tset_cset, "H5Tset_cset");
    get(Tclose, "H5Tclose");
    get(Dcreate2, "H5Dcreate2");
    get(Dwrite, "H5Dwrite");
    get(Dclose, "H5Dclose");
    get(Pcreate, "H5Pcreate");
    get(Pset_fapl_core, "H5Pset_fapl_core");
    get(Pset_obj_track_times, "H5Pset_obj_track_times");
    get(Pclose, "H5Pclose");
    get(Fcreate, "H5Fcreate");
    get(Fflush, "H5Fflush");
    get(Fget_file_image, "H5Fget_file_image");
    get(Fclose, "H5Fclose");
    get(P_CLS_FILE_ACCESS_ID_g, "H5P_CLS_FILE_ACCESS_ID_g");
    get(P_CLS_FILE_CREATE_ID_g, "H5P_CLS_FILE_CREATE_ID_g");
    get(P_CLS_DATASET_CREATE_ID_g, "H5P_CLS_DATASET_CREATE_ID_g");
    get(T_C_S1_g, "H5T_C_S1_g");
    get(T_NATIVE_UCHAR_g, "H5T_NATIVE_UCHAR_g");
    get(T_NATIVE_DOUBLE_g, "H5T_NATIVE_DOUBLE_g");
    get(T_NATIVE_INT64_g, "H5T_NATIVE_INT64_g");
    get(T_NATIVE_UINT64_g, "H5T_NATIVE_UINT64_g");
    if (!error.empty()) {
      handle = nullptr;  // left loaded (a process loads it once); unusable without every symbol
    }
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
  if (lib.handle == nullptr) {
    throw std::runtime_error("trajectories: HDF5 cannot be loaded: " + lib.error);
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

#pragma once
// MPI loaded when `uavdyn mc` runs under a launcher with several processes, not when the program
// starts (issue #22, start-up): linking Open MPI (13 libraries: hwloc, libevent, PMIx ...) cost
// every `uavdyn` process about 3 ms of start-up. Include this after <mpi.h>: it turns the MPI
// calls (and Open MPI's predefined handles, which are addresses of globals in libmpi) that
// mc_mpi.cpp makes into uses of pointers from the library whose soname CMake found
// (UAVDYN_MPI_SONAME), so the source keeps MPI's own names.

#include <mpi.h>

#include <stdexcept>
#include <string>

#include "uavdyn/core/shared_library.hpp"

namespace uavdyn::cli::mpi {

/// The MPI functions and handles that mc_mpi.cpp uses, from the library.
struct Library {
  // Global: MPI's own components (dlopen'ed by libmpi) resolve symbols against it.
  SharedLibrary so{UAVDYN_MPI_SONAME, true};
  decltype(&::MPI_Init_thread) Init_thread = nullptr;
  decltype(&::MPI_Finalize) Finalize = nullptr;
  decltype(&::MPI_Comm_rank) Comm_rank = nullptr;
  decltype(&::MPI_Comm_size) Comm_size = nullptr;
  decltype(&::MPI_Comm_split_type) Comm_split_type = nullptr;
  decltype(&::MPI_Comm_free) Comm_free = nullptr;
  decltype(&::MPI_Bcast) Bcast = nullptr;
  decltype(&::MPI_Allreduce) Allreduce = nullptr;
  decltype(&::MPI_Reduce) Reduce = nullptr;
  decltype(&::MPI_Gather) Gather = nullptr;
  decltype(&::MPI_Gatherv) Gatherv = nullptr;
#ifdef OPEN_MPI
  ompi_predefined_communicator_t* comm_world = nullptr;
  ompi_predefined_info_t* info_null = nullptr;
  ompi_predefined_datatype_t* byte = nullptr;
  ompi_predefined_datatype_t* int_type = nullptr;
  ompi_predefined_datatype_t* long_type = nullptr;
  ompi_predefined_op_t* op_max = nullptr;
  ompi_predefined_op_t* op_min = nullptr;
  ompi_predefined_op_t* op_sum = nullptr;
#endif

  Library() {
    so.bind(Init_thread, "MPI_Init_thread");
    so.bind(Finalize, "MPI_Finalize");
    so.bind(Comm_rank, "MPI_Comm_rank");
    so.bind(Comm_size, "MPI_Comm_size");
    so.bind(Comm_split_type, "MPI_Comm_split_type");
    so.bind(Comm_free, "MPI_Comm_free");
    so.bind(Bcast, "MPI_Bcast");
    so.bind(Allreduce, "MPI_Allreduce");
    so.bind(Reduce, "MPI_Reduce");
    so.bind(Gather, "MPI_Gather");
    so.bind(Gatherv, "MPI_Gatherv");
#ifdef OPEN_MPI
    so.bind(comm_world, "ompi_mpi_comm_world");
    so.bind(info_null, "ompi_mpi_info_null");
    so.bind(byte, "ompi_mpi_byte");
    so.bind(int_type, "ompi_mpi_int");
    so.bind(long_type, "ompi_mpi_long");
    so.bind(op_max, "ompi_mpi_op_max");
    so.bind(op_min, "ompi_mpi_op_min");
    so.bind(op_sum, "ompi_mpi_op_sum");
#endif
  }
};

/// The library, loaded on the first call (thread-safe); never unloaded.
inline const Library& loaded() {
  static const Library lib;
  if (!lib.so.usable()) {
    throw std::runtime_error("mpirun: MPI cannot be loaded: " + lib.so.error());
  }
  return lib;
}

}  // namespace uavdyn::cli::mpi

// MPI's names, through the loaded library.
#define MPI_Init_thread (::uavdyn::cli::mpi::loaded().Init_thread)
#define MPI_Finalize (::uavdyn::cli::mpi::loaded().Finalize)
#define MPI_Comm_rank (::uavdyn::cli::mpi::loaded().Comm_rank)
#define MPI_Comm_size (::uavdyn::cli::mpi::loaded().Comm_size)
#define MPI_Comm_split_type (::uavdyn::cli::mpi::loaded().Comm_split_type)
#define MPI_Comm_free (::uavdyn::cli::mpi::loaded().Comm_free)
#define MPI_Bcast (::uavdyn::cli::mpi::loaded().Bcast)
#define MPI_Allreduce (::uavdyn::cli::mpi::loaded().Allreduce)
#define MPI_Reduce (::uavdyn::cli::mpi::loaded().Reduce)
#define MPI_Gather (::uavdyn::cli::mpi::loaded().Gather)
#define MPI_Gatherv (::uavdyn::cli::mpi::loaded().Gatherv)
#ifdef OPEN_MPI
// MPI_COMM_WORLD, MPI_INT ... are the addresses of these globals (OMPI_PREDEFINED_GLOBAL).
#define ompi_mpi_comm_world (*::uavdyn::cli::mpi::loaded().comm_world)
#define ompi_mpi_info_null (*::uavdyn::cli::mpi::loaded().info_null)
#define ompi_mpi_byte (*::uavdyn::cli::mpi::loaded().byte)
#define ompi_mpi_int (*::uavdyn::cli::mpi::loaded().int_type)
#define ompi_mpi_long (*::uavdyn::cli::mpi::loaded().long_type)
#define ompi_mpi_op_max (*::uavdyn::cli::mpi::loaded().op_max)
#define ompi_mpi_op_min (*::uavdyn::cli::mpi::loaded().op_min)
#define ompi_mpi_op_sum (*::uavdyn::cli::mpi::loaded().op_sum)
#endif

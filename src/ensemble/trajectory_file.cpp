#include "uavdyn/ensemble/trajectory_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "uavdyn/core/error.hpp"
#include "uavdyn/io/output_file.hpp"

#ifdef UAVDYN_HAVE_HDF5
#include <hdf5.h>

#include "ensemble/internal/hdf5_library.hpp"  // after <hdf5.h>: HDF5 loaded on first use
#endif

namespace uavdyn {

#ifdef UAVDYN_HAVE_HDF5
namespace {

/// An HDF5 identifier closed by its own close function at the end of the scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id_ < 0) {
      throw std::runtime_error(fmt::format("trajectories: HDF5 could not create {}", what));
    }
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const char* what) {
  if (status < 0) {
    throw std::runtime_error(fmt::format("trajectories: HDF5 could not write {}", what));
  }
}

void write_scalar(hid_t where, const char* name, hid_t type, const void* value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a scalar space");
  const Handle attr(H5Acreate2(where, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  check(H5Awrite(attr.get(), type, value), name);
}

void write_string(hid_t where, const char* name, const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), name);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), name);
  const char* p = value.c_str();
  write_scalar(where, name, type.get(), &p);
}

void write_strings(hid_t where, const char* name, const std::vector<std::string>& values) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), name);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), name);
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "a space");
  const Handle attr(H5Acreate2(where, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
  std::vector<const char*> p;
  for (const std::string& v : values) {
    p.push_back(v.c_str());
  }
  check(H5Awrite(attr.get(), type.get(), p.data()), name);
}

hid_t make_dataset(hid_t file, const char* name, hid_t type, const std::vector<hsize_t>& dims, const void* data) {
  const Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, "a space");
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset creation properties");
  check(H5Pset_obj_track_times(dcpl.get(), 0), "the dataset's time tracking");  // see build_image
  const hid_t set = H5Dcreate2(file, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT);
  if (set < 0) {
    throw std::runtime_error(fmt::format("trajectories: HDF5 could not create {}", name));
  }
  if (H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    H5Dclose(set);
    throw std::runtime_error(fmt::format("trajectories: HDF5 could not write {}", name));
  }
  return set;
}

/// The HDF5 image of the file in memory (the core driver without a backing store).
std::vector<unsigned char> build_image(const TrajectoryPlan& plan, const TrajectorySet::Cube& cube, bool complete,
                                       long first, long runs, std::uint64_t base_seed) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
  const std::size_t R = cube.runs, S = cube.samples, C = cube.columns;
  const std::vector<std::int64_t> run_index(cube.run.begin(), cube.run.end());
  const std::vector<std::int64_t> samples(cube.samples_per_run.begin(), cube.samples_per_run.end());
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access properties");
  check(H5Pset_fapl_core(fapl.get(), 1 << 20, 0), "the core driver");
  // No creation and modification times in the objects' headers (HDF5 stores them by default):
  // the same runs give the same file byte for byte, whenever and on however many threads or MPI
  // ranks they were flown (issue #16).
  const Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file creation properties");
  check(H5Pset_obj_track_times(fcpl.get(), 0), "the file's time tracking");
  const Handle file(H5Fcreate("uavdyn-trajectories.h5", H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose,
                    "the file in memory");
  {
    const Handle set(make_dataset(file.get(), "trajectories", H5T_NATIVE_DOUBLE, {R, S, C}, cube.values.data()), H5Dclose,
                     "trajectories");
    write_strings(set.get(), "columns", plan.columns());
    const Handle r(make_dataset(file.get(), "run", H5T_NATIVE_INT64, {R}, run_index.data()), H5Dclose, "run");
    const Handle n(make_dataset(file.get(), "samples", H5T_NATIVE_INT64, {R}, samples.data()), H5Dclose, "samples");
    const hid_t root = file.get();
    write_string(root, "format", "uavdyn-trajectories 1");
    const unsigned char done = complete ? 1 : 0;
    write_scalar(root, "complete", H5T_NATIVE_UCHAR, &done);
    const std::int64_t ints[4] = {first, runs, plan.every_sample(), plan.every_run()};
    const char* names[4] = {"first", "runs_requested", "every_sample", "every_run"};
    for (int i = 0; i < 4; ++i) {
      write_scalar(root, names[i], H5T_NATIVE_INT64, &ints[i]);
    }
    write_scalar(root, "base_seed", H5T_NATIVE_UINT64, &base_seed);
  }
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "the file");
  const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
  if (size <= 0) {
    throw std::runtime_error("trajectories: HDF5 could not give the file's image");
  }
  std::vector<unsigned char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file.get(), image.data(), image.size()) != size) {
    throw std::runtime_error("trajectories: HDF5 could not give the file's image");
  }
  return image;
}

}  // namespace

bool trajectory_files_supported() { return hdf5::library().so.usable(); }
#else
bool trajectory_files_supported() { return false; }
#endif

TrajectoryFile::TrajectoryFile(const std::string& path, const TrajectoryPlan& plan, long first, long runs,
                               const std::vector<std::string>& inputs)
    : set_(plan, first, runs) {
#ifdef UAVDYN_HAVE_HDF5
  (void)hdf5::loaded();  // built with HDF5 but the library cannot be loaded: say why
#endif
  if (!trajectory_files_supported()) {
    throw std::runtime_error("trajectories: this uavdyn was built without HDF5 (install libhdf5-dev and configure "
                             "with -DUAVDYN_WITH_HDF5=ON)");
  }
  check_trajectory_bytes(plan, first, runs);
  out_ = std::make_unique<OutputFile>(path, inputs);
}

TrajectoryFile::~TrajectoryFile() = default;

void TrajectoryFile::add(const RunRecord& run) { set_.add(run.run, run.trajectory); }

std::string TrajectoryFile::finish(bool complete, std::uint64_t base_seed) {
#ifdef UAVDYN_HAVE_HDF5
  const std::vector<unsigned char> image =
      build_image(set_.plan(), set_.take_cube(), complete, set_.first(), set_.runs(), base_seed);
  // A short write sets the stream's error flag, which commit() reports with the system's reason.
  (void)std::fwrite(image.data(), 1, image.size(), out_->stream());
  if (complete) {
    out_->commit();
    return out_->path();
  }
  return out_->keep_partial();
#else
  (void)complete;
  (void)base_seed;
  throw std::runtime_error("trajectories: this uavdyn was built without HDF5");
#endif
}

}  // namespace uavdyn

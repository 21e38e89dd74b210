#pragma once
/// @file
/// Where `uavdyn verify` finds the files its checks read: the NESC scenarios with their vehicles,
/// and the reference digests (the NESC samples, the atmosphere, geodesy and Beard & McLain
/// tables). They ship with the package, found by the rule of the bundled airframes
/// (uavdyn/io/airframe_path.hpp), the first existing folder winning:
///  1. `$UAVDYN_DATA_DIR/verify` (when the variable is set and not empty);
///  2. the installed `<prefix>/share/uavdyn/verify` (fixed at build time; `cmake --install`, the
///     .deb and the wheel's `uavdyn/data/verify` fill it);
///  3. the source tree the library was built from: its `examples/nesc` and `tests/data`.
/// An installed verify folder holds `nesc/` (a copy of examples/nesc: the scenarios and
/// `vehicles/`) and `reference/` (a copy of the digests of tests/data: `nesc/Atmos_NN_samples.csv`,
/// `us_standard_atmosphere_1976.csv`, `geodesy_wgs84_geographiclib.csv`,
/// `beard_mclain_mavsim_chap4.csv`).

#include <string>
#include <vector>

namespace uavdyn {

/// The two folders of the verify data.
struct VerifyData {
  std::string nesc_dir;       ///< the NESC scenarios (atmos_NN_*.yaml) and their vehicles/
  std::string reference_dir;  ///< the digests: nesc/Atmos_NN_samples.csv and the tables
  std::string origin;         ///< which rule found them: "UAVDYN_DATA_DIR", "installed", "source tree"

  /// `reference_dir`/`name` (`name` relative, e.g. "nesc/Atmos_01_samples.csv").
  std::string reference(const std::string& name) const;
  /// `nesc_dir`/`name`.
  std::string nesc(const std::string& name) const;
};

/// The verify data by the rule above. Throws ConfigError "no verify data found (looked in ...)"
/// naming every place looked in when none exists.
VerifyData find_verify_data();

/// The verify data of a source tree: `source_dir`/examples/nesc and `source_dir`/tests/data.
VerifyData source_tree_verify_data(const std::string& source_dir);

/// The verify data of a data dir: `data_dir`/verify/nesc and `data_dir`/verify/reference.
VerifyData installed_verify_data(const std::string& data_dir);

}  // namespace uavdyn

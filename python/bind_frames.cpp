// frames: WGS-84 geodetic <-> ECEF, geodetic <-> local NED, and the wind triangle over arrays of N
// rows; the loops call uavdyn/frames/geodetic.hpp, ned.hpp and wind_triangle.hpp. The inputs are
// checked first, with the CLI's rules (uavdyn/frames/geodetic_range.hpp): NaN and infinities are
// errors, lat_deg in [-90, 90], lon_deg in [-540, 540], h_m in [-10 km, 1000 km] on input and on
// results; the wind triangle's attitude must be a proper rotation (uavdyn/math/validate_rotation.hpp).
#include <fmt/format.h>

#include <cmath>

#include "bindings.hpp"
#include "uavdyn/core/error.hpp"
#include "uavdyn/frames/geodetic.hpp"
#include "uavdyn/frames/geodetic_range.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/frames/wind_triangle.hpp"

namespace uavdyn::python {

namespace {

/// The NED origin No (deg, deg, m) in the ranges of geodetic_range.hpp (the CLI's --origin);
/// otherwise ConfigError "origin_lat_deg = 91: must be finite and in [-90, 90]".
Geodetic origin_of(double lat_deg, double lon_deg, double h_m) {
  if (check_latitude_deg(lat_deg)) {
    throw ConfigError(fmt::format("origin_lat_deg = {}: must be finite and in [-90, 90]", lat_deg));
  }
  if (const auto rule = check_longitude_deg(lon_deg)) {
    throw ConfigError(fmt::format("origin_lon_deg = {}: {}", lon_deg, *rule));
  }
  if (const auto rule = check_height_m(h_m)) {
    throw ConfigError(fmt::format("origin_h_m = {}: {}", h_m, *rule));
  }
  return Geodetic{lat_deg * kRadPerDeg, lon_deg * kRadPerDeg, h_m};
}

/// Checks each value of a (N,) array with `check`: ConfigError "lat_deg[3] = 95: must be in [-90, 90]".
template <class Check>
void check_each(const Array& a, const char* name, Check check) {
  const py::ssize_t n = a.shape(0);
  const double* v = a.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (const auto rule = check(v[i])) {
      throw_bad_row(name, i, n, fmt::format("{}", v[i]), *rule);
    }
  }
}

/// Checks the heights of the results of a conversion from (N, 3) positions `p` (the CLI's rule:
/// a result outside the height range is an error, as the conversion is not accurate there):
/// ConfigError "p_EoP_E_m[2] = [0, 0, 0]: the result h_m = -6356752.3142451793 must be in ...".
void check_result_heights(const py::array_t<double>& h, const Array& p, const char* name) {
  const py::ssize_t n = h.shape(0);
  const double* hh = h.data();
  const double* pp = p.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (const auto rule = check_height_m(hh[i])) {
      throw_bad_row(name, i, n, fmt::format("[{}, {}, {}]", pp[3 * i], pp[3 * i + 1], pp[3 * i + 2]),
                    fmt::format("the result h_m = {} {}", hh[i], *rule));
    }
  }
}

struct GeodeticArrays {
  py::ssize_t n;
  const double *lat, *lon, *h;
};

GeodeticArrays geodetic_arrays(const Array& lat_deg, const Array& lon_deg, const Array& h_m) {
  const py::ssize_t n = rows_of(lat_deg, "lat_deg");
  rows_of(lon_deg, "lon_deg");
  rows_of(h_m, "h_m");
  require_rows(lon_deg, "lon_deg", n, "lat_deg");
  require_rows(h_m, "h_m", n, "lat_deg");
  check_each(lat_deg, "lat_deg", check_latitude_deg);
  check_each(lon_deg, "lon_deg", check_longitude_deg);
  check_each(h_m, "h_m", check_height_m);
  return {n, lat_deg.data(), lon_deg.data(), h_m.data()};
}

py::array_t<double> geodetic_to_ecef(const Array& lat_deg, const Array& lon_deg, const Array& h_m) {
  const GeodeticArrays g = geodetic_arrays(lat_deg, lon_deg, h_m);
  py::array_t<double> out = new_array({g.n, 3});
  double* p = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < g.n; ++i) {
      const Vec3 v = calc_p_EoP_E(Geodetic{g.lat[i] * kRadPerDeg, g.lon[i] * kRadPerDeg, g.h[i]});
      p[3 * i] = v.x();
      p[3 * i + 1] = v.y();
      p[3 * i + 2] = v.z();
    }
  }
  return out;
}

py::tuple ecef_to_geodetic(const Array& p_EoP_E_m) {
  const py::ssize_t n = rows_of(p_EoP_E_m, "p_EoP_E_m", {3});
  require_finite_rows(p_EoP_E_m, "p_EoP_E_m");
  py::array_t<double> lat = new_array({n}), lon = new_array({n}), h = new_array({n});
  const double* p = p_EoP_E_m.data();
  double *la = lat.mutable_data(), *lo = lon.mutable_data(), *hh = h.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Geodetic g = calc_geodetic(Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
      la[i] = g.lat * kDegPerRad;
      lo[i] = g.lon * kDegPerRad;
      hh[i] = g.h;
    }
  }
  check_result_heights(h, p_EoP_E_m, "p_EoP_E_m");
  return py::make_tuple(lat, lon, h);
}

py::array_t<double> geodetic_to_ned(const Array& lat_deg, const Array& lon_deg, const Array& h_m,
                                    double origin_lat_deg, double origin_lon_deg, double origin_h_m) {
  const LocalNed ned(origin_of(origin_lat_deg, origin_lon_deg, origin_h_m));
  const GeodeticArrays g = geodetic_arrays(lat_deg, lon_deg, h_m);
  py::array_t<double> out = new_array({g.n, 3});
  double* p = out.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < g.n; ++i) {
      const Vec3 v = ned.calc_p_NoP_N(Geodetic{g.lat[i] * kRadPerDeg, g.lon[i] * kRadPerDeg, g.h[i]});
      p[3 * i] = v.x();
      p[3 * i + 1] = v.y();
      p[3 * i + 2] = v.z();
    }
  }
  return out;
}

py::tuple ned_to_geodetic(const Array& p_NoP_N_m, double origin_lat_deg, double origin_lon_deg, double origin_h_m) {
  const LocalNed ned(origin_of(origin_lat_deg, origin_lon_deg, origin_h_m));
  const py::ssize_t n = rows_of(p_NoP_N_m, "p_NoP_N_m", {3});
  require_finite_rows(p_NoP_N_m, "p_NoP_N_m");
  py::array_t<double> lat = new_array({n}), lon = new_array({n}), h = new_array({n});
  const double* p = p_NoP_N_m.data();
  double *la = lat.mutable_data(), *lo = lon.mutable_data(), *hh = h.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Geodetic g = ned.calc_geodetic(Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
      la[i] = g.lat * kDegPerRad;
      lo[i] = g.lon * kDegPerRad;
      hh[i] = g.h;
    }
  }
  check_result_heights(h, p_NoP_N_m, "p_NoP_N_m");
  return py::make_tuple(lat, lon, h);
}

py::dict wind_triangle(const Array& v_NB_N_mps, const Array& v_NA_N_mps, const Array& R_NB) {
  const py::ssize_t n = rows_of(v_NB_N_mps, "v_NB_N_mps", {3});
  rows_of(v_NA_N_mps, "v_NA_N_mps", {3});
  rows_of(R_NB, "R_NB", {3, 3});
  require_rows(v_NA_N_mps, "v_NA_N_mps", n, "v_NB_N_mps");
  require_rows(R_NB, "R_NB", n, "v_NB_N_mps");
  require_finite_rows(v_NB_N_mps, "v_NB_N_mps");
  require_finite_rows(v_NA_N_mps, "v_NA_N_mps");
  checked_dcm_rows(R_NB);
  py::array_t<double> v_AB_B = new_array({n, 3});
  py::array_t<double> airspeed = new_array({n}), alpha = new_array({n}), beta = new_array({n}),
                      ground_speed = new_array({n}), course = new_array({n}), gamma = new_array({n}),
                      gamma_a = new_array({n}), heading = new_array({n}), crab = new_array({n});
  const double *vg = v_NB_N_mps.data(), *vw = v_NA_N_mps.data(), *R = R_NB.data();
  double* va = v_AB_B.mutable_data();
  double *o_va = airspeed.mutable_data(), *o_al = alpha.mutable_data(), *o_be = beta.mutable_data(),
         *o_gs = ground_speed.mutable_data(), *o_co = course.mutable_data(), *o_ga = gamma.mutable_data(),
         *o_gaa = gamma_a.mutable_data(), *o_he = heading.mutable_data(), *o_cr = crab.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Mat3 Ri = load_matrix(R + 9 * i);
      const WindTriangle w = calc_wind_triangle(Vec3(vg[3 * i], vg[3 * i + 1], vg[3 * i + 2]),
                                                Vec3(vw[3 * i], vw[3 * i + 1], vw[3 * i + 2]), Ri);
      va[3 * i] = w.v_AB_B.x();
      va[3 * i + 1] = w.v_AB_B.y();
      va[3 * i + 2] = w.v_AB_B.z();
      o_va[i] = w.airspeed;
      o_al[i] = w.alpha;
      o_be[i] = w.beta;
      o_gs[i] = w.ground_speed;
      o_co[i] = w.course;
      o_ga[i] = w.gamma;
      o_gaa[i] = w.gamma_a;
      o_he[i] = w.heading;
      o_cr[i] = w.crab;
    }
  }
  py::dict d;
  d["v_AB_B_mps"] = v_AB_B;
  d["airspeed_mps"] = airspeed;
  d["alpha_rad"] = alpha;
  d["beta_rad"] = beta;
  d["ground_speed_mps"] = ground_speed;
  d["course_rad"] = course;
  d["gamma_rad"] = gamma;
  d["gamma_a_rad"] = gamma_a;
  d["heading_rad"] = heading;
  d["crab_rad"] = crab;
  return d;
}

}  // namespace

void bind_frames(py::module_& m) {
  m.def("geodetic_to_ecef", &geodetic_to_ecef, py::arg("lat_deg"), py::arg("lon_deg"), py::arg("h_m"),
        "ECEF positions p_EoP_E (N, 3) (m) of WGS-84 geodetic positions: lat_deg (N,) in [-90, 90] "
        "(deg), lon_deg (N,) (deg), h_m (N,) height above the ellipsoid (m) "
        "(uavdyn::calc_p_EoP_E). ConfigError for NaN or inf, lat_deg outside [-90, 90], lon_deg outside "
        "[-540, 540] or h_m outside [-10000, 1000000] (the CLI's geo2ecef rules).");
  m.def("ecef_to_geodetic", &ecef_to_geodetic, py::arg("p_EoP_E_m"),
        "WGS-84 geodetic (lat_deg, lon_deg, h_m), each (N,), of ECEF positions p_EoP_E_m (N, 3) (m): "
        "lat in [-90, 90] deg, lon in (-180, 180] deg, h above the ellipsoid (m); accurate to 1e-8 m "
        "for heights from -10 km to 1000 km (uavdyn::calc_geodetic). ConfigError for NaN or inf, or a result "
        "outside that height range (the CLI's ecef2geo rules).");
  m.def("geodetic_to_ned", &geodetic_to_ned, py::arg("lat_deg"), py::arg("lon_deg"), py::arg("h_m"),
        py::kw_only(), py::arg("origin_lat_deg"), py::arg("origin_lon_deg"), py::arg("origin_h_m"),
        "Positions p_NoP_N (N, 3) (m: north, east, down) in the local NED frame at the origin No "
        "(deg, deg, m) of geodetic positions (deg, deg, m), each (N,) (uavdyn::LocalNed). ConfigError for "
        "an origin or a position outside the ranges of geodetic_to_ecef (the CLI's geo2ned rules).");
  m.def("ned_to_geodetic", &ned_to_geodetic, py::arg("p_NoP_N_m"), py::kw_only(), py::arg("origin_lat_deg"),
        py::arg("origin_lon_deg"), py::arg("origin_h_m"),
        "Geodetic (lat_deg, lon_deg, h_m), each (N,), of positions p_NoP_N_m (N, 3) (m, NED) from the "
        "origin No (deg, deg, m) (uavdyn::LocalNed). ConfigError for a bad origin, NaN or inf, or a result "
        "outside the height range (the CLI's ned2geo rules).");
  m.def("wind_triangle", &wind_triangle, py::arg("v_NB_N_mps"), py::arg("v_NA_N_mps"), py::arg("R_NB"),
        "The wind triangle V_a = V_g - V_w for N rows: ground velocity v_NB_N_mps (N, 3) and wind "
        "v_NA_N_mps (N, 3) in NED (m/s), attitude R_NB (N, 3, 3). Returns a dict of arrays: "
        "v_AB_B_mps (N, 3) (air-relative velocity in B), airspeed_mps, alpha_rad, beta_rad, "
        "ground_speed_mps, course_rad, gamma_rad, gamma_a_rad, heading_rad, crab_rad, each (N,) "
        "(uavdyn::calc_wind_triangle). ConfigError for a velocity that is not finite or an R_NB that is not a "
        "proper rotation within 1e-6.");
}

}  // namespace uavdyn::python

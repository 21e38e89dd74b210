// Modal analysis of the decoupled linear models (docs/models.md, "Modes").
#include "uavdyn/analysis/modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "uavdyn/core/error.hpp"

namespace uavdyn {
namespace {

/// An eigenvalue below this fraction of the largest |lambda| is the rounding of a zero eigenvalue
/// (the neutral altitude and heading modes: a zero column of A). The eigenvalue error of a
/// simple eigenvalue is about eps ||A|| times its condition number, 1e-14 relative for these
/// models; a real slow mode (a density gradient's altitude mode) is above 1e-6.
constexpr double kZeroEigenvalue = 1e-9;

struct Eigenpair {
  std::complex<double> lambda;
  Eigen::VectorXcd vector;
};

double magnitude(const Eigenpair& e) { return std::abs(e.lambda); }

/// The real eigenvalues and, of each complex pair, the member with im > 0.
struct Spectrum {
  std::vector<Eigenpair> reals;
  std::vector<Eigenpair> pairs;
};

bool decompose(const Eigen::MatrixXd& A, Spectrum& s) {
  if (!A.allFinite()) {
    return false;
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
  if (es.info() != Eigen::Success) {
    return false;
  }
  const Eigen::VectorXcd lambdas = es.eigenvalues();
  const double largest = lambdas.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < lambdas.size(); ++i) {
    Eigenpair e{lambdas[i], es.eigenvectors().col(i)};
    if (std::abs(e.lambda) <= kZeroEigenvalue * largest) {
      e.lambda = 0.0;
    }
    // Eigen returns a real eigenvalue from a 1x1 block of the real Schur form with im exactly 0.
    if (e.lambda.imag() == 0.0) {
      s.reals.push_back(e);
    } else if (e.lambda.imag() > 0.0) {
      s.pairs.push_back(e);
    }
  }
  const auto by_magnitude_descending = [](const Eigenpair& a, const Eigenpair& b) {
    return magnitude(a) > magnitude(b);
  };
  std::sort(s.reals.begin(), s.reals.end(), by_magnitude_descending);
  std::sort(s.pairs.begin(), s.pairs.end(), by_magnitude_descending);
  return true;
}

Mode make_mode(const std::string& name, const Eigenpair& e, const std::vector<std::string>& state_names) {
  Mode m;
  m.name = name;
  m.eigenvalue = e.lambda;
  const double re = e.lambda.real();
  m.wn = std::abs(e.lambda);
  m.zeta = m.wn > 0.0 ? -re / m.wn : std::numeric_limits<double>::quiet_NaN();
  m.time_constant = re != 0.0 ? -1.0 / re : std::numeric_limits<double>::infinity();
  m.time_to_half_or_double = re != 0.0 ? std::log(2.0) / std::abs(re) : std::numeric_limits<double>::infinity();
  m.stable = re <= 0.0;
  Eigen::Index k = 0;
  e.vector.cwiseAbs().maxCoeff(&k);
  m.eigenvector = e.vector / e.vector[k];
  m.state_names = state_names;
  return m;
}

/// Removes and returns the real eigenvalue of smallest magnitude (the neutral mode).
Eigenpair take_slowest_real(Spectrum& s) {
  const Eigenpair e = s.reals.back();
  s.reals.pop_back();
  return e;
}

void check_size(const LinearModel& lm, const std::string& caller) {
  if (lm.A.rows() != 5 || lm.A.cols() != 5) {
    throw ConfigError(caller + ": A is " + std::to_string(lm.A.rows()) + "x" + std::to_string(lm.A.cols()) +
                      ": must be 5x5 (the model of " +
                      (caller == "calc_longitudinal_modes" ? "longitudinal" : "lateral") + "())");
  }
}

}  // namespace

std::vector<Mode> calc_longitudinal_modes(const LinearModel& lon) {
  check_size(lon, "calc_longitudinal_modes");
  Spectrum s;
  if (!decompose(lon.A, s)) {
    return {};
  }
  const Eigenpair altitude = take_slowest_real(s);
  std::vector<Eigenpair> short_period, phugoid;
  if (s.pairs.size() == 2) {
    short_period = {s.pairs[0]};
    phugoid = {s.pairs[1]};
  } else if (s.pairs.size() == 1) {
    // A pair of reals r1, r2 is a second-order factor with wn^2 = r1 r2: the faster of the two
    // second-order factors is the short period.
    const double wn_reals = std::sqrt(std::abs(s.reals[0].lambda.real() * s.reals[1].lambda.real()));
    if (magnitude(s.pairs[0]) > wn_reals) {
      short_period = {s.pairs[0]};
      phugoid = s.reals;
    } else {
      short_period = s.reals;
      phugoid = {s.pairs[0]};
    }
  } else {
    short_period = {s.reals[0], s.reals[1]};
    phugoid = {s.reals[2], s.reals[3]};
  }
  std::vector<Mode> modes;
  for (const Eigenpair& e : short_period) {
    modes.push_back(make_mode("short_period", e, lon.state_names));
  }
  for (const Eigenpair& e : phugoid) {
    modes.push_back(make_mode("phugoid", e, lon.state_names));
  }
  modes.push_back(make_mode("altitude", altitude, lon.state_names));
  return modes;
}

std::vector<Mode> calc_lateral_modes(const LinearModel& lat) {
  check_size(lat, "calc_lateral_modes");
  Spectrum s;
  if (!decompose(lat.A, s)) {
    return {};
  }
  const Eigenpair heading = take_slowest_real(s);
  std::vector<Mode> modes;
  const auto add = [&](const std::string& name, const Eigenpair& e) {
    modes.push_back(make_mode(name, e, lat.state_names));
  };
  if (s.pairs.size() == 2) {  // roll and spiral coupled into an oscillation (the "lateral phugoid")
    add("dutch_roll", s.pairs[0]);
    add("roll_spiral", s.pairs[1]);
  } else if (s.pairs.size() == 1) {
    add("roll_subsidence", s.reals[0]);
    add("dutch_roll", s.pairs[0]);
    add("spiral", s.reals[1]);
  } else {  // an overdamped Dutch roll: the middle two reals
    add("roll_subsidence", s.reals[0]);
    add("dutch_roll", s.reals[1]);
    add("dutch_roll", s.reals[2]);
    add("spiral", s.reals[3]);
  }
  add("heading", heading);
  return modes;
}

}  // namespace uavdyn

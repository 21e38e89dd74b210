// The sensor suite: sampling clocks, error models and the GPS latency buffer
// (uavdyn/sensors/sensor_suite.hpp; equations in docs/models.md, "Sensors").
#include "uavdyn/sensors/sensor_suite.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sensors/internal/pressure_altitude.hpp"
#include "sensors/internal/sensor_noise.hpp"
#include "uavdyn/env/turbulence_noise.hpp"
#include "uavdyn/sensors/sensor_params.hpp"

namespace uavdyn {

namespace sensors_detail {

std::uint64_t calc_sensor_stream_seed(std::uint64_t seed, std::uint64_t index) {
  return calc_run_seed(seed ^ kSensorSeedSalt, index);
}

}  // namespace sensors_detail

using sensors_detail::PressureAltitude;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// Relative tolerance of a sample time: a sensor samples when t >= t_next - kClockTolerance
/// max(1, |t_next|) s, so that a step that lands on a sample time up to rounding samples.
constexpr double kClockTolerance = 1e-9;
/// Sea-level density of US 1976, rho_0 = p0 / (R T0) = 1.2250 kg/m^3: the density an airspeed
/// indicator is calibrated at.
constexpr double kSeaLevelDensity = kUs1976P0 / (kUs1976R * kUs1976T0);

/// Stream indexes: part of the derivation of each sensor's noise from the suite's seed.
enum StreamIndex : std::uint64_t { kAccel = 0, kGyro = 1, kMag = 2, kBaro = 3, kPitot = 4, kGps = 5 };

/// The sample times t_k = t0 + k / rate (computed from k, so that they do not drift). The time
/// from which t_k is due, t_k - kClockTolerance max(1, |t_k|), is computed once per sample.
class SampleClock {
 public:
  void reset(double t0, double rate_hz) {
    t0_ = t0;
    rate_ = rate_hz;
    k_ = 0;
    update_due();
  }
  bool is_due(double t) const { return t >= due_from_; }
  /// After a sample at t: the first sample time that is not due at t.
  void advance(double t) {
    ++k_;
    update_due();
    if (!is_due(t)) {
      return;  // the caller is not behind: the common case
    }
    const double behind = std::floor((t - t0_) * rate_);
    if (behind >= static_cast<double>(k_)) {
      k_ = static_cast<long long>(behind);
      update_due();
    }
    while (is_due(t)) {
      ++k_;
      update_due();
    }
  }

 private:
  void update_due() {
    const double next = t0_ + static_cast<double>(k_) / rate_;
    due_from_ = next - kClockTolerance * std::max(1.0, std::abs(next));
  }
  double t0_ = 0.0;
  double rate_ = 1.0;
  long long k_ = 0;
  double due_from_ = 0.0;
};

/// A three-axis sensor's error state: its noise stream, its random-walk bias and its clock.
struct TriaxialChannel {
  NormalStream noise;
  SampleClock clock;
  Vec3 walk = Vec3::Zero();
  double t_last = 0.0;

  void reset(std::uint64_t seed, double t0, double rate_hz) {
    noise = NormalStream(seed);
    clock.reset(t0, rate_hz);
    walk.setZero();
    t_last = t0;
  }
  /// The reading of `truth` at t: the random walk moved over t - t_last (3 draws, none at the
  /// first sample, none when q = 0), then (1 + s) truth + b + walk + sigma n (3 draws, none when
  /// sigma = 0).
  Vec3 measure(const TriaxialErrorParams& e, const Vec3& truth, double t, bool first) {
    if (!first && e.bias_walk > 0.0) {
      const double dt = std::max(t - t_last, 0.0);
      const double step = e.bias_walk * std::sqrt(dt);
      for (int i = 0; i < 3; ++i) {
        walk[i] += step * noise.normal();
      }
    }
    t_last = t;
    Vec3 y = (1.0 + e.scale_factor) * truth + e.bias + walk;
    if (e.noise > 0.0) {
      for (int i = 0; i < 3; ++i) {
        y[i] += e.noise * noise.normal();
      }
    }
    clock.advance(t);
    return y;
  }
};

/// A one-value sensor's error state.
struct ScalarChannel {
  NormalStream noise;
  SampleClock clock;
  double walk = 0.0;
  double t_last = 0.0;

  void reset(std::uint64_t seed, double t0, double rate_hz) {
    noise = NormalStream(seed);
    clock.reset(t0, rate_hz);
    walk = 0.0;
    t_last = t0;
  }
  /// As TriaxialChannel::measure, with one draw for the walk and one for the white noise (none
  /// for a zero q or sigma).
  double measure(const ScalarErrorParams& e, double truth, double t, bool first) {
    if (!first && e.bias_walk > 0.0) {
      walk += e.bias_walk * std::sqrt(std::max(t - t_last, 0.0)) * noise.normal();
    }
    t_last = t;
    double y = (1.0 + e.scale_factor) * truth + e.bias + walk;
    if (e.noise > 0.0) {
      y += e.noise * noise.normal();
    }
    clock.advance(t);
    return y;
  }
};

/// One GPS fix, held in the latency buffer until its delivery time.
struct GpsFix {
  double deliver_at = 0.0;
  Vec3 p_N = Vec3::Zero();
  Vec3 v_N = Vec3::Zero();
  double height = 0.0;
};

}  // namespace

struct SensorSuite::Impl {
  Impl(const SensorSuiteParams& p, const Model& model)
      : params(p), pressure(model.environment().atmosphere), m_N(p.magnetometer.calc_field_N()) {
    params.validate("sensors");
    accel_at_cg = params.accelerometer.r_BoS_B == Vec3::Zero();
    // Fixes in flight at once: those taken in (t - latency, t], one per 1/rate at most.
    const auto capacity = static_cast<std::size_t>(std::ceil(params.gps.latency * params.gps.rate_hz)) + 2;
    gps_buffer.resize(capacity);
  }

  SensorSuiteParams params;
  PressureAltitude pressure;
  Vec3 m_N;
  bool accel_at_cg = false;  // r_BoS_B = 0: the lever-arm terms vanish and are not computed
  SensorReadings readings;

  TriaxialChannel accel;
  TriaxialChannel gyro;
  TriaxialChannel mag;
  ScalarChannel baro;
  ScalarChannel pitot;

  NormalStream gps_noise;
  SampleClock gps_clock;
  Vec3 gps_error = Vec3::Zero();  // Gauss-Markov position error, NED (m)
  double gps_t_last = 0.0;
  std::vector<GpsFix> gps_buffer;  // ring buffer, allocated at construction
  std::size_t gps_head = 0;        // oldest pending fix
  std::size_t gps_count = 0;

  void sample_all(const SensorTruth& truth, bool first);
  GpsFix measure_gps(const FlightCondition& fc, double t, bool first);
  void deliver(const GpsFix& fix);
};

GpsFix SensorSuite::Impl::measure_gps(const FlightCondition& fc, double t, bool first) {
  const GpsParams& g = params.gps;
  // An axis with sigma = 0 keeps e = 0 and draws nothing; so does a velocity_noise of 0.
  if (first) {
    for (int i = 0; i < 3; ++i) {
      if (g.position_sigma[i] > 0.0) {
        gps_error[i] = g.position_sigma[i] * gps_noise.normal();  // the stationary distribution
      }
    }
  } else if (g.position_sigma.maxCoeff() > 0.0) {
    const double dt = std::max(t - gps_t_last, 0.0);
    const double a = std::exp(-dt / g.position_tau);
    const double drive = std::sqrt(std::max(0.0, -std::expm1(-2.0 * dt / g.position_tau)));
    for (int i = 0; i < 3; ++i) {
      if (g.position_sigma[i] > 0.0) {
        gps_error[i] = a * gps_error[i] + g.position_sigma[i] * drive * gps_noise.normal();
      }
    }
  }
  gps_t_last = t;
  GpsFix fix;
  fix.deliver_at = t + g.latency;
  fix.p_N = fc.p_NoBo_N + gps_error;
  fix.v_N = fc.v_NB_N;
  if (g.velocity_noise > 0.0) {
    for (int i = 0; i < 3; ++i) {
      fix.v_N[i] += g.velocity_noise * gps_noise.normal();
    }
  }
  fix.height = fc.geo.h - gps_error.z();
  gps_clock.advance(t);
  return fix;
}

void SensorSuite::Impl::deliver(const GpsFix& fix) {
  readings.gps_p_N_m = fix.p_N;
  readings.gps_v_N_mps = fix.v_N;
  readings.gps_height_m = fix.height;
  readings.gps_course_rad = std::atan2(fix.v_N.y(), fix.v_N.x());
  readings.gps_groundspeed_mps = std::hypot(fix.v_N.x(), fix.v_N.y());
}

void SensorSuite::Impl::sample_all(const SensorTruth& truth, bool first) {
  const FlightCondition& fc = *truth.fc;
  const double t = truth.t;
  SensorReadings& r = readings;
  if (params.accelerometer.enabled && (first || accel.clock.is_due(t))) {
    if (accel_at_cg) {
      r.accel_B_mps2 = accel.measure(params.accelerometer.errors, truth.specific_force_B, t, first);
    } else {
      const Vec3& rr = params.accelerometer.r_BoS_B;
      const Vec3& w = fc.w_IB_B;
      const Vec3 f_S = truth.specific_force_B + truth.w_dot_IB_B.cross(rr) + w.cross(w.cross(rr));
      r.accel_B_mps2 = accel.measure(params.accelerometer.errors, f_S, t, first);
    }
  }
  if (params.gyro.enabled && (first || gyro.clock.is_due(t))) {
    r.gyro_B_radps = gyro.measure(params.gyro.errors, fc.w_IB_B, t, first);
  }
  if (params.magnetometer.enabled && (first || mag.clock.is_due(t))) {
    r.mag_B = mag.measure(params.magnetometer.errors, fc.R_NB.transpose() * m_N, t, first);
  }
  if (params.baro.enabled && (first || baro.clock.is_due(t))) {
    r.baro_pressure_pa = baro.measure(params.baro.errors, pressure.calc_pressure(fc), t, first);
    r.baro_height_m = pressure.calc_height(r.baro_pressure_pa);
  }
  if (params.pitot.enabled && (first || pitot.clock.is_due(t))) {
    const double dp = 0.5 * fc.atmosphere.density * fc.air.airspeed * fc.air.airspeed;
    r.diff_pressure_pa = pitot.measure(params.pitot.errors, dp, t, first);
    r.indicated_airspeed_mps = std::sqrt(2.0 * std::max(r.diff_pressure_pa, 0.0) / kSeaLevelDensity);
  }
  if (params.gps.enabled) {
    if (first) {
      // The first fix is delivered at once (no earlier fix exists to hold), and not buffered.
      deliver(measure_gps(fc, t, true));
    } else {
      if (gps_clock.is_due(t)) {
        const GpsFix fix = measure_gps(fc, t, false);
        if (gps_count == gps_buffer.size()) {  // cannot happen with the capacity; never lose the newest
          deliver(gps_buffer[gps_head]);
          gps_head = (gps_head + 1) % gps_buffer.size();
          --gps_count;
        }
        gps_buffer[(gps_head + gps_count) % gps_buffer.size()] = fix;
        ++gps_count;
      }
      while (gps_count > 0) {
        const GpsFix& oldest = gps_buffer[gps_head];
        if (t < oldest.deliver_at - kClockTolerance * std::max(1.0, std::abs(oldest.deliver_at))) {
          break;
        }
        deliver(oldest);
        gps_head = (gps_head + 1) % gps_buffer.size();
        --gps_count;
      }
    }
  }
}

void calc_sensor_truth(const Model& model, double t, const StateVector& x, const Controls& u, const FlightCondition& fc,
                       SensorTruth& out, bool angular_acceleration) {
  const Wrench w = model.calc_total_wrench(fc, u, x);
  out.t = t;
  out.fc = &fc;
  out.specific_force_B = w.F_B * model.body().inverse_mass();
  if (angular_acceleration) {
    out.w_dot_IB_B = model.body().calc_w_dot(fc.w_IB_B, w.M_B);
  }
}

SensorSuite::SensorSuite(const SensorSuiteParams& params, const Model& model)
    : impl_(std::make_unique<Impl>(params, model)) {}
SensorSuite::~SensorSuite() = default;
SensorSuite::SensorSuite(SensorSuite&&) noexcept = default;
SensorSuite& SensorSuite::operator=(SensorSuite&&) noexcept = default;

void SensorSuite::reset(std::uint64_t seed, const SensorTruth& truth0) {
  if (truth0.fc == nullptr) {
    throw std::invalid_argument("SensorSuite::reset: truth0.fc is null");
  }
  Impl& s = *impl_;
  const SensorSuiteParams& p = s.params;
  const double t0 = truth0.t;
  using sensors_detail::calc_sensor_stream_seed;
  s.accel.reset(calc_sensor_stream_seed(seed, kAccel), t0, p.accelerometer.rate_hz);
  s.gyro.reset(calc_sensor_stream_seed(seed, kGyro), t0, p.gyro.rate_hz);
  s.mag.reset(calc_sensor_stream_seed(seed, kMag), t0, p.magnetometer.rate_hz);
  s.baro.reset(calc_sensor_stream_seed(seed, kBaro), t0, p.baro.rate_hz);
  s.pitot.reset(calc_sensor_stream_seed(seed, kPitot), t0, p.pitot.rate_hz);
  s.gps_noise = NormalStream(calc_sensor_stream_seed(seed, kGps));
  s.gps_clock.reset(t0, p.gps.rate_hz);
  s.gps_error.setZero();
  s.gps_t_last = t0;
  s.gps_head = 0;
  s.gps_count = 0;
  s.readings = SensorReadings{};
  s.sample_all(truth0, true);
}

void SensorSuite::sample(const SensorTruth& truth) {
  if (truth.fc != nullptr) {
    impl_->sample_all(truth, false);
  }
}

bool SensorSuite::reads_forces(double t) const {
  return impl_->params.accelerometer.enabled && impl_->accel.clock.is_due(t);
}

bool SensorSuite::reads_angular_acceleration() const {
  return impl_->params.accelerometer.enabled && !impl_->accel_at_cg;
}

const SensorReadings& SensorSuite::readings() const { return impl_->readings; }

std::vector<std::string> SensorSuite::output_names() const {
  const SensorSuiteParams& p = impl_->params;
  std::vector<std::string> names;
  if (p.accelerometer.enabled) {
    names.insert(names.end(), {"accel_x_mps2", "accel_y_mps2", "accel_z_mps2"});
  }
  if (p.gyro.enabled) {
    names.insert(names.end(), {"gyro_x_dps", "gyro_y_dps", "gyro_z_dps"});
  }
  if (p.magnetometer.enabled) {
    names.insert(names.end(), {"mag_x_nT", "mag_y_nT", "mag_z_nT"});
  }
  if (p.baro.enabled) {
    names.insert(names.end(), {"baro_pressure_pa", "baro_height_m"});
  }
  if (p.pitot.enabled) {
    names.insert(names.end(), {"diff_pressure_pa", "ias_mps"});
  }
  if (p.gps.enabled) {
    names.insert(names.end(), {"gps_n_m", "gps_e_m", "gps_d_m", "gps_vn_mps", "gps_ve_mps", "gps_vd_mps",
                               "gps_height_m", "gps_course_deg", "gps_groundspeed_mps"});
  }
  return names;
}

int SensorSuite::output_count() const {
  const SensorSuiteParams& p = impl_->params;
  return 3 * (int{p.accelerometer.enabled} + int{p.gyro.enabled} + int{p.magnetometer.enabled}) +
         2 * (int{p.baro.enabled} + int{p.pitot.enabled}) + 9 * int{p.gps.enabled};
}

void SensorSuite::calc_outputs(double* out) const {
  const SensorSuiteParams& p = impl_->params;
  const SensorReadings& r = impl_->readings;
  int i = 0;
  const auto put3 = [&](const Vec3& v, double scale) {
    for (int k = 0; k < 3; ++k) {
      out[i++] = v[k] * scale;
    }
  };
  if (p.accelerometer.enabled) {
    put3(r.accel_B_mps2, 1.0);
  }
  if (p.gyro.enabled) {
    put3(r.gyro_B_radps, kRadToDeg);
  }
  if (p.magnetometer.enabled) {
    put3(r.mag_B, 1.0);
  }
  if (p.baro.enabled) {
    out[i++] = r.baro_pressure_pa;
    out[i++] = r.baro_height_m;
  }
  if (p.pitot.enabled) {
    out[i++] = r.diff_pressure_pa;
    out[i++] = r.indicated_airspeed_mps;
  }
  if (p.gps.enabled) {
    put3(r.gps_p_N_m, 1.0);
    put3(r.gps_v_N_mps, 1.0);
    out[i++] = r.gps_height_m;
    out[i++] = r.gps_course_rad * kRadToDeg;
    out[i++] = r.gps_groundspeed_mps;
  }
}

}  // namespace uavdyn

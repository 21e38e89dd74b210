#include "uavdyn/dynamics/model.hpp"

#include <fmt/format.h>
#include <cmath>
#include <utility>

#include "uavdyn/core/error.hpp"
#include "uavdyn/frames/wind_triangle.hpp"
#include "uavdyn/math/quaternion.hpp"

// The flight condition of every derivative evaluation: GCC otherwise leaves Eigen's small matrix
// products in it as calls, whose arguments go through memory (a store read back at another width
// stalls the pipeline).
#if defined(__GNUC__) && !defined(__clang__)
#define UAVDYN_FLATTEN [[gnu::flatten]]
#else
#define UAVDYN_FLATTEN
#endif

namespace uavdyn {

Model::Model(const RigidBody& body, const Environment& env, std::vector<std::unique_ptr<ForceComponent>> components,
             const ControlSystem& controls, std::vector<std::unique_ptr<StateBlock>> extra_blocks)
    : body_(body),
      env_(env),
      controls_(std::make_unique<ControlSystem>(controls)),
      components_(std::move(components)),
      extra_blocks_(std::move(extra_blocks)),
      ned_(env.earth.origin, env.earth.ellipsoid) {
  env_.validate();
  for (std::size_t i = 0; i < components_.size(); ++i) {
    if (!components_[i]) {
      throw ConfigError(fmt::format("model: component {} is null", i));
    }
  }
  for (std::size_t i = 0; i < extra_blocks_.size(); ++i) {
    if (!extra_blocks_[i]) {
      throw ConfigError(fmt::format("model: extra block {} is null", i));
    }
  }
  if (env_.turbulence) {
    turbulence_ = std::make_unique<TurbulenceBlock>(*env_.turbulence, env_.terrain_height);
  }
  if (!env_.gusts.empty()) {
    gusts_ = std::make_unique<GustBlock>(env_.gusts);
  }
  // The layout (class doc): actuators, turbulence, gusts, components, extra blocks. A block is laid
  // out here (its offset set), read-only afterwards.
  std::vector<StateBlock*> layout = {controls_.get()};
  if (turbulence_) {
    layout.push_back(turbulence_.get());
  }
  if (gusts_) {
    layout.push_back(gusts_.get());
  }
  for (const auto& c : components_) {
    layout.push_back(c.get());
  }
  for (const auto& b : extra_blocks_) {
    layout.push_back(b.get());
  }
  for (StateBlock* b : layout) {
    b->set_state_offset(state_count_);
    state_count_ += b->state_count();
    blocks_.push_back(b);
    // The actuators and the turbulence write their rates with the flight condition, which reads
    // them (fill_flight_condition); every other block with states after the forces.
    if (b->state_count() > 0 && b != controls_.get() && b != turbulence_.get()) {
      rate_blocks_.push_back(b);
    }
  }
  if (state_count_ > kMaxStates) {
    // The state vector's storage is inline and fixed (no heap in the step): more states cannot be held.
    const auto count = [](const auto& blocks) {
      int n = 0;
      for (const auto& b : blocks) {
        n += b->state_count();
      }
      return n;
    };
    const int others = count(extra_blocks_);
    throw ConfigError(fmt::format(
        "the model has {} states, more than the limit of {} (the state vector's fixed storage): {} rigid-body, "
        "{} actuator, {} turbulence, {} discrete-gust (one per gust), {} component (e.g. rotor speeds){}; use fewer "
        "gusts or propulsion units with rotor dynamics",
        state_count_, kMaxStates, static_cast<int>(StateIndex::kRigidBodyCount), controls_->state_count(),
        turbulence_ ? turbulence_->state_count() : 0, gusts_ ? gusts_->state_count() : 0, count(components_),
        others > 0 ? fmt::format(", {} other", others) : std::string()));
  }
  const Geodetic& o = env_.earth.origin;
  north_per_lat_ = calc_meridian_radius(o.lat, env_.earth.ellipsoid) + o.h;
  east_per_lon_ = (calc_prime_vertical_radius(o.lat, env_.earth.ellipsoid) + o.h) * std::cos(o.lat);
  lat_per_north_ = 1.0 / north_per_lat_;
  lon_per_east_ = east_per_lon_ > 0.0 ? 1.0 / east_per_lon_ : 0.0;
  // Only the components, the turbulence, the gusts and the extra blocks read the air and the
  // deflections; the actuators' rates read x and u only.
  const bool reads_air = !components_.empty() || turbulence_ || gusts_ || !extra_blocks_.empty();
  derivative_detail_ = reads_air ? FlightConditionDetail::dynamics : FlightConditionDetail::rigid_body;
}

std::vector<std::string> Model::state_names() const {
  std::vector<std::string> names = rigid_body_state_names(env_.earth.kind);
  for (const StateBlock* b : blocks_) {
    for (auto& n : b->state_names()) {
      names.push_back(std::move(n));
    }
  }
  return names;
}

FlightCondition Model::calc_flight_condition(double t, const StateVector& x, const Controls& u,
                                             FlightConditionDetail detail) const {
  FlightCondition fc;
  fill_flight_condition(t, x, u, detail, fc, nullptr, nullptr);
  return fc;
}

UAVDYN_FLATTEN void Model::fill_flight_condition(double t, const StateVector& x, const Controls& u,
                                                 FlightConditionDetail detail, FlightCondition& fc,
                                                 const StepInputs* in, StateVector* xdot,
                                                 const DerivativeData* expansion) const {
  const bool rigid_body_only = detail == FlightConditionDetail::rigid_body;
  const bool stepping_only = detail == FlightConditionDetail::stepping;
  if (stepping_only) {
    fc.deflections = Deflections{};
  } else if (rigid_body_only) {
    fc = FlightCondition{};  // what the detail leaves out at its defaults (a bare body: cheap)
    if (xdot != nullptr) {
      controls_->calc_state_derivative(x, u, *xdot);
    }
  } else if (xdot != nullptr) {
    controls_->calc_deflections_and_rates(x, u, fc.deflections, *xdot);
  } else {
    fc.deflections = controls_->calc_deflections(x, u);
  }
  fc.t = t;
  // The products below read these locals, not the fields just stored (a store read back at
  // another width stalls the pipeline).
  const Vec3 p = x.segment<3>(StateIndex::kPosition);
  const Vec3 v_B = x.segment<3>(StateIndex::kVelocity);
  const Mat3 R_XB = calc_R_from_q(from_wxyz(x.segment<4>(StateIndex::kQuaternion)));
  fc.v_B = v_B;
  fc.w_IB_B = x.segment<3>(StateIndex::kRates);
  fc.R_XB = R_XB;
  const bool full = detail == FlightConditionDetail::full;
  const double omega = env_.earth.rotation_rate();

  Vec3 w_EB_B = fc.w_IB_B;
  Mat3 R_NB = R_XB;
  if (env_.earth.kind == EarthKind::flat) {
    const Geodetic& o = env_.earth.origin;
    fc.p_NoBo_N = p;
    fc.geo.lat = o.lat + p.x() * lat_per_north_;
    fc.geo.lon = east_per_lon_ > 0.0 ? wrap_pi(o.lon + p.y() * lon_per_east_) : o.lon;
    fc.geo.h = o.h - p.z();
    fc.R_NB = R_XB;
    fc.w_NB_B = fc.w_IB_B;
    fc.gravity = std::get<FlatGravityModel>(env_.gravity).calc_gravity_N(fc.geo);
    if (full) {
      fc.v_NB_N = R_XB * v_B;
      fc.local_gravity = fc.gravity.norm();
    } else {
      fc.v_NB_N.setZero();
      fc.local_gravity = 0.0;
    }
  } else {
    fc.gravity = std::get<GravitationModel>(env_.gravity).calc_gravitation_E(p);
    if (rigid_body_only) {
      return;  // the equations need neither the geodetic position nor R_NB
    }
    // The sines and cosines of lat and lon from the conversion's algebra, not from sin and cos
    // of its angles (docs/models.md, "Geodetic position and the NED rotation without
    // trigonometric calls").
    GeodeticTrig trig;
    if (expansion == nullptr || !expansion->geodetic_.calc(p, fc.geo, trig)) {
      fc.geo = calc_geodetic(p, env_.earth.ellipsoid, trig);
    }
    const Mat3 R_EN = calc_R_EN(trig);
    R_NB = R_EN.transpose() * R_XB;
    fc.R_NB = R_NB;
    // R_BX (0, 0, omega) is omega times the last row of R_XB (the products with the zeros dropped).
    w_EB_B -= omega * R_XB.row(2).transpose();
    if (full) {
      fc.p_NoBo_N = ned_.calc_p_NoP_N(p);
      const Vec3 v_NB_N = R_NB * v_B;
      fc.v_NB_N = v_NB_N;
      fc.w_NB_B = w_EB_B - R_NB.transpose() * calc_transport_rate(fc.geo, v_NB_N, env_.earth.ellipsoid);
      fc.local_gravity = fc.gravity.norm();  // gravitation, as the NESC check-cases report it
    } else {
      fc.p_NoBo_N.setZero();
      fc.v_NB_N.setZero();
      fc.w_NB_B.setZero();
      fc.local_gravity = 0.0;
    }
  }
  if (rigid_body_only) {
    return;
  }
  fc.w_AB_B = w_EB_B;  // the air mass turns with the Earth
  if (expansion == nullptr || !expansion->atmosphere_.calc(fc.geo.h, fc.atmosphere)) {
    env_.atmosphere.calc(fc.geo.h, fc.atmosphere);
  }
  fc.v_AB_B = v_B;
  if (env_.wind.is_calm()) {
    fc.v_NA_N.setZero();  // and no rotation of it
  } else {
    const Vec3 v_NA_N = env_.wind.calc_wind_N(fc.geo.h);
    fc.v_NA_N = v_NA_N;
    fc.v_AB_B -= R_NB.transpose() * v_NA_N;
  }
  fc.mean_airspeed = fc.v_AB_B.norm();
  if (stepping_only) {
    fc.w_AB_B.setZero();
    fc.v_AB_B.setZero();
    fc.gust = Gust{};
    fc.air = AirData{};
    fc.qbar = 0.0;
    fc.mach = 0.0;
    return;
  }
  if (turbulence_) {
    fc.gust = xdot != nullptr ? turbulence_->calc_gust_and_rates(fc, x, *in, *xdot) : turbulence_->calc_gust(x);
    fc.v_AB_B -= fc.gust.v_B;
    fc.w_AB_B -= fc.gust.w_B;
  } else {
    fc.gust = Gust{};
  }
  // Discrete gusts: functions of their penetration distances, added to the turbulence's gust.
  if (gusts_) {
    for (std::size_t i = 0; i < gusts_->size(); ++i) {
      const Vec3 v_gust_B = gusts_->calc_gust_B(i, x);
      fc.gust.v_B += v_gust_B;
      fc.v_AB_B -= v_gust_B;
    }
  }
  fc.air = calc_air_data(fc.v_AB_B);
  fc.qbar = 0.5 * fc.atmosphere.density * fc.air.airspeed * fc.air.airspeed;
  fc.mach = fc.air.airspeed / fc.atmosphere.speed_of_sound;
}

Wrench Model::calc_total_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x,
                                Wrench* per_component) const {
  Wrench total;
  for (size_t i = 0; i < components_.size(); ++i) {
    const Wrench w = components_[i]->calc_wrench(fc, u, x);
    if (per_component != nullptr) {
      per_component[i] = w;
    }
    total += w;
  }
  return total;
}

void Model::calc_derivative(double t, const StateVector& x, const Controls& u, const StepInputs& in, StateVector& xdot,
                            DerivativeData* data) const {
  if (data == nullptr) {
    DerivativeData local;
    calc_derivative(t, x, u, in, xdot, &local);
    return;
  }
  FlightCondition& fc = data->fc_;
  fill_flight_condition(t, x, u, derivative_detail_, fc, &in, &xdot, data);
  const Wrench w = calc_total_wrench(fc, u, x);
  RigidBodyInputs rb;
  rb.F_Bo_B = w.F_B;
  rb.M_Bo_B = w.M_B;
  rb.gravity = fc.gravity;
  calc_rigid_body_derivative(body_, env_.earth, x, fc.R_XB, rb, xdot);
  for (const StateBlock* b : rate_blocks_) {
    b->calc_state_derivative(fc, u, x, in, xdot);
  }
}

void Model::expand_about(const StateVector& x, DerivativeData& data) const {
  const Vec3 p = x.segment<3>(StateIndex::kPosition);
  static_assert(GeodeticExpansion::kRadius == AtmosphereExpansion::kRadius);
  if (data.expanded_ && (p - data.p_).squaredNorm() <= kReexpandDistance * kReexpandDistance) {
    return;  // the stages of a step from here stay within the series' radius of its point
  }
  data.expanded_ = true;
  data.p_ = p;
  double h = env_.earth.origin.h - p.z();  // the flat Earth's height
  if (env_.earth.kind == EarthKind::flat) {
    data.geodetic_.clear();
  } else {
    data.geodetic_.reset(p, env_.earth.ellipsoid);
    h = data.geodetic_.origin().h;
  }
  data.atmosphere_.reset(env_.atmosphere, h);
}

void Model::calc_step_inputs(const FlightCondition& fc, const std::array<double, 6>& noise, StepInputs& in) const {
  in.turbulence_noise = noise;
  if (turbulence_) {
    in.turbulence_coefficients = turbulence_->calc_coefficients(fc);
    in.coefficients_held = true;
  } else {
    in.coefficients_held = false;
  }
}

StateVector Model::make_state(const InitialCondition& ic, const Controls& u) const {
  const EarthModel& earth = env_.earth;
  const bool flat = earth.kind == EarthKind::flat;
  const Geodetic& o = earth.origin;
  RigidBodyState s;
  // Position, and the geodetic position that the attitude and the wind refer to.
  Geodetic geo;
  if (flat) {
    if (ic.position_kind == InitialCondition::Position::ned) {
      s.position = ic.p_NoBo_N;
    } else {
      const double east = east_per_lon_ > 0.0 ? wrap_pi(ic.geodetic.lon - o.lon) * east_per_lon_ : 0.0;
      s.position = Vec3((ic.geodetic.lat - o.lat) * north_per_lat_, east, o.h - ic.geodetic.h);
    }
    geo = Geodetic{o.lat, o.lon, o.h - s.position.z()};
  } else {
    s.position = ic.position_kind == InitialCondition::Position::ned ? ned_.calc_p_EoP_E(ic.p_NoBo_N)
                                                                     : calc_p_EoP_E(ic.geodetic, earth.ellipsoid);
    geo = calc_geodetic(s.position, earth.ellipsoid);
  }
  const Mat3 R_NB = calc_R_NB_from_euler(ic.euler);
  const Mat3 R_EN = flat ? Mat3::Identity() : calc_R_EN(geo.lat, geo.lon);
  const Mat3 R_XB = R_EN * R_NB;  // X = N (flat) or E
  s.q = calc_q_from_R(R_XB);

  switch (ic.velocity_kind) {
    case InitialCondition::Velocity::ned:
      s.v_B = R_NB.transpose() * ic.v_NB_N;
      break;
    case InitialCondition::Velocity::body:
      s.v_B = ic.v_B;
      break;
    case InitialCondition::Velocity::air:
      s.v_B = calc_v_AB_B(ic.airspeed, ic.alpha, ic.beta) + R_NB.transpose() * env_.wind.calc_wind_N(geo.h);
      break;
  }

  const Vec3 w_IE_E(0.0, 0.0, earth.rotation_rate());
  switch (ic.rates_frame) {
    case InitialCondition::RatesFrame::inertial:
      s.w_IB_B = ic.w_B;
      break;
    case InitialCondition::RatesFrame::earth:
      s.w_IB_B = ic.w_B + R_XB.transpose() * w_IE_E;
      break;
    case InitialCondition::RatesFrame::ned: {
      const Vec3 w_EN_N = flat ? Vec3::Zero() : calc_transport_rate(geo, R_NB * s.v_B, earth.ellipsoid);
      s.w_IB_B = ic.w_B + R_XB.transpose() * w_IE_E + R_NB.transpose() * w_EN_N;
      break;
    }
  }
  StateVector x = StateVector::Zero(state_count_);
  pack_rigid_body(s, x);
  settle_extra_states(0.0, u, x);
  return x;
}

void Model::settle_extra_states(double t, const Controls& u, StateVector& x) const {
  controls_->init_states(u, x);  // first: the flight condition's deflections read the actuators
  const FlightCondition fc = calc_flight_condition(t, x, u, FlightConditionDetail::dynamics);
  for (const StateBlock* b : blocks_) {
    b->settle_states(fc, u, x);
  }
}

}  // namespace uavdyn

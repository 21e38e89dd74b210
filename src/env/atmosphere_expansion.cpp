#include "uavdyn/env/atmosphere_expansion.hpp"

#include <cmath>

namespace uavdyn {

namespace {

// 1 / n for the series' recurrences (a product, not a division, in each step's expansion).
constexpr std::array<double, AtmosphereExpansion::kDegree + 1> kInverse = {0.0,       1.0,       1.0 / 2.0, 1.0 / 3.0,
                                                                           1.0 / 4.0, 1.0 / 5.0, 1.0 / 6.0};

template <std::size_t N>
double horner(const std::array<double, N>& c, double x) {
  double y = c[N - 1];
  for (std::size_t i = N - 1; i-- > 0;) {
    y = y * x + c[i];
  }
  return y;
}

}  // namespace

bool AtmosphereExpansion::reset(const AtmosphereModel& model, double z0) {
  usable_ = false;
  const auto* us = std::get_if<Us1976Atmosphere>(&model.model());
  if (us == nullptr || !(z0 - kRadius >= kUs1976MinAltitude && z0 + kRadius <= kUs1976UnitMolarMassTop)) {
    return false;
  }
  const auto& layers = us->layers();
  const int b = us->layer_of(calc_geopotential_altitude(z0));
  const bool above_base = b == 0 || calc_geopotential_altitude(z0 - kRadius) >= layers[b].base_geopotential_altitude;
  const bool below_top = calc_geopotential_altitude(z0 + kRadius) < layers[b + 1].base_geopotential_altitude;
  if (!(above_base && below_top)) {
    return false;
  }
  s0_ = us->calc(z0);
  z0_ = z0;
  const double s = kUs1976R0 + z0;
  sigma_ = 1.0 / s;
  g_ = (kUs1976R0 * sigma_) * (kUs1976R0 * sigma_);
  const Us1976Layer& l = layers[b];
  lapse_ = l.lapse_rate;
  gas_constant_ = us->params().gas_constant;
  const double T0 = s0_.temperature;
  const double tm_std0 = T0 - us->params().temperature_offset;
  // P: (1 + x)^alpha, x = (L / T_M,std0) dH, alpha = -g0 / (R L), by the binomial series; or
  // exp(-k dH), k = g0 / (R T_M,b).
  pressure_[0] = 1.0;
  if (lapse_ != 0.0) {
    const double alpha = -us->exponent(b);
    const double x_per_dH = lapse_ / tm_std0;
    for (int n = 1; n <= kDegree; ++n) {
      pressure_[n] = pressure_[n - 1] * (alpha - (n - 1)) * kInverse[n] * x_per_dH;
    }
  } else {
    const double k = us->exponent(b);
    for (int n = 1; n <= kDegree; ++n) {
      pressure_[n] = pressure_[n - 1] * -k * kInverse[n];
    }
  }
  // rho / rho0 = P(dH) T0 / T = P(dH) sum (-L dH / T0)^n, truncated at kDegree.
  const double q = -lapse_ / T0;
  for (int n = 0; n <= kDegree; ++n) {
    double sum = 0.0;
    double qm = 1.0;  // q^(n - i)
    for (int i = n; i >= 0; --i) {
      sum += pressure_[i] * qm;
      qm *= q;
    }
    density_[n] = sum;
  }
  usable_ = true;
  return true;
}

bool AtmosphereExpansion::calc(double z, AtmosphereState& out) const {
  const double dz = z - z0_;
  if (!(usable_ && std::abs(dz) <= kRadius)) {
    return false;
  }
  const double dH = g_ * dz * (1.0 - sigma_ * dz * (1.0 - sigma_ * dz));
  const double T = s0_.temperature + lapse_ * dH;
  out.temperature = T;
  out.molecular_scale_temperature = T;  // M = M0 below 80 km
  out.pressure = s0_.pressure * horner(pressure_, dH);
  out.density = s0_.density * horner(density_, dH);
  out.speed_of_sound = std::sqrt(kUs1976Gamma * gas_constant_ * T);
  out.dynamic_viscosity = calc_sutherland_viscosity(T);
  out.kinematic_viscosity = out.dynamic_viscosity / out.density;
  out.out_of_range = false;
  return true;
}

}  // namespace uavdyn

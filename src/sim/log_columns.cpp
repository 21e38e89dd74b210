#include "uavdyn/sim/log_columns.hpp"

#include <string>
#include <utility>

#include "uavdyn/math/euler.hpp"

namespace uavdyn {

namespace {
constexpr const char* kFixedColumns[] = {
    "time_s",      "lat_deg",       "lon_deg",     "h_m",          "north_m",          "east_m",
    "down_m",      "v_north_mps",   "v_east_mps",  "v_down_mps",   "u_mps",            "v_mps",
    "w_mps",       "roll_deg",      "pitch_deg",   "yaw_deg",      "p_dps",            "q_dps",
    "r_dps",       "airspeed_mps",  "alpha_deg",   "beta_deg",     "mach",             "qbar_pa",
    "temperature_K", "pressure_pa", "density_kgpm3", "speed_of_sound_mps", "gravity_mps2", "p_ned_dps",
    "q_ned_dps",   "r_ned_dps",     "wind_north_mps", "wind_east_mps", "wind_down_mps", "elevator_deg",
    "aileron_deg", "rudder_deg",    "flaps_deg",   "throttle",     "gust_u_mps",       "gust_v_mps",
    "gust_w_mps",  "gust_p_dps",    "gust_q_dps",  "gust_r_dps"};
constexpr int kFixedCount = static_cast<int>(sizeof(kFixedColumns) / sizeof(kFixedColumns[0]));

}  // namespace

std::vector<std::string> log_column_names(const Model& model, const LogOptions& options) {
  std::vector<std::string> names(std::begin(kFixedColumns), std::end(kFixedColumns));
  const std::vector<std::string> states = model.state_names();
  names.insert(names.end(), states.begin() + StateIndex::kRigidBodyCount, states.end());
  for (const StateBlock* b : model.blocks()) {
    for (auto& n : b->output_names()) {
      names.push_back(std::move(n));
    }
  }
  if (options.component_forces) {
    for (const auto& c : model.components()) {
      const std::string n(c->name());
      for (const char* axis : {"Fx_", "Fy_", "Fz_"}) {
        names.push_back(axis + n + "_N");
      }
      for (const char* axis : {"Mx_", "My_", "Mz_"}) {
        names.push_back(axis + n + "_Nm");
      }
    }
    names.insert(names.end(), {"Fx_gravity_N", "Fy_gravity_N", "Fz_gravity_N"});
  }
  return names;
}

void fill_log_row(const Model& model, const FlightCondition& fc, const StateVector& x, double* row,
                  const LogOptions& options) {
  const EulerAngles e = calc_euler_from_R_NB(fc.R_NB);
  const double values[kFixedCount] = {fc.t,
                                      fc.geo.lat * kDegPerRad,
                                      fc.geo.lon * kDegPerRad,
                                      fc.geo.h,
                                      fc.p_NoBo_N.x(),
                                      fc.p_NoBo_N.y(),
                                      fc.p_NoBo_N.z(),
                                      fc.v_NB_N.x(),
                                      fc.v_NB_N.y(),
                                      fc.v_NB_N.z(),
                                      fc.v_B.x(),
                                      fc.v_B.y(),
                                      fc.v_B.z(),
                                      e.roll * kDegPerRad,
                                      e.pitch * kDegPerRad,
                                      e.yaw * kDegPerRad,
                                      fc.w_IB_B.x() * kDegPerRad,
                                      fc.w_IB_B.y() * kDegPerRad,
                                      fc.w_IB_B.z() * kDegPerRad,
                                      fc.air.airspeed,
                                      fc.air.alpha * kDegPerRad,
                                      fc.air.beta * kDegPerRad,
                                      fc.mach,
                                      fc.qbar,
                                      fc.atmosphere.temperature,
                                      fc.atmosphere.pressure,
                                      fc.atmosphere.density,
                                      fc.atmosphere.speed_of_sound,
                                      fc.local_gravity,
                                      fc.w_NB_B.x() * kDegPerRad,
                                      fc.w_NB_B.y() * kDegPerRad,
                                      fc.w_NB_B.z() * kDegPerRad,
                                      fc.v_NA_N.x(),
                                      fc.v_NA_N.y(),
                                      fc.v_NA_N.z(),
                                      fc.deflections.elevator * kDegPerRad,
                                      fc.deflections.aileron * kDegPerRad,
                                      fc.deflections.rudder * kDegPerRad,
                                      fc.deflections.flaps * kDegPerRad,
                                      fc.deflections.throttle,
                                      fc.gust.v_B.x(),
                                      fc.gust.v_B.y(),
                                      fc.gust.v_B.z(),
                                      fc.gust.w_B.x() * kDegPerRad,
                                      fc.gust.w_B.y() * kDegPerRad,
                                      fc.gust.w_B.z() * kDegPerRad};
  int k = 0;
  for (; k < kFixedCount; ++k) {
    row[k] = values[k];
  }
  for (int i = StateIndex::kRigidBodyCount; i < model.state_count(); ++i) {
    row[k++] = x[i];
  }
  for (const StateBlock* b : model.blocks()) {
    b->calc_outputs(fc, x, row + k);
    k += b->output_count();
  }
  if (options.component_forces) {
    for (const auto& c : model.components()) {
      const Wrench w = c->calc_wrench(fc, Controls{}, x);
      for (int i = 0; i < 3; ++i) {
        row[k++] = w.F_B[i];
      }
      for (int i = 0; i < 3; ++i) {
        row[k++] = w.M_B[i];
      }
    }
    // Gravity (flat Earth, in N) or gravitation (round Earth, in E), rotated into B by R_XB^T.
    const Vec3 Fgravity_B = model.body().mass() * (fc.R_XB.transpose() * fc.gravity);
    for (int i = 0; i < 3; ++i) {
      row[k++] = Fgravity_B[i];
    }
  }
}

}  // namespace uavdyn

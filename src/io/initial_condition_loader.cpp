// The `initial` section: position (geodetic or NED), velocity (NED, body or air data), attitude
// and body rates. The position and the velocity mappings each take exactly one form.

#include <array>
#include <limits>
#include <string_view>
#include <vector>

#include "io/internal/sections.hpp"

namespace uavdyn::io_detail {

namespace {

/// The keys of `r` among `keys`, in that order.
template <std::size_t N>
std::vector<std::string_view> present(const MapReader& r, const std::array<std::string_view, N>& keys) {
  std::vector<std::string_view> out;
  for (std::string_view k : keys) {
    if (r.has(k)) {
      out.push_back(k);
    }
  }
  return out;
}

constexpr std::array<std::string_view, 3> kGeodeticKeys{"lat_deg", "lon_deg", "h_m"};
constexpr std::array<std::string_view, 3> kNedKeys{"north_m", "east_m", "down_m"};

void read_position(const Value& value, InitialCondition& ic) {
  const MapReader r(value, {"lat_deg", "lon_deg", "h_m", "north_m", "east_m", "down_m"});
  const auto geodetic = present(r, kGeodeticKeys);
  const auto ned = present(r, kNedKeys);
  if (!geodetic.empty() && !ned.empty()) {
    r.fail(fmt::format("give one form, either {{lat_deg, lon_deg, h_m}} or {{north_m, east_m, down_m}}; found "
                       "both {} and {}",
                       geodetic.front(), ned.front()));
  }
  if (geodetic.empty() && ned.empty()) {
    r.fail("give one form, either {lat_deg, lon_deg, h_m} or {north_m, east_m, down_m}");
  }
  if (!geodetic.empty()) {
    ic.position_kind = InitialCondition::Position::geodetic;
    ic.geodetic = read_geodetic(r);
  } else {
    ic.position_kind = InitialCondition::Position::ned;
    ic.p_NoBo_N = Vec3(r.number("north_m"), r.number("east_m"), r.number("down_m"));
  }
}

void read_velocity(const Value& value, InitialCondition& ic) {
  const MapReader r(value, {"ned_mps", "body_mps", "airspeed_mps", "alpha_deg", "beta_deg"});
  std::vector<std::string_view> forms;
  for (std::string_view k : {"ned_mps", "body_mps"}) {
    if (r.has(k)) {
      forms.push_back(k);
    }
  }
  const bool air = r.has("airspeed_mps") || r.has("alpha_deg") || r.has("beta_deg");
  if (air) {
    forms.push_back("airspeed_mps");
  }
  constexpr const char* kForms = "{ned_mps}, {body_mps} or {airspeed_mps, alpha_deg, beta_deg}";
  if (forms.size() > 1) {
    r.fail(fmt::format("give one form, {}; found {} and {}", kForms, forms[0], forms[1]));
  }
  if (forms.empty()) {
    r.fail(fmt::format("give one form, {}", kForms));
  }
  if (r.has("ned_mps")) {
    ic.velocity_kind = InitialCondition::Velocity::ned;
    ic.v_NB_N = r.require("ned_mps").vec3("north, east, down");
  } else if (r.has("body_mps")) {
    ic.velocity_kind = InitialCondition::Velocity::body;
    ic.v_B = r.require("body_mps").vec3("u, v, w");
  } else {
    ic.velocity_kind = InitialCondition::Velocity::air;
    const Value airspeed = r.require("airspeed_mps");
    ic.airspeed = airspeed.number();
    if (!(ic.airspeed >= 0.0)) {
      airspeed.fail("must be >= 0");
    }
    const auto alpha = r.find("alpha_deg");
    const auto beta = r.find("beta_deg");
    ic.alpha = alpha ? alpha->number_in(-180.0, 180.0) * kRadPerDeg : 0.0;
    ic.beta = beta ? beta->number_in(-90.0, 90.0) * kRadPerDeg : 0.0;
  }
}

EulerAngles read_euler(const Value& value) {
  const MapReader r(value, {"roll", "pitch", "yaw"});
  EulerAngles e;
  e.roll = r.number_or("roll", 0.0) * kRadPerDeg;
  if (const auto pitch = r.find("pitch")) {
    e.pitch = pitch->number_in(-90.0, 90.0) * kRadPerDeg;
  }
  e.yaw = r.number_or("yaw", 0.0) * kRadPerDeg;
  return e;
}

void read_rates(const Value& value, InitialCondition& ic) {
  const MapReader r(value, {"p", "q", "r", "relative_to"});
  ic.w_B = Vec3(r.number_or("p", 0.0), r.number_or("q", 0.0), r.number_or("r", 0.0)) * kRadPerDeg;
  if (const auto frame = r.find("relative_to")) {
    ic.rates_frame = frame->choice<InitialCondition::RatesFrame>({{"inertial", InitialCondition::RatesFrame::inertial},
                                                                  {"earth", InitialCondition::RatesFrame::earth},
                                                                  {"ned", InitialCondition::RatesFrame::ned}});
  }
}

/// `initial.trim`: Beard & McLain's steady flight above the origin (TrimSpec::steady).
TrimSpec read_trim(const Value& value) {
  const MapReader r(value, {"airspeed_mps", "gamma_deg", "radius_m", "h_m", "yaw_deg", "hold"});
  const Value airspeed = r.require("airspeed_mps");
  if (!(airspeed.number() > 0.0)) {
    airspeed.fail("must be > 0");
  }
  double radius = std::numeric_limits<double>::infinity();
  if (const auto radius_value = r.find("radius_m")) {
    radius = radius_value->number();
    if (radius == 0.0) {
      radius_value->fail("must be nonzero (leave it out for straight flight)");
    }
  }
  TrimHold hold = TrimHold::automatic;
  if (const auto hold_value = r.find("hold")) {
    hold = hold_value->choice<TrimHold>(
        {{"auto", TrimHold::automatic}, {"roll", TrimHold::roll}, {"sideslip", TrimHold::sideslip}});
  }
  const double gamma = r.find("gamma_deg") ? r.require("gamma_deg").number_in(-90.0, 90.0) * kRadPerDeg : 0.0;
  TrimSpec spec = TrimSpec::steady(airspeed.number(), gamma, radius, hold);
  spec.h = r.number("h_m");
  spec.yaw = r.number_or("yaw_deg", 0.0) * kRadPerDeg;
  return spec;
}

}  // namespace

InitialCondition read_initial(const Value& initial, std::optional<TrimSpec>& trim) {
  const MapReader r(initial, {"position", "velocity", "euler_deg", "body_rates_dps", "trim"});
  InitialCondition ic;
  if (const auto trim_value = r.find("trim")) {
    for (std::string_view other : {"position", "velocity", "euler_deg", "body_rates_dps"}) {
      if (r.has(other)) {
        r.require(other).fail("not allowed with initial.trim (the trim sets the whole initial state)");
      }
    }
    trim = read_trim(*trim_value);
    return ic;
  }
  read_position(r.require("position"), ic);
  read_velocity(r.require("velocity"), ic);
  if (const auto euler = r.find("euler_deg")) {
    ic.euler = read_euler(*euler);
  }
  ic.rates_frame = InitialCondition::RatesFrame::inertial;
  if (const auto rates = r.find("body_rates_dps")) {
    read_rates(*rates, ic);
  }
  return ic;
}

}  // namespace uavdyn::io_detail

#include "uavdyn/guidance/guidance.hpp"

#include <fmt/format.h>

#include <cmath>

#include "uavdyn/core/error.hpp"
#include "uavdyn/guidance/command_schedule.hpp"
#include "uavdyn/guidance/path_follower.hpp"

namespace uavdyn {

namespace {

constexpr int kLine = 0, kOrbit = 1, kSchedule = 2;

/// Whether p is in the half-plane H(z, n) = {p : (p - z) . n >= 0}, horizontal components only.
bool in_half_plane(const Vec3& p, const Vec3& z, const Vec3& n) {
  return (p.x() - z.x()) * n.x() + (p.y() - z.y()) * n.y() >= 0.0;
}

Vec3 horizontal(const Vec3& v) { return {v.x(), v.y(), 0.0}; }

}  // namespace

Guidance::Guidance(const MissionParams& params) : params_(params) {
  params_.validate("mission");
  for (size_t i = 0; i < params_.waypoints.size(); ++i) {
    if (!params_.waypoints[i].p_N.allFinite()) {
      throw ConfigError(
          fmt::format("mission.waypoints[{}]: given geodetically and not resolved: call "
                      "resolve_waypoints with the scenario's origin first",
                      i));
    }
  }
  legs_ = params_.waypoints.empty() ? 0 : static_cast<int>(params_.waypoints.size()) - 1;
  if (!params_.commands) {
    turn_radius_ = params_.transition == Transition::straight ? 0.0 : params_.calc_turn_radius();
    enter_leg(0);
  }
}

Vec3 Guidance::leg_q(int i) const { return (params_.waypoints[i + 1].p_N - params_.waypoints[i].p_N).normalized(); }

Vec3 Guidance::leg_qh(int i) const {
  return horizontal(params_.waypoints[i + 1].p_N - params_.waypoints[i].p_N).normalized();
}

double Guidance::waypoint_course(int i) const {
  const double given = params_.waypoints[i].course;
  if (!std::isnan(given)) {
    return given;
  }
  Vec3 d = Vec3::Zero();
  if (i > 0) {
    d += leg_qh(i - 1);
  }
  if (i < legs_) {
    d += leg_qh(i);
  }
  if (d.norm() < 1e-9) {  // a reversal: the leg out's course
    d = leg_qh(i);
  }
  return std::atan2(d.y(), d.x());
}

void Guidance::set_line(const Vec3& r_N, const Vec3& q_N) {
  segment_.orbit = false;
  segment_.line = make_straight_line(r_N, q_N);
}

void Guidance::set_orbit(const Vec3& c_N, double rho, int lambda) {
  segment_.orbit = true;
  segment_.c_N = c_N;
  segment_.rho = rho;
  segment_.lambda = lambda;
}

void Guidance::enter_leg(int i) {
  leg_ = i;
  phase_ = 0;
  const auto& w = params_.waypoints;
  if (leg_ >= legs_) {
    leg_ = legs_;
    set_orbit(w[legs_].p_N, params_.loiter.radius, params_.loiter.direction);
    return;
  }
  if (params_.transition == Transition::dubins) {
    dubins_ = calc_dubins_path(w[i].p_N, waypoint_course(i), w[i + 1].p_N, waypoint_course(i + 1), turn_radius_);
    // Dubins legs hold the end waypoint's height: the circles' and the line's down is its down.
    dubins_.c_s.z() = w[i + 1].p_N.z();
    dubins_.z1.z() = w[i + 1].p_N.z();
    set_orbit(dubins_.c_s, turn_radius_, dubins_.lambda_s);
    return;
  }
  set_line(w[i].p_N, leg_q(i));
  set_leg_switching();
}

void Guidance::set_leg_switching() {
  // What manage() checks on this leg, from the waypoints alone: computed once per leg.
  LegSwitching& sw = switching_;
  const auto& w = params_.waypoints;
  const bool last = leg_ == legs_ - 1;
  const Vec3& w_end = w[leg_ + 1].p_N;
  sw.q = leg_qh(leg_);
  sw.at_waypoint = true;
  sw.n = sw.q;
  switch (params_.transition) {
    case Transition::straight: {
      Vec3 n = last ? sw.q : Vec3(sw.q + leg_qh(leg_ + 1));
      if (n.norm() < 1e-9) {
        n = sw.q;
      }
      sw.n = n;
      return;
    }
    case Transition::fillet: {
      if (last) {
        return;
      }
      const Vec3 q = sw.q;
      const Vec3 q_next = leg_qh(leg_ + 1);
      const double cos_turn = q.dot(q_next);
      if (cos_turn > 1.0 - 1e-9) {  // straight on: no arc, switch at the waypoint
        return;
      }
      sw.at_waypoint = false;
      sw.q_next = q_next;
      const double varrho = std::acos(std::fmax(-1.0, std::fmin(1.0, -cos_turn)));
      const double R = turn_radius_;
      sw.z1 = w_end - (R / std::tan(0.5 * varrho)) * q;
      const Vec3 n = (q - q_next).normalized();
      sw.lambda = q.x() * q_next.y() - q.y() * q_next.x() >= 0.0 ? 1 : -1;
      sw.c_N = w_end - (R / std::sin(0.5 * varrho)) * n;
      sw.z2 = w_end + (R / std::tan(0.5 * varrho)) * q_next;
      return;
    }
    case Transition::dubins:
      return;
  }
}

void Guidance::manage(const Vec3& p_N) {
  if (leg_ >= legs_) {
    return;  // loitering
  }
  const Vec3& w_end = params_.waypoints[leg_ + 1].p_N;
  const LegSwitching& sw = switching_;
  switch (params_.transition) {
    case Transition::straight:
      if (in_half_plane(p_N, w_end, sw.n)) {
        enter_leg(leg_ + 1);
      }
      return;
    case Transition::fillet: {
      if (sw.at_waypoint) {  // the last leg, or straight on
        if (in_half_plane(p_N, w_end, sw.q)) {
          enter_leg(leg_ + 1);
        }
        return;
      }
      if (phase_ == 0) {
        if (in_half_plane(p_N, sw.z1, sw.q)) {
          phase_ = 1;
          set_orbit(sw.c_N, turn_radius_, sw.lambda);
        }
        return;
      }
      if (in_half_plane(p_N, sw.z2, sw.q_next)) {
        enter_leg(leg_ + 1);
      }
      return;
    }
    case Transition::dubins: {
      const DubinsPath& d = dubins_;
      switch (phase_) {
        case 0:
          // An arc shorter than pi starts behind the line's half-plane; past it already: skip the arc.
          if (d.arc_start < kPi && in_half_plane(p_N, d.z1, d.q1)) {
            phase_ = 2;
            set_line(d.z1, d.q1);
          } else if (in_half_plane(p_N, d.z1, -d.q1)) {
            phase_ = 1;
          }
          return;
        case 1:
          if (in_half_plane(p_N, d.z1, d.q1)) {
            phase_ = 2;
            set_line(d.z1, d.q1);
          }
          return;
        case 2:
          if (in_half_plane(p_N, d.z2, d.q1)) {
            if (d.arc_end < kPi && in_half_plane(p_N, d.z3, d.q3)) {
              enter_leg(leg_ + 1);
              return;
            }
            phase_ = 3;
            Vec3 c = d.c_e;
            c.z() = w_end.z();
            set_orbit(c, turn_radius_, d.lambda_e);
          }
          return;
        case 3:
          if (in_half_plane(p_N, d.z3, -d.q3)) {
            phase_ = 4;
          }
          return;
        default:
          if (in_half_plane(p_N, d.z3, d.q3)) {
            enter_leg(leg_ + 1);
          }
          return;
      }
    }
  }
}

void Guidance::reset(const GuidanceInput& in) {
  (void)in;
  last_ = GuidanceOutput{};
  if (!params_.commands) {
    enter_leg(0);
  }
}

void Guidance::update(const GuidanceInput& in, GuidanceOutput& out) {
  const double h = params_.origin_height - in.p_N.z();
  if (params_.commands) {
    const ScheduledCommands c = calc_scheduled_commands(*params_.commands, in.t);
    out.course = unwrap_toward(c.course, in.chi);
    out.height = c.height;
    out.airspeed = c.airspeed;
    out.roll_ff = 0.0;
    out.cross_track = 0.0;
    out.altitude_error = h - c.height;
    out.leg = 0;
    out.segment = kSchedule;
    last_ = out;
    return;
  }
  manage(in.p_N);
  FollowerCommand f;
  if (segment_.orbit) {
    const double speed = params_.wind_known ? in.groundspeed : in.airspeed;
    f = follow_orbit(segment_.c_N, segment_.rho, segment_.lambda, in.p_N, in.chi, speed, params_.gravity, params_.path);
  } else {
    f = follow_line(segment_.line, in.p_N, in.chi, params_.path);
  }
  out.course = f.course;
  out.height = params_.origin_height - f.down;
  out.airspeed = params_.leg_airspeed(leg_ >= legs_ ? legs_ - 1 : leg_);
  out.roll_ff = f.roll_ff;
  out.cross_track = f.cross_track;
  out.altitude_error = h - out.height;
  out.leg = leg_;
  out.segment = segment_.orbit ? kOrbit : kLine;
  last_ = out;
}

int Guidance::output_count() const { return 5; }

std::vector<std::string> Guidance::output_names() const {
  return {"cross_track_m", "altitude_error_m", "leg", "segment", "phase"};
}

void Guidance::calc_outputs(double* out) const {
  out[0] = last_.cross_track;
  out[1] = last_.altitude_error;
  out[2] = last_.leg;
  out[3] = last_.segment;
  out[4] = phase_;
}

}  // namespace uavdyn

#pragma once
/// @file
/// A flight model: a rigid vehicle with its force components, in an environment. Built once,
/// immutable; its derivative function is pure and allocation-free.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/dynamics/control_system.hpp"
#include "uavdyn/dynamics/controls.hpp"
#include "uavdyn/dynamics/environment.hpp"
#include "uavdyn/dynamics/flight_condition.hpp"
#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/dynamics/rigid_body.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/forces/force_component.hpp"
#include "uavdyn/frames/ned.hpp"

namespace uavdyn {

/// Which parts of the FlightCondition to compute: the derivative needs fewer than the logs.
enum class FlightConditionDetail {
  /// only what the rigid-body equations need: t, v_B, w_IB_B, R_XB, the gravity, and on the flat
  /// Earth geo, p_NoBo_N, R_NB, w_NB_B; the rest (the ellipsoidal Earth's geo and R_NB, the
  /// deflections, the air and everything after it) stays at its default. calc_derivative uses it
  /// for a model with no force component, turbulence or gust, which reads nothing else.
  rigid_body,
  dynamics,  ///< what the force models and the equations need
  full,      ///< also p_NoBo_N, v_NB_N, w_NB_B and local_gravity for the logs
};

/// The turbulence input of one fixed integration step: the white noise, drawn once per step, and
/// the shaping filters' coefficients (TurbulenceModel::Coefficients), which the step's first
/// derivative evaluation sets from its mean airspeed and height and the step's later evaluations
/// reuse. RK4's first evaluation is at the start of the step, so the coefficients are those of the
/// step's start, held over the step with the noise as a discrete-time turbulence model holds them
/// over a frame (docs/models.md, "Turbulence in the equations of motion"). Call start_step before
/// each step.
struct TurbulenceHold {
  std::array<double, 6> noise{};               ///< unit-intensity white noise held over the step
  TurbulenceModel::Coefficients coefficients;  ///< valid when `set`
  bool set = false;                            ///< false: the next evaluation sets the coefficients

  void start_step(const std::array<double, 6>& step_noise) {
    noise = step_noise;
    set = false;
  }
};

/// What a fixed-step integration keeps from one derivative evaluation to the next: the turbulence
/// input held over each step, and the flight condition that every evaluation writes in place, so
/// that none constructs and default-initializes a new one (those stores were about 5 % of an
/// Aerosonde RK4 step). Every evaluation writes every field of it, so that it may be reused for another
/// model or after any earlier use. One per integration (not shared between threads).
class DerivativeWorkspace {
 public:
  TurbulenceHold turbulence;  ///< call turbulence.start_step before each step (with turbulence)

  /// The flight condition of the last evaluation (at its stage's t and x, not the step's end), at
  /// the model's derivative detail (FlightConditionDetail::rigid_body or dynamics; the fields that
  /// the detail leaves out are at their defaults).
  const FlightCondition& flight_condition() const { return fc_; }

 private:
  friend class Model;
  FlightCondition fc_;
};

class Model {
 public:
  /// Takes ownership of the components. The extra states follow the 13 rigid-body states: first
  /// the control system's actuators, then each component's, in order. Validates the environment
  /// (throws ConfigError).
  Model(const RigidBody& body, const Environment& env, std::vector<std::unique_ptr<ForceComponent>> components,
        const ControlSystem& controls = ControlSystem{});

  /// Number of states: 13 plus the actuators' and the components' extra states.
  int state_count() const { return state_count_; }
  /// Names of all states in vector order, with units.
  std::vector<std::string> state_names() const;

  const RigidBody& body() const { return body_; }
  const Environment& environment() const { return env_; }
  const LocalNed& local_ned() const { return ned_; }
  const std::vector<std::unique_ptr<ForceComponent>>& components() const { return components_; }
  const ControlSystem& control_system() const { return controls_; }

  /// Derived quantities at (t, x) with commands u: position, attitude, atmosphere, wind triangle,
  /// gravity, effective deflections.
  FlightCondition calc_flight_condition(double t, const StateVector& x, const Controls& u,
                                        FlightConditionDetail detail = FlightConditionDetail::full) const;
  /// The same with zero commands (for models whose force components ignore the controls).
  FlightCondition calc_flight_condition(double t, const StateVector& x,
                                        FlightConditionDetail detail = FlightConditionDetail::full) const {
    return calc_flight_condition(t, x, Controls{}, detail);
  }

  /// Sum of the components' wrenches about Bo in B (gravity excluded). When `per_component` is
  /// given, it receives each component's share (size components().size()).
  Wrench calc_total_wrench(const FlightCondition& fc, const Controls& u, const StateVector& x,
                           Wrench* per_component = nullptr) const;

  /// dx/dt at (t, x) with controls u and the turbulence's white-noise samples (unit intensity,
  /// held over the step; ignored without turbulence): rigid-body equations plus the extra states.
  /// Pure, allocation-free, no string look-up, no I/O.
  void calc_derivative(double t, const StateVector& x, const Controls& u, const std::array<double, 6>& noise,
                       StateVector& xdot) const;
  /// The same without turbulence noise (the filters then decay).
  void calc_derivative(double t, const StateVector& x, const Controls& u, StateVector& xdot) const {
    calc_derivative(t, x, u, std::array<double, 6>{}, xdot);
  }
  /// The same in a fixed-step simulation: the noise and the filters' coefficients of
  /// ws.turbulence, set by the step's first evaluation when not yet set (TurbulenceHold), and the
  /// flight condition written in ws. Without turbulence it equals the noise form.
  void calc_derivative(double t, const StateVector& x, const Controls& u, DerivativeWorkspace& ws,
                       StateVector& xdot) const;

  /// True when the environment has continuous turbulence (the simulator then draws noise).
  bool has_turbulence() const { return env_.turbulence.has_value(); }
  /// Index of the first turbulence filter state (valid when has_turbulence()).
  int turbulence_offset() const { return turbulence_offset_; }
  /// Index of the first discrete-gust penetration state (gust i at gust_offset() + i; valid when
  /// environment().gusts is not empty).
  int gust_offset() const { return gust_offset_; }

  /// State vector from an initial condition; the actuators start settled at the commands u, the
  /// components' extra states at their steady values (settle_extra_states), the turbulence
  /// filters at 0.
  StateVector make_state(const InitialCondition& ic, const Controls& u = Controls{}) const;
  /// Sets the actuator states of x to the limited commands u and each component's extra states
  /// to their steady values at (t, x, u) (ForceComponent::init_states); leaves the rest of x.
  void settle_extra_states(double t, const Controls& u, StateVector& x) const;

 private:
  RigidBody body_;
  Environment env_;
  std::vector<std::unique_ptr<ForceComponent>> components_;
  ControlSystem controls_;
  LocalNed ned_;
  int state_count_ = StateIndex::kRigidBodyCount;
  int turbulence_offset_ = -1;
  int gust_offset_ = -1;
  /// calc_flight_condition into fc, writing every field (fc may hold an earlier evaluation's
  /// values). With xdot and hold (the derivative evaluation) it also writes the actuator and
  /// turbulence-filter rates, which share the mixed commands and the filter outputs with the
  /// deflections and the gust; both null for the flight condition alone.
  void fill_flight_condition(double t, const StateVector& x, const Controls& u, FlightConditionDetail detail,
                             FlightCondition& fc, StateVector* xdot, TurbulenceHold* hold) const;

  // Flat-Earth mapping of north/east to latitude/longitude at No (docs/models.md), and its inverse.
  double north_per_lat_ = 1.0;
  double east_per_lon_ = 1.0;
  double lat_per_north_ = 1.0;
  double lon_per_east_ = 1.0;  // 0 at a pole (east_per_lon_ = 0), where the longitude stays o.lon
  // What calc_derivative asks of calc_flight_condition: rigid_body when nothing reads the air.
  FlightConditionDetail derivative_detail_ = FlightConditionDetail::dynamics;
};

}  // namespace uavdyn

#pragma once
/// @file
/// A flight model: a rigid vehicle with its force components and state blocks, in an environment.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "uavdyn/dynamics/control_system.hpp"
#include "uavdyn/dynamics/environment.hpp"
#include "uavdyn/dynamics/gust_block.hpp"
#include "uavdyn/dynamics/initial_condition.hpp"
#include "uavdyn/dynamics/rigid_body.hpp"
#include "uavdyn/dynamics/state.hpp"
#include "uavdyn/dynamics/turbulence_block.hpp"
#include "uavdyn/env/atmosphere_expansion.hpp"
#include "uavdyn/forces/force_component.hpp"
#include "uavdyn/frames/geodetic_expansion.hpp"
#include "uavdyn/frames/ned.hpp"
#include "uavdyn/vocabulary/controls.hpp"
#include "uavdyn/vocabulary/flight_condition.hpp"
#include "uavdyn/vocabulary/state_block.hpp"
#include "uavdyn/vocabulary/step_inputs.hpp"

namespace uavdyn {

/// Which parts of the FlightCondition to compute: the derivative needs fewer than the logs.
enum class FlightConditionDetail {
  /// only what the rigid-body equations need: t, v_B, w_IB_B, R_XB, the gravity, and on the flat
  /// Earth geo, p_NoBo_N, R_NB, w_NB_B; the rest (the ellipsoidal Earth's geo and R_NB, the
  /// deflections, the air and everything after it) stays at its default. calc_derivative uses it
  /// for a model with no force component, turbulence or gust, which reads nothing else.
  rigid_body,
  /// what the stepping core reads between steps (the turbulence's coefficients, the stop rules):
  /// the fields of `dynamics` up to the mean airspeed; the deflections, the gust, v_AB_B, w_AB_B,
  /// the air data, qbar and mach stay at their defaults.
  stepping,
  dynamics,  ///< what the force models and the equations need
  full,      ///< also p_NoBo_N, v_NB_N, w_NB_B and local_gravity for the logs
};

/// Scratch of the derivative evaluation, made by the model (Model::make_data): the flight
/// condition that each evaluation writes in place, so that none constructs and default-initializes
/// a new one, and the step's expansion (Model::expand_about). Every evaluation writes every field,
/// so nothing needs resetting between steps, and one may serve any model until expand_about binds
/// it to one. One per integration (not shared between threads).
class DerivativeData {
 public:
  /// The flight condition of the last evaluation (at its stage's t and x, not the step's end), at
  /// the model's derivative detail (FlightConditionDetail::rigid_body or dynamics; the fields that
  /// the detail leaves out are at their defaults).
  const FlightCondition& flight_condition() const { return fc_; }
  /// Ends Model::expand_about's expansion: the next evaluations are exact again.
  void clear_expansion() {
    expanded_ = false;
    geodetic_.clear();
    atmosphere_.clear();
  }

 private:
  friend class Model;
  DerivativeData() = default;
  FlightCondition fc_;
  bool expanded_ = false;  // expand_about's position: p_
  Vec3 p_ = Vec3::Zero();
  GeodeticExpansion geodetic_;
  AtmosphereExpansion atmosphere_;
};

/// A flight model: a rigid vehicle with its force components and state blocks, in an environment.
///
/// What it models: the Newton-Euler equations of a rigid body in body axes over the flat Earth
/// (state frame N) or the rotating WGS-84 Earth (state frame E), with quaternion attitude
/// (docs/models.md, "Equations of motion"), driven by the sum of its force components' wrenches
/// about Bo in B plus gravity. Inputs: the time t (s), the state x, the control commands u and the
/// step's held inputs (StepInputs: turbulence noise and coefficients). Output: dx/dt.
///
/// State layout: the 13 rigid-body states (dynamics/state.hpp), then the state blocks in order:
/// the actuators (ControlSystem), the turbulence filters (TurbulenceBlock), the discrete gusts
/// (GustBlock), each force component's own states, then the extra blocks given to the
/// constructor. The layout is fixed when the model is built; blocks() lists it, and names, trim
/// conditions, initial values and log columns follow from the blocks (vocabulary/state_block.hpp).
///
/// Built once, immutable, movable; calc_derivative is pure (its only scratch is the caller's
/// DerivativeData) and does not allocate, look up strings or do I/O.
class Model {
 public:
  /// Takes ownership of the components and the extra blocks and lays out their states (see the
  /// class doc). Validates the environment, and throws ConfigError when the states exceed
  /// kMaxStates.
  Model(const RigidBody& body, const Environment& env, std::vector<std::unique_ptr<ForceComponent>> components,
        const ControlSystem& controls = ControlSystem{}, std::vector<std::unique_ptr<StateBlock>> extra_blocks = {});

  /// Number of states: 13 plus the blocks' states.
  int state_count() const { return state_count_; }
  /// Names of all states in vector order, with units.
  std::vector<std::string> state_names() const;

  const RigidBody& body() const { return body_; }
  const Environment& environment() const { return env_; }
  const LocalNed& local_ned() const { return ned_; }
  const std::vector<std::unique_ptr<ForceComponent>>& components() const { return components_; }
  const ControlSystem& control_system() const { return *controls_; }
  /// Every state block in layout order, including those without states (components with log
  /// outputs only); each block's states start at its state_offset().
  const std::vector<const StateBlock*>& blocks() const { return blocks_; }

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

  /// Scratch for calc_derivative.
  DerivativeData make_data() const { return DerivativeData{}; }

  /// dx/dt at (t, x) with the controls u and the step's held inputs `in`: the rigid-body equations
  /// plus every block's rates. `in` = StepInputs{} is the derivative without turbulence noise, with
  /// the filters' coefficients of this evaluation (trim, linearization). Pure, allocation-free, no
  /// string look-up, no I/O.
  /// @param data scratch from make_data(), which then holds the evaluation's flight condition; a
  ///        repeated caller (an integrator) passes one to spare the construction of a flight
  ///        condition per evaluation; null: scratch on the stack.
  void calc_derivative(double t, const StateVector& x, const Controls& u, const StepInputs& in, StateVector& xdot,
                       DerivativeData* data = nullptr) const;

  /// Keeps the flight condition of the next calc_derivative calls with `data` expanded about a
  /// point near x's position (docs/models.md, "The step's expansion of the geodetic position and
  /// the atmosphere"): the point of the last call while x's position is within kReexpandDistance of
  /// it, otherwise x's position itself. A stage within 16 m of that point takes its geodetic
  /// position (over the ellipsoidal Earth) and its US 1976 atmosphere from their series about it,
  /// to the rounding of the exact conversions (GeodeticExpansion, AtmosphereExpansion); farther
  /// stages, and points where a series is not used, are exact; at the point itself the
  /// evaluation is exact, bit for bit. Until DerivativeData::clear_expansion, `data` serves this
  /// model only. The stepping core calls it at its reset (after clear_expansion, so that a run's
  /// steps are the same whatever ran before it) and at the end of each step; the flight condition
  /// it keeps at the end of a step (for the controllers, the logs and the stop rules) is exact.
  void expand_about(const StateVector& x, DerivativeData& data) const;
  /// How far x's position may move from the expansion's point before expand_about moves the point
  /// (m): half the series' 16 m, so that the stages of an RK4 step that moves up to 8 m stay in it.
  static constexpr double kReexpandDistance = 0.5 * GeodeticExpansion::kRadius;

  /// Sets `in` to the inputs that a fixed step with the turbulence noise `noise` holds, starting at
  /// the flight condition fc (at least FlightConditionDetail::dynamics): the noise and the filters'
  /// coefficients of fc's mean airspeed and height above ground (docs/models.md, "Turbulence in
  /// the equations of motion"). Without turbulence, the noise alone (ignored). Written in place:
  /// the stepping core calls it once per step.
  void calc_step_inputs(const FlightCondition& fc, const std::array<double, 6>& noise, StepInputs& in) const;

  /// True when the environment has continuous turbulence (the simulator then draws noise).
  bool has_turbulence() const { return turbulence_ != nullptr; }
  /// Index of the first turbulence filter state (valid when has_turbulence()).
  int turbulence_offset() const { return turbulence_ ? turbulence_->state_offset() : -1; }
  /// Index of the first discrete-gust penetration state (gust i at gust_offset() + i; valid when
  /// environment().gusts is not empty).
  int gust_offset() const { return gusts_ ? gusts_->state_offset() : -1; }

  /// State vector from an initial condition; the blocks' states start settled at the commands u
  /// (settle_extra_states): the actuators at the limited commands, rotor speeds at their balance,
  /// the turbulence filters at 0.
  StateVector make_state(const InitialCondition& ic, const Controls& u = Controls{}) const;
  /// Sets the actuator states of x to the limited commands u, then every block's states to their
  /// steady values at (t, x, u) (StateBlock::settle_states); leaves the rest of x.
  void settle_extra_states(double t, const Controls& u, StateVector& x) const;

 private:
  RigidBody body_;
  Environment env_;
  // The blocks are on the heap so that blocks_ stays valid when the Model moves.
  std::unique_ptr<ControlSystem> controls_;
  std::unique_ptr<TurbulenceBlock> turbulence_;  // null without turbulence
  std::unique_ptr<GustBlock> gusts_;             // null without discrete gusts
  std::vector<std::unique_ptr<ForceComponent>> components_;
  std::vector<std::unique_ptr<StateBlock>> extra_blocks_;
  std::vector<const StateBlock*> blocks_;  // all, in layout order
  // Those with states whose rates follow the forces, in layout order (all but the actuators and
  // the turbulence, which fill_flight_condition evaluates with their rates).
  std::vector<const StateBlock*> rate_blocks_;
  LocalNed ned_;
  int state_count_ = StateIndex::kRigidBodyCount;
  /// calc_flight_condition into fc, writing every field (fc may hold an earlier evaluation's
  /// values). With `in` and `xdot` (the derivative), it also writes the rates of the blocks that
  /// the flight condition reads, the actuators and the turbulence filters, which share the mixed
  /// commands and the filter outputs with the deflections and the gust; both null for the flight
  /// condition alone.
  /// With `expansion`, the geodetic position and the atmosphere come from its series where they
  /// apply (expand_about).
  void fill_flight_condition(double t, const StateVector& x, const Controls& u, FlightConditionDetail detail,
                             FlightCondition& fc, const StepInputs* in, StateVector* xdot,
                             const DerivativeData* expansion = nullptr) const;

  // Flat-Earth mapping of north/east to latitude/longitude at No (docs/models.md), and its inverse.
  double north_per_lat_ = 1.0;
  double east_per_lon_ = 1.0;
  double lat_per_north_ = 1.0;
  double lon_per_east_ = 1.0;  // 0 at a pole (east_per_lon_ = 0), where the longitude stays o.lon
  // What calc_derivative asks of calc_flight_condition: rigid_body when nothing reads the air.
  FlightConditionDetail derivative_detail_ = FlightConditionDetail::dynamics;
};

}  // namespace uavdyn

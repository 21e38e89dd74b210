#pragma once
/// @file
/// ComponentConfig: one force component of a vehicle as read from its file, before it is built.
///
/// It is plain data: the section of the vehicle file it came from (`aerodynamics` or
/// `propulsion`), the model key of that section (`beard_mclain`, `motor_propeller`, ...), and the
/// validated parameters of that model (BeardMcLainAeroParams, MotorPropellerParams, ...), held
/// behind a type-erased holder together with the factory of the model's component. The kinds, with
/// their section, key, reader and factory, are registered in one table (src/io/component_kinds.cpp;
/// the keys are listed by uavdyn/io/component_kinds.hpp); the assembly layer
/// (uavdyn/assembly/build_model.hpp) calls build() to make the Model's components, so that it
/// never names a component kind.
///
/// A ComponentConfig is a value: copies are deep (a copy's parameters may be changed without
/// touching the original).

#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "uavdyn/core/error.hpp"
#include "uavdyn/vocabulary/reference_geometry.hpp"
#include "uavdyn/forces/force_component.hpp"

namespace uavdyn {

/// The factory of a component kind: C(params, geometry) for a model that takes the reference
/// geometry (the aerodynamic models), C(params) otherwise (the propulsion units). The component's
/// constructor validates its parameters (ConfigError) as before.
template <class C, class P>
std::unique_ptr<ForceComponent> make_component(const P& params, const ReferenceGeometry& geometry) {
  if constexpr (std::is_constructible_v<C, const P&, const ReferenceGeometry&>) {
    return std::make_unique<C>(params, geometry);
  } else {
    static_assert(std::is_constructible_v<C, const P&>, "a component is made from (params, geometry) or (params)");
    (void)geometry;
    return std::make_unique<C>(params);
  }
}

/// One force component as read from a vehicle file: section, model key, parameters and the factory
/// of its kind. A default-constructed ComponentConfig is empty (no model): building it, validating
/// it or asking for its parameters throws ConfigError.
class ComponentConfig {
 public:
  /// Makes a component from the parameters, e.g. make_component<BeardMcLainAero, BeardMcLainAeroParams>.
  template <class P>
  using Factory = std::unique_ptr<ForceComponent> (*)(const P&, const ReferenceGeometry&);

  ComponentConfig() = default;

  /// A component of model `model` of section `section` ("aerodynamics", "propulsion") with these
  /// parameters, built by `factory`. The registry (src/io/component_kinds.cpp) makes these from
  /// the file; a hand-made vehicle may make one directly.
  template <class P>
  ComponentConfig(std::string section, std::string model, P params, Factory<P> factory)
      : section_(std::move(section)),
        model_(std::move(model)),
        holder_(std::make_unique<Holder<P>>(std::move(params), factory)) {}

  ComponentConfig(const ComponentConfig& other)
      : section_(other.section_), model_(other.model_), holder_(other.holder_ ? other.holder_->clone() : nullptr) {}
  ComponentConfig& operator=(const ComponentConfig& other) {
    if (this != &other) {
      ComponentConfig copy(other);
      *this = std::move(copy);
    }
    return *this;
  }
  ComponentConfig(ComponentConfig&&) noexcept = default;
  ComponentConfig& operator=(ComponentConfig&&) noexcept = default;
  ~ComponentConfig() = default;

  /// True when no model is held (a default-constructed ComponentConfig).
  bool empty() const { return holder_ == nullptr; }
  /// The section of the vehicle file: "aerodynamics" or "propulsion" ("" when empty).
  const std::string& section() const { return section_; }
  /// The model key within the section, as in the file's `model:` ("" when empty).
  const std::string& model() const { return model_; }
  /// The component's name where its parameters have one (a propulsion unit's `name`), else "".
  std::string name() const { return holder_ ? holder_->name() : std::string(); }

  /// Whether the parameters are of type P.
  template <class P>
  bool holds() const {
    return holder_ != nullptr && holder_->type() == typeid(P);
  }
  /// The parameters, as their type P. Throws ConfigError (a std::logic_error) naming the section,
  /// the model, the type held and the type asked for when they are not of type P.
  template <class P>
  const P& params() const {
    return checked<P>().params;
  }
  /// The parameters, to change them (a hand-made variation of a loaded vehicle); as the const one.
  template <class P>
  P& params() {
    return checked<P>().params;
  }

  /// The parameters' validate(prefix): ConfigError "<prefix>.<key> = <value>: <rule>".
  void validate(const std::string& prefix) const { require().validate(prefix); }
  /// The component of these parameters (its constructor validates them).
  /// @param geometry the vehicle's reference geometry (m^2, m), for the aerodynamic models
  std::unique_ptr<ForceComponent> build(const ReferenceGeometry& geometry) const { return require().build(geometry); }

 private:
  struct Base {
    Base() = default;
    Base(const Base&) = default;
    Base& operator=(const Base&) = default;
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> clone() const = 0;
    virtual const std::type_info& type() const = 0;
    virtual std::string name() const = 0;
    virtual void validate(const std::string& prefix) const = 0;
    virtual std::unique_ptr<ForceComponent> build(const ReferenceGeometry& geometry) const = 0;
  };

  template <class P>
  struct Holder final : Base {
    Holder(P p, Factory<P> f) : params(std::move(p)), factory(f) {}
    std::unique_ptr<Base> clone() const override { return std::make_unique<Holder>(*this); }
    const std::type_info& type() const override { return typeid(P); }
    std::string name() const override {
      if constexpr (requires(const P& p) { std::string(p.name); }) {
        return params.name;
      } else {
        return std::string();
      }
    }
    void validate(const std::string& prefix) const override { params.validate(prefix); }
    std::unique_ptr<ForceComponent> build(const ReferenceGeometry& geometry) const override {
      return factory(params, geometry);
    }
    P params;
    Factory<P> factory;
  };

  template <class P>
  Holder<P>& checked() const {
    if (!holds<P>()) {
      throw ConfigError(wrong_type_message(typeid(P)));
    }
    return static_cast<Holder<P>&>(*holder_);
  }
  const Base& require() const {
    if (!holder_) {
      throw ConfigError(wrong_type_message(typeid(void)));
    }
    return *holder_;
  }
  /// "ComponentConfig: the <section> model '<model>' holds <held type>, not <asked type>"; when
  /// empty, "ComponentConfig: empty (no model)" and the type asked for, if any (void: none).
  std::string wrong_type_message(const std::type_info& asked) const;

  std::string section_;
  std::string model_;
  std::unique_ptr<Base> holder_;
};

}  // namespace uavdyn

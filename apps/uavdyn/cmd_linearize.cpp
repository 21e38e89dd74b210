// uavdyn linearize AIRFRAME (trim options): the linear models and the modes at a trim.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "trim_options.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/modes.hpp"
#include "uavdyn/analysis/transfer_functions.hpp"

namespace uavdyn::cli {

namespace {

nlohmann::ordered_json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(M.cols()));
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      row[static_cast<std::size_t>(j)] = M(i, j);
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json linear_json(const LinearModel& m) {
  nlohmann::ordered_json j;
  j["state_names"] = m.state_names;
  j["input_names"] = m.input_names;
  j["A"] = matrix_json(m.A);
  j["B"] = matrix_json(m.B);
  return j;
}

/// JSON has no infinity: a neutral mode's time constant is null.
nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json mode_json(const Mode& m) {
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["eigenvalue_re"] = m.eigenvalue.real();
  j["eigenvalue_im"] = m.eigenvalue.imag();
  j["wn_radps"] = m.wn;
  j["zeta"] = number_or_null(m.zeta);
  j["time_constant_s"] = number_or_null(m.time_constant);
  j["time_to_half_or_double_s"] = number_or_null(m.time_to_half_or_double);
  j["stable"] = m.stable;
  return j;
}

nlohmann::ordered_json tf_json(const TransferFunctionCoefficients& c) {
  return {{"a_phi1", c.a_phi1},     {"a_phi2", c.a_phi2},     {"a_beta1", c.a_beta1}, {"a_beta2", c.a_beta2},
          {"a_theta1", c.a_theta1}, {"a_theta2", c.a_theta2}, {"a_theta3", c.a_theta3}, {"a_V1", c.a_V1},
          {"a_V2", c.a_V2},         {"a_V3", c.a_V3}};
}

void print_matrix(std::FILE* out, const char* title, const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                  const std::vector<std::string>& cols) {
  std::fprintf(out, "%s\n%-16s", title, "");
  for (const std::string& c : cols) {
    std::fprintf(out, " %13.13s", c.c_str());
  }
  std::fprintf(out, "\n");
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    std::fprintf(out, "%-16.16s", rows[static_cast<std::size_t>(i)].c_str());
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      std::fprintf(out, " % 13.6g", M(i, j));
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "\n");
}

void print_linear(std::FILE* out, const char* title, const LinearModel& m) {
  std::fprintf(out, "== %s ==\n", title);
  print_matrix(out, "A", m.A, m.state_names, m.state_names);
  print_matrix(out, "B", m.B, m.state_names, m.input_names);
}

void print_modes(std::FILE* out, const std::vector<Mode>& modes) {
  std::fprintf(out, "== modes ==\n%-16s %12s %12s %10s %9s %12s %14s\n", "mode", "re (1/s)", "im (rad/s)", "wn (rad/s)",
               "zeta", "tau (s)", "t_half/dbl (s)");
  for (const Mode& m : modes) {
    std::fprintf(out, "%-16s %12.5g %12.5g %10.5g %9.4g %12.5g %14.5g%s\n", m.name.c_str(), m.eigenvalue.real(),
                 m.eigenvalue.imag(), m.wn, m.zeta, m.time_constant, m.time_to_half_or_double,
                 m.stable ? "" : "  (unstable: time to double)");
  }
}

}  // namespace

void register_linearize_command(CLI::App& app) {
  auto* sub = app.add_subcommand("linearize", "trim an airframe, then print its linear models and modes");
  auto options = std::make_shared<TrimCliOptions>();
  add_trim_options(sub, *options);
  set_action(sub, [options]() {
    const Model model = build_trim_model(*options);
    const TrimSpec spec = make_trim_spec(*options);
    const TrimResult r = trim(model, spec);
    if (!r.converged) {
      if (options->json) {
        nlohmann::ordered_json j;
        j["trim"] = trim_json(r, spec);
        std::printf("%s\n", j.dump(2).c_str());
      }
      std::fprintf(stderr, "error: the trim did not converge, nothing to linearize about: %s\n", r.message.c_str());
      return 1;
    }
    const LinearModel full = linearize(model, r.state, r.controls);
    LinearizeOptions euler_options;
    euler_options.form = AttitudeForm::euler;
    const LinearModel euler = linearize(model, r.state, r.controls, euler_options);
    const LinearModel lon = longitudinal(euler);
    const LinearModel lat = lateral(euler);
    std::vector<Mode> modes = calc_longitudinal_modes(lon);
    for (Mode& m : calc_lateral_modes(lat)) {
      modes.push_back(std::move(m));
    }
    const TransferFunctionCoefficients tf = calc_transfer_function_coefficients(model, r);
    if (options->json) {
      nlohmann::ordered_json j;
      j["trim"] = trim_json(r, spec);
      j["full"] = linear_json(full);
      j["full_euler"] = linear_json(euler);
      j["longitudinal"] = linear_json(lon);
      j["lateral"] = linear_json(lat);
      nlohmann::ordered_json mj = nlohmann::ordered_json::array();
      for (const Mode& m : modes) {
        mj.push_back(mode_json(m));
      }
      j["modes"] = mj;
      j["transfer_functions"] = tf_json(tf);
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("trim: %s\n\n", r.message.c_str());
    print_linear(stdout, "longitudinal (Euler form, extra states residualized)", lon);
    print_linear(stdout, "lateral-directional", lat);
    print_linear(stdout, "full model (quaternion form)", full);
    print_modes(stdout, modes);
    std::printf("\n== transfer-function coefficients (Beard & McLain ch. 5) ==\n");
    const nlohmann::ordered_json coefficients = tf_json(tf);
    for (const auto& [name, value] : coefficients.items()) {
      std::printf("  %-9s % .8g\n", name.c_str(), value.get<double>());
    }
    return 0;
  });
}

}  // namespace uavdyn::cli

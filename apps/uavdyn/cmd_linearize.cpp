// uavdyn linearize AIRFRAME (trim options): the linear models and the modes at a trim.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "record_json.hpp"
#include "trim_options.hpp"
#include "uavdyn/analysis/linearize.hpp"
#include "uavdyn/analysis/modes.hpp"
#include "uavdyn/analysis/records.hpp"
#include "uavdyn/analysis/transfer_functions.hpp"

namespace uavdyn::cli {

namespace {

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
        std::printf("%s\n", to_json(Record().add("trim", to_record(r, spec))).dump(2).c_str());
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
      const LinearAnalysisParts parts{r, spec, full, euler, lon, lat, modes, tf};
      std::printf("%s\n", to_json(to_record(parts)).dump(2).c_str());
      return 0;
    }
    std::printf("trim: %s\n\n", r.message.c_str());
    print_linear(stdout, "longitudinal (Euler form, extra states residualized)", lon);
    print_linear(stdout, "lateral-directional", lat);
    print_linear(stdout, "full model (quaternion form)", full);
    print_modes(stdout, modes);
    std::printf("\n== transfer-function coefficients (Beard & McLain ch. 5) ==\n");
    const Record coefficients = to_record(tf);  // kept: fields() refers into it
    for (const auto& [name, value] : coefficients.fields()) {
      std::printf("  %-9s % .8g\n", name.c_str(), value.get<double>());
    }
    return 0;
  });
}

}  // namespace uavdyn::cli

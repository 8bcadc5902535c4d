// rotorstudio-cli evaluate: one full aeroelastic evaluation (trim, response, hub loads) of a
// rotor and design, as docs/interfaces.md describes.
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>

#include "commands.hpp"
#include "evaluation_json.hpp"
#include "rotor_options.hpp"
#include "rotorstudio/aeroelastic/airloads_csv.hpp"
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/number_list.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "rotorstudio/optim/objectives.hpp"

namespace rotorstudio::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct EvaluateOptions {
  RotorOptions rotor;
  std::string inflow, aerodynamics, trim, wake_geometry, airloads, controls;
  int max_trim_iterations = aeroelastic::EvaluationOptions{}.max_trim_iterations;
  int threads = 1;
  bool json = false;
  bool stability = false;
};

// The Floquet modes as a table, least stable first (docs/interfaces.md, "evaluate").
void printStability(const aeroelastic::BladeStability& s) {
  if (!s.failure.empty()) {
    std::printf("stability: not analysed (%s)\n", s.failure.c_str());
    return;
  }
  static constexpr std::array<const char*, 3> kVerdicts = {
      "stable", "neutral (a mode with no damping to speak of)", "UNSTABLE"};
  std::printf("stability (Floquet): %s, largest multiplier %.6f\n",
              kVerdicts.at(static_cast<std::size_t>(s.floquet.verdict())),
              s.floquet.largest_multiplier);
  std::printf("  %-8s %16s %18s %14s\n", "mode", "frequency (/rev)", "decay rate (Omega)",
              "damping ratio");
  for (const auto& m : s.floquet.modes) {
    std::printf("  %-8s %16.4f %18.5f %14.5f\n",
                structure::toString(s.kinds.at(static_cast<std::size_t>(m.dominant_mode))),
                m.frequency, m.decay_rate, m.damping_ratio);
  }
}

int runEvaluate(const EvaluateOptions& o) {
  model::RotorSpec rotor = o.rotor.load();
  choose("--inflow", o.inflow, model::kInflowNames, rotor.analysis.inflow);
  choose("--aerodynamics", o.aerodynamics, model::kAerodynamicsNames, rotor.analysis.aerodynamics);
  const bool file_flies_controls = rotor.flight.trim == model::TrimKind::None;
  choose("--trim", o.trim, {"propulsive", "wind_tunnel", "none"}, rotor.flight.trim);
  if (!o.controls.empty()) {
    if (rotor.flight.trim != model::TrimKind::None)
      throw InputError("--controls", "", "needs --trim none (or a rotor file with trim \"none\")");
    const std::vector<double> deg = model::parseNumberList(
        o.controls, "--controls", {"theta0_deg", "theta1c_deg", "theta1s_deg"});
    rotor.flight.controls = {deg[0] / kDeg, deg[1] / kDeg, deg[2] / kDeg};
  } else if (rotor.flight.trim == model::TrimKind::None && !file_flies_controls) {
    throw InputError("--trim", "", "none needs --controls theta0,theta1c,theta1s (deg)");
  }
  if (o.max_trim_iterations < 1)
    throw InputError("--max-trim-iterations", "", "must be at least 1");
  if (o.threads < 1 || o.threads > 256)
    throw InputError("--threads", "", "must be between 1 and 256");
  numerics::ThreadPool pool(static_cast<std::size_t>(o.threads));
  aeroelastic::EvaluationOptions settings;
  settings.max_trim_iterations = o.max_trim_iterations;
  settings.pool = o.threads > 1 ? &pool : nullptr;  // one thread: the library default, exactly
  settings.keep_airloads = !o.airloads.empty();
  settings.stability = o.stability;
  const aeroelastic::Evaluation e = aeroelastic::evaluateRotor(rotor, settings);
  // min-max is measured against the rotor's own baseline design with the same model (1 for the
  // baseline itself); a failed evaluation has no objective.
  std::optional<double> minmax;
  if (e.converged) {
    minmax = 1.0;
    if (!o.rotor.design.empty()) {
      model::RotorSpec baseline_rotor = o.rotor.loadBaseline();
      baseline_rotor.analysis = rotor.analysis;
      baseline_rotor.flight = rotor.flight;
      const auto baseline = aeroelastic::evaluateRotor(baseline_rotor, settings);
      if (!baseline.converged)
        throw std::runtime_error("the baseline design did not converge: " + baseline.failure);
      minmax = optim::minMaxObjective(e.vibratory.normalized, baseline.vibratory.normalized);
    }
  }
  const nlohmann::json out = toJson(e, minmax);
  if (!o.wake_geometry.empty()) {
    if (!e.wake.used)
      throw InputError("--wake-geometry", "", "needs --inflow free_wake (no wake was solved)");
    std::ofstream csv(o.wake_geometry);
    if (!csv)
      throw InputError(o.wake_geometry, "(file)", "cannot write the wake geometry");
    inflow::writeTipVortexCsv(csv, e.wake.geometry);
  }
  if (!o.airloads.empty() && e.converged) {
    std::ofstream csv(o.airloads);
    if (!csv)
      throw InputError(o.airloads, "(file)", "cannot write the sectional airloads");
    aeroelastic::writeAirloadsCsv(csv, e);
  }
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    const bool fixed = rotor.flight.trim == model::TrimKind::None;
    const std::string state =
        e.converged ? (fixed ? "converged at the fixed controls" : "trimmed")
                    : std::string(fixed ? "NOT converged" : "NOT trimmed") + " (" + e.failure + ")";
    std::printf("%s: %s in %d trim iterations, %.0f ms\n", rotor.name.c_str(), state.c_str(),
                e.trim_iterations, e.wall_ms);
    std::printf("trim: theta0 %.3f, theta1c %.3f, theta1s %.3f, shaft tilt %.3f, roll %.3f deg\n",
                e.trim.controls.theta0 * kDeg, e.trim.controls.theta1c * kDeg,
                e.trim.controls.theta1s * kDeg, e.trim.controls.shaft_tilt * kDeg,
                e.trim.controls.shaft_roll * kDeg);
    std::printf("%d/rev hub loads (normalised):", rotor.blades);
    for (std::size_t i = 0; i < 6; ++i) {
      std::printf(" %s %.4f", loads::kLoadNames[i], e.vibratory.normalized[i]);
    }
    std::printf("\n");
    if (minmax) {
      std::printf("objectives: euclidean %.4f, minmax %.4f\n",
                  out["objectives"]["euclidean"].get<double>(), *minmax);
    }
    if (e.stability)
      printStability(*e.stability);
  }
  return e.converged ? 0 : 1;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd =
      app.add_subcommand("evaluate", "Trimmed aeroelastic response and hub loads of one design");
  options->rotor.addTo(*cmd);
  cmd->add_option("--inflow", options->inflow, "uniform | linear | free_wake");
  cmd->add_option("--aerodynamics", options->aerodynamics, "quasi_steady | unsteady");
  cmd->add_option("--trim", options->trim,
                  "propulsive | wind_tunnel | none (the rotor file's flight.controls)");
  cmd->add_option("--controls", options->controls,
                  "With --trim none: theta0 (at the root), theta1c, theta1s in degrees");
  cmd->add_option("--max-trim-iterations", options->max_trim_iterations,
                  "Trim iteration cap (exit code 1 when the trim has not converged by then)");
  cmd->add_option("--threads", options->threads,
                  "Threads for the free wake's Biot-Savart sums (default 1; same results)");
  cmd->add_option("--wake-geometry", options->wake_geometry,
                  "With the free wake: write the converged tip-vortex geometry as CSV");
  cmd->add_option("--airloads", options->airloads,
                  "Write the sectional airloads (psi_deg,r,alpha_deg,mach,cl,cd,cm,lambda) as CSV "
                  "when the evaluation converges");
  cmd->add_flag("--stability", options->stability,
                "Analyse the stability of the trimmed periodic response (Floquet)");
  cmd->add_flag("--json", options->json, "Print one JSON document on stdout");
  cmd->callback([options, &runner] { runner.set([options] { return runEvaluate(*options); }); });
}

}  // namespace rotorstudio::cli

// rotorstudio-cli sensitivity: how each 4/rev hub load and the objectives change with each design
// variable at a design (study::designSensitivities), as docs/interfaces.md describes.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "rotor_options.hpp"
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/study/design_sensitivity.hpp"

namespace rotorstudio::cli {

namespace {

struct SensitivityOptions {
  RotorOptions rotor;
  std::string inflow, aerodynamics;
  double step = study::defaultRelativeStep();
  bool json = false;
};

// The elasticities below which the step-halving column does not look (their relative error is
// that of a difference of nearly equal loads).
constexpr double kNoiseFloor = 0.01;

// x / f df/dx: the percent change of f for a one-percent change of x (0 where f is 0).
double elasticity(double derivative, double x, double f) {
  return f != 0.0 ? derivative * x / f : 0.0;
}

nlohmann::json derivativeJson(const study::Derivative& d, double x, double f) {
  return {
      {"derivative", d.h}, {"derivative_half_step", d.half}, {"elasticity", elasticity(d.h, x, f)}};
}

int runSensitivity(const SensitivityOptions& o) {
  if (!(o.step > 0.0 && o.step < 0.5))
    throw InputError("--step", "", "must lie in (0, 0.5) (a fraction of each variable)");
  // The model is the rotor file's (its flight condition and analysis settings, --inflow and
  // --aerodynamics applied); the design is --design, or the file's own. The min-max objective is
  // measured against the file's own design with the same model.
  model::RotorSpec rotor = o.rotor.loadBaseline();
  choose("--inflow", o.inflow, model::kInflowNames, rotor.analysis.inflow);
  choose("--aerodynamics", o.aerodynamics, model::kAerodynamicsNames, rotor.analysis.aerodynamics);
  const model::DesignVector x = o.rotor.design.empty()
                                    ? model::baselineDesign(rotor)
                                    : model::parseDesign(o.rotor.design, "--design");
  const aeroelastic::Evaluation baseline = aeroelastic::evaluateRotor(rotor, {});
  if (!baseline.converged)
    throw std::runtime_error("the baseline design did not converge: " + baseline.failure);
  // At the file's own design its evaluation is the baseline's: not computed twice.
  const bool at_baseline = x == model::baselineDesign(rotor);
  const study::DesignSensitivities s = study::designSensitivities(
      rotor, x, baseline.vibratory.normalized, o.step, at_baseline ? &baseline : nullptr);
  const loads::LoadVector& f = s.design.normalized;
  const double euclidean = optim::euclideanObjective(f);
  const double minmax = optim::minMaxObjective(f, baseline.vibratory.normalized);
  if (o.json) {
    nlohmann::json out = {{"design", x.asArray()},
                          {"relative_step", s.relative_step},
                          {"normalized", nlohmann::json::object()},
                          {"euclidean", euclidean},
                          {"minmax", minmax},
                          {"variables", nlohmann::json::array()}};
    for (std::size_t k = 0; k < 6; ++k)
      out["normalized"][loads::kLoadNames[k]] = f[k];
    for (std::size_t i = 0; i < 4; ++i) {
      const study::VariableSensitivity& v = s.variables[i];
      nlohmann::json row = {
          {"name", model::kDesignVariableNames[i]}, {"value", v.value}, {"step", v.step}};
      for (std::size_t k = 0; k < 6; ++k)
        row[loads::kLoadNames[k]] = derivativeJson(v.loads[k], v.value, f[k]);
      row["euclidean"] = derivativeJson(v.euclidean, v.value, euclidean);
      row["minmax"] = derivativeJson(v.minmax, v.value, minmax);
      out["variables"].push_back(row);
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::printf(
      "Sensitivities at [%.6g, %.6g, %.6g, %.6g] (EIy, EIz, GJ, mass), central differences, "
      "step\n%.3g of each variable: percent change of each 4/rev load and objective for a 1 %% "
      "increase\nof the variable. Last column: the largest change between the step and half "
      "of it, in\npercent, of the derivatives above %.2g (the min-max objective left out: it "
      "is not\ndifferentiable where loads tie, as at the baseline).\n",
      x.EIy, x.EIz, x.GJ, x.mass, s.relative_step, kNoiseFloor);
  std::printf("%-5s", "");
  for (const char* name : loads::kLoadNames)
    std::printf(" %8s", name);
  std::printf(" %9s %8s %9s\n", "euclidean", "minmax", "halving %");
  for (std::size_t i = 0; i < 4; ++i) {
    const study::VariableSensitivity& v = s.variables[i];
    std::printf("%-5s", model::kDesignVariableNames[i]);
    double halving = 0.0;
    const auto note = [&](const study::Derivative& d, double value) {
      if (std::abs(elasticity(d.half, v.value, value)) > kNoiseFloor)
        halving = std::max(halving, 100.0 * std::abs(d.h - d.half) / std::abs(d.half));
    };
    for (std::size_t k = 0; k < 6; ++k) {
      std::printf(" %8.3f", elasticity(v.loads[k].h, v.value, f[k]));
      note(v.loads[k], f[k]);
    }
    std::printf(" %9.3f %8.3f", elasticity(v.euclidean.h, v.value, euclidean),
                elasticity(v.minmax.h, v.value, minmax));
    note(v.euclidean, euclidean);
    std::printf(" %9.2g\n", halving);
  }
  return 0;
}

}  // namespace

void addSensitivityCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<SensitivityOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sensitivity", "Sensitivities of the 4/rev hub loads and objectives to the design variables");
  options->rotor.addTo(*cmd);
  cmd->add_option("--inflow", options->inflow, "uniform | linear | free_wake");
  cmd->add_option("--aerodynamics", options->aerodynamics, "quasi_steady | unsteady");
  cmd->add_option("--step", options->step,
                  "Difference step, a fraction of each variable (default: the cube root of the "
                  "trim's tolerance, 0.00215)");
  cmd->add_flag("--json", options->json, "Print one JSON document on stdout");
  cmd->callback([options, &runner] { runner.set([options] { return runSensitivity(*options); }); });
}

}  // namespace rotorstudio::cli

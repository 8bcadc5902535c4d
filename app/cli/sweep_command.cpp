// rotorstudio-cli sweep: one rotor and design over a range of advance ratio or CT/sigma, each
// point warm-started from the previous one (study/flight_sweep.hpp); a table, --json or --csv.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "evaluation_json.hpp"
#include "rotor_options.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "rotorstudio/study/flight_sweep.hpp"

namespace rotorstudio::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct SweepOptions {
  RotorOptions rotor;
  std::string param, inflow, aerodynamics, csv;
  int threads = 1;
  bool json = false;
};

// One row per point; every column with its unit (model units: forces by m0 Omega^2 R^2, moments
// by m0 Omega^2 R^3; "normalised": forces by the steady thrust, moments by the steady torque).
void writeCsv(const std::string& file, const char* parameter,
              const std::vector<study::SweepPoint>& points) {
  std::ofstream out(file);
  if (!out)
    throw InputError(file, "(file)", "cannot write the sweep");
  out << parameter
      << ",converged,warm_started,theta0_deg,theta1c_deg,theta1s_deg,shaft_tilt_deg,ct";
  for (const char* load : loads::kLoadNames)
    out << ',' << load << "_4rev_model_units";
  for (const char* load : loads::kLoadNames)
    out << ',' << load << "_4rev_normalised";
  out << ",induced_power_factor,wall_ms,failure\n";
  out.precision(10);
  for (const study::SweepPoint& p : points) {
    const aeroelastic::Evaluation& e = p.evaluation;
    out << p.value << ',' << e.converged << ',' << p.warm_started;
    if (e.converged) {
      const auto& c = e.trim.controls;
      out << ',' << c.theta0 * kDeg << ',' << c.theta1c * kDeg << ',' << c.theta1s * kDeg << ','
          << c.shaft_tilt * kDeg << ',' << e.trim.ct;
      for (const double a : e.vibratory.amplitude)
        out << ',' << a;
      for (const double n : e.vibratory.normalized)
        out << ',' << n;
      out << ',' << e.performance.induced_power_factor;
    } else {
      out << std::string(5 + 12 + 1, ',');
    }
    // A failure's text in quotes, its own quotes doubled (RFC 4180).
    std::string failure = e.failure;
    for (std::size_t i = failure.find('"'); i != std::string::npos; i = failure.find('"', i + 2))
      failure.insert(i, 1, '"');
    out << ',' << e.wall_ms << ",\"" << failure << "\"\n";
  }
  if (!out)
    throw InputError(file, "(file)", "cannot write the sweep");
}

void printPoint(const char* parameter, const study::SweepPoint& p, std::size_t index,
                std::size_t count) {
  const aeroelastic::Evaluation& e = p.evaluation;
  std::fprintf(stderr, "%zu/%zu %s %.4g: ", index + 1, count, parameter, p.value);
  if (!e.converged) {
    std::fprintf(stderr, "FAILED (%s)\n", e.failure.c_str());
    return;
  }
  std::fprintf(stderr, "theta0 %.3f deg, 4/rev normalised", e.trim.controls.theta0 * kDeg);
  for (std::size_t i = 0; i < 6; ++i)
    std::fprintf(stderr, " %s %.4f", loads::kLoadNames[i], e.vibratory.normalized[i]);
  std::fprintf(stderr, ", %.0f ms%s\n", e.wall_ms, p.warm_started ? " (warm)" : "");
}

int runSweep(const SweepOptions& o) {
  const study::SweepRange range = study::parseSweepRange(o.param, "--param");
  model::RotorSpec rotor = o.rotor.load();
  choose("--inflow", o.inflow, model::kInflowNames, rotor.analysis.inflow);
  choose("--aerodynamics", o.aerodynamics, model::kAerodynamicsNames, rotor.analysis.aerodynamics);
  if (o.threads < 1 || o.threads > 256)
    throw InputError("--threads", "", "must be between 1 and 256");
  numerics::ThreadPool pool(static_cast<std::size_t>(o.threads));
  aeroelastic::EvaluationOptions options;
  options.pool = o.threads > 1 ? &pool : nullptr;
  const char* parameter = study::kSweepParameterNames[static_cast<int>(range.parameter)];
  const std::vector<study::SweepPoint> points = study::runFlightSweep(
      rotor, range, options, [&](const study::SweepPoint& p, std::size_t index, std::size_t count) {
        printPoint(parameter, p, index, count);
      });
  if (!o.csv.empty())
    writeCsv(o.csv, parameter, points);
  std::size_t failed = 0;
  nlohmann::json doc = {{"parameter", parameter}, {"points", nlohmann::json::array()}};
  for (const study::SweepPoint& p : points) {
    failed += p.evaluation.converged ? 0 : 1;
    nlohmann::json point = toJson(p.evaluation, std::nullopt);
    point[parameter] = p.value;
    point["warm_started"] = p.warm_started;
    doc["points"].push_back(std::move(point));
  }
  if (o.json)
    std::cout << doc.dump(2) << '\n';
  else
    std::printf("%zu points, %zu failed\n", points.size(), failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace

void addSweepCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "4/rev hub loads of one design over a range of advance ratio or CT/sigma");
  options->rotor.addTo(*cmd);
  cmd->add_option("--param", options->param,
                  "NAME=FROM:TO:STEP, NAME advance_ratio or ct_over_sigma (with the advance "
                  "ratio the root segment of the airload stations ends at mu)")
      ->required();
  cmd->add_option("--inflow", options->inflow, "uniform | linear | free_wake");
  cmd->add_option("--aerodynamics", options->aerodynamics, "quasi_steady | unsteady");
  cmd->add_option("--threads", options->threads,
                  "Threads for the free wake's Biot-Savart sums (default 1; same results)");
  cmd->add_option("--csv", options->csv, "Write one row per point, units in the header");
  cmd->add_flag("--json", options->json,
                "Print {\"parameter\", \"points\": [evaluate's document plus the swept value and "
                "warm_started]}");
  cmd->callback([options, &runner] { runner.set([options] { return runSweep(*options); }); });
}

}  // namespace rotorstudio::cli

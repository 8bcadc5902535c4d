// rotorstudio-cli modes: natural frequencies of the rotating blade, and a fan-plot sweep.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "rotor_options.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/structure/modes.hpp"

namespace rotorstudio::cli {

namespace {

struct Sweep {
  double from = 0.0, to = 0.0, step = 0.0;
};

// "from:to:step" with 0 <= from <= to and step > 0, at most 1000 points.
Sweep parseSweep(const std::string& text) {
  Sweep s;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  in >> s.from >> c1 >> s.to >> c2 >> s.step;
  if (!in || c1 != ':' || c2 != ':' || !in.eof() || !std::isfinite(s.from) ||
      !std::isfinite(s.to) || !std::isfinite(s.step)) {
    throw InputError("--sweep", "",
                     "expected from:to:step, for example 0.2:1.2:0.1 (got \"" + text + "\")");
  }
  if (s.from < 0.0 || s.to < s.from || !(s.step > 0.0)) {
    throw InputError("--sweep", "", "needs 0 <= from <= to and step > 0");
  }
  if ((s.to - s.from) / s.step > 1000.0)
    throw InputError("--sweep", "", "more than 1000 points");
  return s;
}

struct ModesOptions {
  RotorOptions rotor;
  double omega_ratio = 1.0;
  std::string sweep;
  bool json = false;
};

int runModes(const ModesOptions& o) {
  if (!std::isfinite(o.omega_ratio) || !(o.omega_ratio > 0.0)) {
    throw InputError("--omega-ratio", "", "must be a positive number");
  }
  const model::RotorSpec rotor = o.rotor.load();
  const structure::BladeModel blade(rotor);
  const auto basis = structure::computeModes(blade, rotor.analysis.modes, o.omega_ratio);
  std::vector<double> frequencies;
  for (const auto& m : basis.modes)
    frequencies.push_back(m.frequency);
  structure::requirePhysical(frequencies, o.omega_ratio);

  nlohmann::json out;
  out["rotor"] = rotor.name;
  out["elements"] = rotor.analysis.elements;
  out["omega_ratio"] = o.omega_ratio;
  out["modes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < basis.modes.size(); ++i) {
    const auto& m = basis.modes[i];
    out["modes"].push_back({{"index", i + 1},
                            {"kind", structure::toString(m.kind)},
                            {"frequency_per_rev", m.frequency},
                            {"energy_share",
                             {{"flap", m.energy_share[0]},
                              {"lag", m.energy_share[1]},
                              {"torsion", m.energy_share[2]},
                              {"axial", m.energy_share[3]}}}});
  }
  out["sweep"] = nlohmann::json::array();
  if (!o.sweep.empty()) {
    const Sweep s = parseSweep(o.sweep);
    for (const auto& p : structure::fanSweep(blade, rotor.analysis.modes, s.from, s.to, s.step)) {
      structure::requirePhysical(p.frequencies, p.omega_ratio);
      nlohmann::json kinds = nlohmann::json::array();
      for (const auto k : p.kinds)
        kinds.push_back(structure::toString(k));
      out["sweep"].push_back({{"omega_ratio", p.omega_ratio},
                              {"frequencies_per_rev", p.frequencies},
                              {"kinds", kinds}});
    }
  }

  if (o.json) {
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::printf("%s: %d elements, rotor speed %.3g x nominal\n", rotor.name.c_str(),
              rotor.analysis.elements, o.omega_ratio);
  std::printf("%5s  %-8s %12s\n", "mode", "kind", "freq (/rev)");
  for (const auto& m : out["modes"]) {
    std::printf("%5d  %-8s %12.4f\n", m["index"].get<int>(), m["kind"].get<std::string>().c_str(),
                m["frequency_per_rev"].get<double>());
  }
  for (const auto& p : out["sweep"]) {
    std::printf("omega %.3f:", p["omega_ratio"].get<double>());
    for (const auto& f : p["frequencies_per_rev"])
      std::printf(" %.4f", f.get<double>());
    std::printf("\n");
  }
  return 0;
}

}  // namespace

void addModesCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<ModesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "modes", "Natural frequencies of the rotating blade (fan plot with --sweep)");
  options->rotor.addTo(*cmd);
  cmd->add_option("--omega-ratio", options->omega_ratio, "Rotor speed over the nominal Omega");
  cmd->add_option("--sweep", options->sweep, "Fan-plot sweep of the rotor speed, from:to:step");
  cmd->add_flag("--json", options->json, "Print one JSON document on stdout");
  cmd->callback([options, &runner] { runner.set([options] { return runModes(*options); }); });
}

}  // namespace rotorstudio::cli

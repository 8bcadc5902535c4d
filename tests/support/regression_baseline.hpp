#pragma once
// A regression baseline, OpenFAST-style: the figures of an evaluation that a refactoring must
// leave as they are (trim controls, thrust, 4/rev loads, induced power, rotating frequencies),
// each compared with its own tolerance against tests/validation/regression_baseline.json.
// Tolerances sit far below any physical change and above the round-off that differs between the
// Release build and the sanitizer build's (-O1) through the iterative solvers' tolerances.
// Set ROTORSTUDIO_UPDATE_REGRESSION=1 to rewrite a case's entry (a deliberate change of the
// results, named in its commit); the test then fails, so that an update is never silent.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "support/test_rotors.hpp"

namespace rotorstudio::test {

struct RegressionTolerance {
  double angle_rad = 1e-7;  // trim controls, absolute
  double relative = 1e-6;   // thrust, 4/rev loads
  double power = 1e-6;      // induced power factor, absolute
  double frequency = 1e-9;  // natural frequencies (per rev), relative
};

// The rotating natural frequencies (per rev) of the modes the rotor's analysis keeps.
inline std::vector<double> rotatingFrequencies(const model::RotorSpec& rotor) {
  const structure::BladeModel blade(rotor);
  std::vector<double> out;
  for (const auto& m : structure::computeModes(blade, rotor.analysis.modes).modes)
    out.push_back(m.frequency);
  return out;
}

inline nlohmann::json regressionFigures(const aeroelastic::Evaluation& e,
                                        const std::vector<double>& frequencies) {
  const auto& c = e.trim.controls;
  nlohmann::json loads;
  for (std::size_t i = 0; i < 6; ++i)
    loads[loads::kLoadNames[i]] = e.vibratory.normalized[i];
  return {{"controls_rad", {c.theta0, c.theta1c, c.theta1s, c.shaft_tilt, c.shaft_roll}},
          {"ct", e.trim.ct},
          {"vibratory_normalized", loads},
          {"induced_power_factor", e.performance.induced_power_factor},
          {"frequencies_per_rev", frequencies}};
}

inline void expectRelative(double actual, double expected, double tolerance,
                           const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tolerance * std::abs(expected))
      << what << ": " << actual << " against the baseline's " << expected;
}

// Compares `figures` with the stored case `name`, or stores them (ROTORSTUDIO_UPDATE_REGRESSION).
inline void expectRegressionBaseline(const std::string& name, const nlohmann::json& figures,
                                     const RegressionTolerance& tol = {}) {
  const std::string file = sourcePath("tests/validation/regression_baseline.json");
  nlohmann::json stored = nlohmann::json::object();
  if (std::ifstream in(file); in)
    stored = nlohmann::json::parse(in);
  if (std::getenv("ROTORSTUDIO_UPDATE_REGRESSION") != nullptr) {
    stored[name] = figures;
    std::ofstream(file) << stored.dump(2) << '\n';
    FAIL() << "regression baseline " << name << " rewritten in " << file;
  }
  ASSERT_TRUE(stored.contains(name)) << name << " is not in " << file;
  const nlohmann::json& b = stored[name];
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(figures["controls_rad"][i].get<double>(), b["controls_rad"][i].get<double>(),
                tol.angle_rad)
        << "control " << i << " (theta0, theta1c, theta1s, shaft tilt, shaft roll)";
  }
  expectRelative(figures["ct"], b["ct"], tol.relative, "CT");
  for (const char* load : loads::kLoadNames) {
    expectRelative(figures["vibratory_normalized"][load], b["vibratory_normalized"][load],
                   tol.relative, std::string("4/rev ") + load);
  }
  EXPECT_NEAR(figures["induced_power_factor"].get<double>(),
              b["induced_power_factor"].get<double>(), tol.power);
  ASSERT_EQ(figures["frequencies_per_rev"].size(), b["frequencies_per_rev"].size());
  for (std::size_t i = 0; i < b["frequencies_per_rev"].size(); ++i) {
    expectRelative(figures["frequencies_per_rev"][i], b["frequencies_per_rev"][i], tol.frequency,
                   "frequency of mode " + std::to_string(i + 1));
  }
}

}  // namespace rotorstudio::test

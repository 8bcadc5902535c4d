// Uniform (Glauert) and linear (Drees) inflow behind the InflowModel interface.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "rotorstudio/inflow/drees_inflow.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/input_error.hpp"

namespace {

namespace inflow = rotorstudio::inflow;
using std::numbers::pi;
constexpr double kDeg = pi / 180.0;

inflow::InflowState forwardFlight(double ct, double mu, double shaft_tilt) {
  inflow::InflowState s;
  s.ct = ct;
  s.mu = mu;
  s.shaft_tilt = shaft_tilt;
  return s;
}

TEST(InflowModels, UniformNewtonSolvesMomentumEquation) {
  for (const double mu : {0.0, 0.05, 0.1, 0.3, 0.5}) {
    for (const double tilt : {-10.0 * kDeg, 0.0, 5.0 * kDeg}) {
      for (const double ct : {-0.002, 0.0049, 0.012}) {
        const auto s = inflow::solveMomentumInflow(ct, mu, tilt);
        ASSERT_TRUE(s.converged) << mu << " " << tilt << " " << ct;
        EXPECT_LT(s.iterations, 40);
        const double l = s.lambda;
        EXPECT_NEAR(l, mu * std::tan(tilt) + ct / (2.0 * std::sqrt(mu * mu + l * l)), 1e-12);
        EXPECT_NEAR(s.induced_lambda, l - mu * std::tan(tilt), 1e-15);
      }
    }
  }
  const auto none = inflow::solveMomentumInflow(0.0, 0.3, -5.0 * kDeg);
  EXPECT_TRUE(none.converged);
  EXPECT_EQ(none.induced_lambda, 0.0);
}

TEST(InflowModels, UniformModelIsConstantAndIncludesShaftTilt) {
  inflow::UniformInflow model;
  EXPECT_EQ(model.lambda(0.7, 1.0), 0.0);  // before the first update
  const double tilt = -6.0 * kDeg;         // forward tilt is negative for propulsive trim
  model.update(forwardFlight(0.0049, 0.3, tilt));
  const inflow::InflowModel& base = model;
  EXPECT_EQ(base.lambda(0.2, 0.0), base.lambda(1.0, 2.5));
  EXPECT_NEAR(base.lambda(0.5, 1.0) - base.inducedLambda(0.5, 1.0), 0.3 * std::tan(tilt), 1e-15);
  EXPECT_GT(base.inducedLambda(0.5, 1.0), 0.0);
}

TEST(InflowModels, NewtonFailureIsAnExceptionNotNaN) {
  inflow::MomentumOptions options;
  options.max_iterations = 1;
  const auto s = inflow::solveMomentumInflow(0.0049, 0.3, 0.0, options);
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(std::isfinite(s.lambda));
  inflow::UniformInflow model(options);
  EXPECT_THROW(model.update(forwardFlight(0.0049, 0.3, 0.0)), inflow::InflowNotConverged);
}

TEST(InflowModels, DreesInHoverIsFiniteAndUniform) {
  inflow::DreesInflow model;
  model.update(forwardFlight(0.0049, 0.0, 0.0));
  EXPECT_EQ(model.coefficients().kx, 0.0);
  EXPECT_EQ(model.coefficients().ky, 0.0);
  EXPECT_NEAR(model.lambda0(), std::sqrt(0.0049 / 2.0), 1e-12);
  EXPECT_NEAR(model.lambda(0.9, 0.0), model.lambda(0.9, pi), 1e-15);
  // Approaching hover kx -> 0 continuously (kx ~ (2/3) mu / lambda).
  const double lambda = 0.05;
  for (const double mu : {1e-3, 1e-6, 1e-12, 1e-300}) {
    const auto c = inflow::dreesCoefficients(mu, lambda);
    ASSERT_TRUE(std::isfinite(c.kx));
    EXPECT_NEAR(c.kx, (2.0 / 3.0) * mu / lambda, 2e-2 * mu / lambda + 1e-300);
  }
  EXPECT_EQ(inflow::dreesCoefficients(0.0, -0.01).kx, 0.0);
}

TEST(InflowModels, DreesPatternAtMu030) {
  inflow::DreesInflow model;
  const double tilt = -5.0 * kDeg;
  model.update(forwardFlight(0.0049, 0.3, tilt));
  const auto c = model.coefficients();
  EXPECT_GT(c.kx, 0.5);
  EXPECT_NEAR(c.ky, -0.6, 1e-15);
  EXPECT_NEAR(c.kx, inflow::dreesCoefficients(0.3, model.momentum().lambda).kx, 0.0);
  // psi = 0 points downstream: more inflow over the rear of the disk than the front.
  EXPECT_GT(model.inducedLambda(0.9, 0.0), model.inducedLambda(0.9, pi));
  // ky < 0: less inflow on the advancing side (psi = 90 deg).
  EXPECT_LT(model.inducedLambda(0.9, 0.5 * pi), model.inducedLambda(0.9, 1.5 * pi));
  // Mean over the disk at fixed x is lambda_0; the shaft tilt enters as mu tan(alpha_s).
  EXPECT_NEAR(model.inducedLambda(0.0, 1.0), model.lambda0(), 1e-15);
  EXPECT_NEAR(model.lambda(0.6, 2.0) - model.inducedLambda(0.6, 2.0), 0.3 * std::tan(tilt), 1e-15);
  const double x = 0.8, psi = 0.7;
  EXPECT_NEAR(model.inducedLambda(x, psi),
              model.lambda0() * (1.0 + c.kx * x * std::cos(psi) + c.ky * x * std::sin(psi)), 1e-15);
}

TEST(InflowModels, ModelsAreUsableThroughTheInterface) {
  std::unique_ptr<inflow::InflowModel> models[] = {std::make_unique<inflow::UniformInflow>(),
                                                   std::make_unique<inflow::DreesInflow>()};
  inflow::InflowState state = forwardFlight(0.006, 0.2, -3.0 * kDeg);
  state.circulation =
      inflow::CirculationGrid{{0.5, 1.0}, {0.0, pi}, Eigen::MatrixXd::Ones(2, 2), {}, {}, {}};
  for (auto& m : models) {
    m->update(state);
    EXPECT_TRUE(std::isfinite(m->lambda(0.75, 0.3)));
    EXPECT_GT(m->inducedLambda(0.75, 0.3), 0.0);
  }
}

TEST(InflowModels, BadBladeHeightsNameTheField) {
  inflow::DreesInflow model;
  inflow::InflowState state = forwardFlight(0.005, 0.1, 0.0);
  inflow::CirculationGrid grid{{0.5, 1.0}, {0.0, pi}, Eigen::MatrixXd::Ones(2, 2), {}, {}, {}};
  grid.height = Eigen::MatrixXd::Zero(1, 2);
  state.circulation = grid;
  try {
    model.update(state);
    FAIL() << "height grid of the wrong shape accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "circulation.height");
  }
  grid.height = Eigen::MatrixXd::Zero(2, 2);
  grid.height(1, 1) = std::nan("");
  state.circulation = grid;
  try {
    model.update(state);
    FAIL() << "NaN height accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "circulation.height");
  }
}

TEST(InflowModels, BadNearWakeSensitivityNamesTheField) {
  inflow::DreesInflow model;
  inflow::InflowState state = forwardFlight(0.005, 0.1, 0.0);
  inflow::CirculationGrid grid{{0.5, 1.0}, {0.0, pi}, Eigen::MatrixXd::Ones(2, 2), {}, {}, {}};
  const auto expectKey = [&](const std::string& key, const char* what) {
    state.circulation = grid;
    try {
      model.update(state);
      FAIL() << what << " accepted";
    } catch (const rotorstudio::InputError& e) {
      EXPECT_EQ(e.key(), key) << what;
    }
  };
  grid.induced = Eigen::MatrixXd::Zero(2, 1);
  grid.sensitivity = Eigen::MatrixXd::Zero(2, 2);
  expectKey("circulation.induced", "induced inflow of the wrong shape");
  grid.induced = Eigen::MatrixXd::Zero(2, 2);
  grid.sensitivity(0, 1) = std::nan("");
  expectKey("circulation.sensitivity", "NaN sensitivity");
  grid.sensitivity.resize(0, 0);
  expectKey("circulation.sensitivity", "induced inflow without a sensitivity");
}

TEST(InflowModels, BadStateNamesTheField) {
  inflow::DreesInflow model;
  inflow::InflowState state = forwardFlight(std::nan(""), 0.3, 0.0);
  try {
    model.update(state);
    FAIL() << "NaN CT accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "ct");
  }
  state = forwardFlight(0.005, -0.1, 0.0);
  EXPECT_THROW(model.update(state), rotorstudio::InputError);
  state = forwardFlight(0.005, 0.1, 0.5 * pi);
  EXPECT_THROW(model.update(state), rotorstudio::InputError);
  state = forwardFlight(0.005, 0.1, 0.0);
  state.blades = 0;
  EXPECT_THROW(model.update(state), rotorstudio::InputError);
  state.blades = 4;
  state.circulation =
      inflow::CirculationGrid{{0.5}, {0.0, 1.0}, Eigen::MatrixXd::Zero(2, 2), {}, {}, {}};
  try {
    model.update(state);
    FAIL() << "mismatched circulation grid accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "circulation");
  }
  inflow::MomentumOptions options;
  options.tolerance = 0.0;
  EXPECT_THROW(inflow::UniformInflow{options}, rotorstudio::InputError);
}

}  // namespace

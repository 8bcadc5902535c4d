// BladeResponseSystem::residual's local tangents (dr/dp, dr/dp', dr/dp'') against central
// differences of its residual, at a moving state: the axial condensation's rates u', u'' depend
// on p and p' (the Coriolis coupling of the foreshortening), which a state at rest does not show.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <Eigen/Dense>

#include "rotorstudio/inflow/drees_inflow.hpp"
#include "support/blade_setup.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

// The baseline with quasi-steady airloads (no memory: the local tangents alone), and with its
// centre of mass and tension axis off the elastic axis (the condensation's trigonometric
// offset terms, ReducedAxialForce's offset points) when `offsets`.
struct QuasiSteadyBaseline : test::BladeSetup<inflow::DreesInflow> {
  explicit QuasiSteadyBaseline(bool offsets)
      : BladeSetup(quasiSteadyRotor(offsets), 0.0049, 0.3, 0.095) {}
  static model::RotorSpec quasiSteadyRotor(bool offsets) {
    model::RotorSpec r = test::baselineRotor();
    r.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
    if (offsets) {
      for (auto& section : r.sections) {
        section.cg_offset = 0.02;
        section.tension_offset = 0.01;
      }
    }
    return r;
  }
};

// A state of the trimmed baseline's size: p of 1e-2, rates of a few 1e-2.
response::ModalPoint movingState(Eigen::Index n) {
  response::ModalPoint x{2.2, Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<double>(i);
    x.p(i) = 0.02 * std::cos(1.3 * k + 0.4);
    x.pd(i) = 0.05 * std::sin(0.7 * k + 1.0);
    x.pdd(i) = 0.03 * std::cos(2.1 * k);
  }
  return x;
}

// The central difference of the residual in one of p, p', p'' (selected by `component`).
Eigen::MatrixXd differences(
    const aeroelastic::BladeResponseSystem& system, const response::ModalPoint& x,
    const std::function<Eigen::VectorXd&(response::ModalPoint&)>& component) {
  const double h = 1e-6;
  const Eigen::Index n = x.p.size();
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    response::ModalPoint ahead = x, behind = x;
    component(ahead)(i) += h;
    component(behind)(i) -= h;
    d.col(i) = (system.residual(ahead, false).r - system.residual(behind, false).r) / (2.0 * h);
  }
  return d;
}

class BladeResponseTangents : public testing::TestWithParam<bool> {};

TEST_P(BladeResponseTangents, MatchTheResidualsDifferencesAtAMovingState) {
  const QuasiSteadyBaseline setup(GetParam());
  const aeroelastic::OperatingPoint op{0.25, 0.02, -0.09, 0.095, -0.04};
  const aeroelastic::BladeResponseSystem system =
      setup.system(op, setup.rotor.flight.advance_ratio);
  const response::ModalPoint x = movingState(system.size());
  const response::ModalResidual r = system.residual(x, true);
  const auto check = [](const Eigen::MatrixXd& tangent, const Eigen::MatrixXd& reference,
                        const std::string& what) {
    const double scale = reference.lpNorm<Eigen::Infinity>();
    ASSERT_GT(scale, 0.0) << what;
    // The airloads' part is a forward difference with steps of 1e-7 (about 1e-7 of the scale);
    // without the axial rates' dependence on p and p' dr/dp was 1.5 % off, dr/dp' 8 %.
    EXPECT_LT((tangent - reference).lpNorm<Eigen::Infinity>(), 1e-5 * scale) << what;
  };
  check(r.dr_dp,
        differences(system, x, [](response::ModalPoint& y) -> Eigen::VectorXd& { return y.p; }),
        "dr/dp");
  check(r.dr_dpd,
        differences(system, x, [](response::ModalPoint& y) -> Eigen::VectorXd& { return y.pd; }),
        "dr/dp'");
  check(r.dr_dpdd,
        differences(system, x, [](response::ModalPoint& y) -> Eigen::VectorXd& { return y.pdd; }),
        "dr/dp''");
}

INSTANTIATE_TEST_SUITE_P(Offsets, BladeResponseTangents, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& param) {
                           return param.param ? std::string("OffAxisMassAndTension")
                                              : std::string("OnTheElasticAxis");
                         });

}  // namespace

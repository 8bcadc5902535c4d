// ModalBlade: the design-fixed part of the blade's modal equations, built once per evaluation and
// shared by its response systems. A shared one gives the systems exactly what they computed for
// themselves; one built for other stations or another blade is refused.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "rotorstudio/aeroelastic/blade_response_system.hpp"
#include "rotorstudio/aeroelastic/modal_blade.hpp"
#include "rotorstudio/inflow/drees_inflow.hpp"
#include "support/blade_setup.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

struct Baseline : test::BladeSetup<inflow::DreesInflow> {
  Baseline() : BladeSetup(test::baselineRotor(), 0.0049, 0.3, 0.095) {}
};

TEST(ModalBlade, SharedGivesTheSystemsWhatTheyBuildThemselves) {
  const Baseline setup;
  const auto modal = std::make_shared<const aeroelastic::ModalBlade>(setup.blade, setup.basis,
                                                                     setup.airloads.stations());
  const Eigen::Index n = modal->phi.cols();
  ASSERT_EQ(n, static_cast<Eigen::Index>(setup.basis.modes.size()));
  // Mass-normalised modes: the modal mass is the identity.
  EXPECT_LT((modal->mass - Eigen::MatrixXd::Identity(n, n)).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_EQ(modal->stationCount(), setup.airloads.stations().size());

  const aeroelastic::OperatingPoint op{0.25, 0.02, -0.09, 0.095, -0.04};
  const double mu = setup.rotor.flight.advance_ratio;
  const aeroelastic::BladeResponseSystem own = setup.system(op, mu);
  const aeroelastic::BladeResponseSystem shared(setup.blade, modal, setup.airloads, setup.inflow,
                                                op, mu);
  EXPECT_EQ(shared.mass(), own.mass());
  EXPECT_EQ(shared.damping(), own.damping());
  EXPECT_EQ(shared.stiffness(), own.stiffness());
  response::ModalPoint point{1.1, Eigen::VectorXd::Constant(n, 0.01),
                             Eigen::VectorXd::Constant(n, -0.02),
                             Eigen::VectorXd::Constant(n, 0.03)};
  const auto a = own.residual(point, true), b = shared.residual(point, true);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.dr_dp, b.dr_dp);
  EXPECT_EQ(a.dr_dpd, b.dr_dpd);
  EXPECT_EQ(a.dr_dpdd, b.dr_dpdd);
  EXPECT_EQ(own.rootLoads(point), shared.rootLoads(point));
}

TEST(ModalBlade, OneThatDoesNotFitIsRefused) {
  const Baseline setup;
  const aeroelastic::OperatingPoint op{};
  const double mu = setup.rotor.flight.advance_ratio;
  const auto other_stations = std::make_shared<const aeroelastic::ModalBlade>(
      setup.blade, setup.basis, std::vector{0.5, 0.9});
  EXPECT_THROW(aeroelastic::BladeResponseSystem(setup.blade, other_stations, setup.airloads,
                                                setup.inflow, op, mu),
               std::invalid_argument);
  EXPECT_THROW(
      aeroelastic::BladeResponseSystem(setup.blade, nullptr, setup.airloads, setup.inflow, op, mu),
      std::invalid_argument);
  // A finer mesh of the same blade: other FE DOFs.
  const structure::BladeModel finer(setup.rotor, setup.rotor.analysis.elements + 2);
  const auto modal = std::make_shared<const aeroelastic::ModalBlade>(setup.blade, setup.basis,
                                                                     setup.airloads.stations());
  EXPECT_THROW(aeroelastic::BladeResponseSystem(finer, modal, setup.airloads, setup.inflow, op, mu),
               std::invalid_argument);
}

}  // namespace

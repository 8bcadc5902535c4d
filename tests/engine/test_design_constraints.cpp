// Design constraints (study/design_constraints.hpp; docs/validation.md item 27): the blade's mass
// and rotational inertia against hand-computed integrals, frequency placement from the modes' own
// values (a design placed on a harmonic is infeasible, one moved away is feasible), the trim's
// collective and steady hub loads against their bounds, and the feasibility-first fitness.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/optim/genetic_operators.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "rotorstudio/study/design_constraints.hpp"
#include "rotorstudio/study/design_result.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

// The frequency of the first torsion mode, per rev of rotor speed `speed`.
double firstTorsion(const model::RotorSpec& rotor, double speed = 1.0) {
  const structure::BladeModel blade(rotor);
  for (const structure::Mode& m : structure::computeModes(blade, 8, speed).modes) {
    if (m.kind == structure::ModeKind::Torsion)
      return m.frequency / speed;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The baseline rotor with its torsion stiffness scaled so that the first torsion mode sits at
// `per_rev` (bisection on the scale: the frequency rises with GJ).
model::RotorSpec torsionAt(double per_rev) {
  const model::RotorSpec base = test::baselineRotor();
  const model::DesignVector b = model::baselineDesign(base);
  double lo = 0.5, hi = 2.0;
  model::RotorSpec at = base;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    model::DesignVector x = b;
    x.GJ *= mid;
    at = model::applyDesign(base, x, "test");
    (firstTorsion(at) < per_rev ? lo : hi) = mid;
  }
  return at;
}

study::DesignResult trimmed(double theta0_deg, const loads::LoadVector& steady) {
  study::DesignResult r;
  r.converged = true;
  r.trim.controls.theta0 = theta0_deg * std::numbers::pi / 180.0;
  r.steady = steady;
  return r;
}

}  // namespace

TEST(DesignConstraints, MassAndInertiaAreTheIntegralsOfAPiecewiseLinearBlade) {
  model::RotorSpec r = test::baselineRotor();
  r.sections.resize(3);
  r.sections[0].x = 0.0, r.sections[0].mass = 1.0;
  r.sections[1].x = 0.5, r.sections[1].mass = 2.0;
  r.sections[2].x = 1.0, r.sections[2].mass = 1.0;
  // By hand: int (1 + 2x) over [0, 0.5] + int (3 - 2x) over [0.5, 1] = 0.75 + 0.75; with x^2:
  // [x^3/3 + x^4/2] over [0, 0.5] + [x^3 - x^4/2] over [0.5, 1] = 7/96 + 13/32 = 23/48.
  EXPECT_NEAR(study::bladeMass(r), 1.5, 1e-15);
  EXPECT_NEAR(study::rotationalInertia(r), 23.0 / 48.0, 1e-15);
  // A uniform blade: m and m / 3.
  for (auto& s : r.sections)
    s.mass = 0.8;
  EXPECT_NEAR(study::bladeMass(r), 0.8, 1e-15);
  EXPECT_NEAR(study::rotationalInertia(r), 0.8 / 3.0, 1e-15);
}

TEST(DesignConstraints, InertiaAndMassBoundsFollowTheDesignsMass) {
  const model::RotorSpec base = test::baselineRotor();
  const study::ConstraintReference ref = study::constraintReference(base, trimmed(8.0, {}));
  model::DesignVector x = model::baselineDesign(base);
  x.mass *= 0.9;
  const model::RotorSpec light = model::applyDesign(base, x, "test");
  study::ConstraintsSpec spec;
  spec.rotational_inertia = study::FractionBoundsSpec{0.95, 0.0};
  spec.blade_mass = study::FractionBoundsSpec{0.85, 1.1};
  const study::ConstraintReport report =
      study::evaluateConstraints(spec, light, study::DesignResult{}, ref);
  ASSERT_EQ(report.values.size(), 2u);
  const study::ConstraintValue& inertia = report.values[0];
  EXPECT_EQ(inertia.name, "rotational_inertia");
  EXPECT_NEAR(inertia.value, 0.9, 1e-12);
  EXPECT_NEAR(inertia.margin, -0.05, 1e-12);
  EXPECT_NEAR(inertia.violation, 0.05 / 0.95, 1e-12);
  const study::ConstraintValue& mass = report.values[1];
  EXPECT_NEAR(mass.value, 0.9, 1e-12);
  EXPECT_NEAR(mass.margin, 0.05, 1e-12);  // to the lower bound, the nearer
  EXPECT_EQ(mass.violation, 0.0);
  EXPECT_FALSE(report.feasible());
  EXPECT_NEAR(report.total_violation, 0.05 / 0.95, 1e-12);
}

TEST(DesignConstraints, ADesignOnAHarmonicIsInfeasibleAndOneMovedAwayIsFeasible) {
  study::ConstraintsSpec spec;
  spec.frequency_placement = study::FrequencyPlacementSpec{};  // 0.2 /rev, up to 6, flap 1 out
  const study::ConstraintReference ref{};  // the structural constraint needs no reference
  // The first torsion mode (3.66 /rev on the baseline) on 4/rev.
  const model::RotorSpec on = torsionAt(4.0);
  ASSERT_NEAR(firstTorsion(on), 4.0, 1e-9);
  const study::ConstraintReport a = study::evaluateConstraints(spec, on, {}, ref);
  ASSERT_EQ(a.values.size(), 1u);
  EXPECT_LT(a.values[0].value, 1e-8);
  EXPECT_NEAR(a.values[0].violation, 1.0, 1e-7);
  EXPECT_NE(a.values[0].detail.find("torsion 1"), std::string::npos) << a.values[0].detail;
  EXPECT_FALSE(a.feasible());
  // Moved to 3.75 /rev: 0.25 from 4/rev, the nearest of every mode below 6 /rev to a harmonic
  // (lag 1 at 0.70 and lag 2 at 4.30 are 0.30 away, flap 2 at 3.42 0.42).
  const model::RotorSpec away = torsionAt(3.75);
  const study::ConstraintReport b = study::evaluateConstraints(spec, away, {}, ref);
  EXPECT_NEAR(b.values[0].value, 0.25, 1e-8);
  EXPECT_NEAR(b.values[0].margin, 0.05, 1e-8);
  EXPECT_TRUE(b.feasible());
  // The first flap mode (1.125 /rev, 0.125 from 1/rev) decides once it is not excluded.
  spec.frequency_placement->exclude.clear();
  const study::ConstraintReport c = study::evaluateConstraints(spec, away, {}, ref);
  EXPECT_NE(c.values[0].detail.find("flap 1"), std::string::npos) << c.values[0].detail;
  EXPECT_LT(c.values[0].value, 0.2);
  EXPECT_FALSE(c.feasible());
}

TEST(DesignConstraints, ASpeedRangeTakesTheWorstSpeedPerRevOfThatSpeed) {
  const model::RotorSpec away = torsionAt(3.75);
  study::ConstraintsSpec spec;
  spec.frequency_placement = study::FrequencyPlacementSpec{};
  spec.frequency_placement->speed_min = 0.9;
  spec.frequency_placement->speed_max = 1.1;
  spec.frequency_placement->speeds = 3;
  const double value = study::evaluateConstraints(spec, away, {}, {}).values[0].value;
  // At most the torsion mode's own distance from 4/rev at each of the three speeds, and below the
  // nominal speed's 0.25 (torsion's per-rev frequency rises as the rotor slows).
  for (const double speed : {0.9, 1.0, 1.1})
    EXPECT_LE(value, std::abs(firstTorsion(away, speed) - 4.0) + 1e-12) << speed;
  EXPECT_LT(value, 0.25);
}

TEST(DesignConstraints, CollectiveAndSteadyHubLoadsAgainstTheirBounds) {
  const model::RotorSpec base = test::baselineRotor();
  const loads::LoadVector steady{0.001, 0.0, 0.02, 0.0001, -0.0002, 0.0015};
  const study::ConstraintReference ref = study::constraintReference(base, trimmed(8.0, steady));
  EXPECT_EQ(ref.thrust, 0.02);
  study::ConstraintsSpec spec;
  spec.collective = study::CollectiveBoundsSpec{4.0, 10.0};
  spec.steady_hub_loads = study::SteadyLoadsSpec{0.05};
  loads::LoadVector changed = steady;
  changed[4] += 0.08 * 0.02;  // My by 8 % of the thrust x R
  const study::ConstraintReport r =
      study::evaluateConstraints(spec, base, trimmed(11.0, changed), ref);
  ASSERT_EQ(r.values.size(), 2u);
  EXPECT_NEAR(r.values[0].value, 11.0, 1e-12);
  EXPECT_NEAR(r.values[0].margin, -1.0, 1e-12);
  EXPECT_NEAR(r.values[0].violation, 1.0, 1e-12);  // in degrees
  EXPECT_NEAR(r.values[1].value, 0.08, 1e-12);
  EXPECT_NEAR(r.values[1].violation, 0.6, 1e-12);
  EXPECT_NE(r.values[1].detail.find("My"), std::string::npos);
  EXPECT_NEAR(r.total_violation, 1.6, 1e-12);
  // A failed evaluation has no trim: only the structural constraints are reported.
  EXPECT_TRUE(study::evaluateConstraints(spec, base, study::DesignResult{}, ref).values.empty());
}

TEST(DesignConstraints, FeasibleDesignsRankFirstAndInfeasibleOnesByTheirViolation) {
  study::ConstraintReport feasible, slightly, badly;
  slightly.total_violation = 0.01;
  badly.total_violation = 2.0;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(study::constrainedFitness(0.8, feasible), 0.8);
  EXPECT_LT(study::constrainedFitness(50.0, feasible), study::constrainedFitness(0.1, slightly));
  EXPECT_LT(study::constrainedFitness(0.9, slightly), study::constrainedFitness(0.1, badly));
  EXPECT_LT(study::constrainedFitness(0.9, badly), inf);  // still better than a failed design
  EXPECT_EQ(study::constrainedFitness(inf, slightly), inf);
  EXPECT_FALSE(optim::isFeasibleFitness(study::constrainedFitness(0.1, slightly)));
  EXPECT_TRUE(optim::isFeasibleFitness(0.1));
  EXPECT_FALSE(optim::isFeasibleFitness(inf));
}

TEST(DesignConstraints, SettingsOutOfRangeAreRefusedWithTheirKey) {
  const auto keyOf = [](const study::ConstraintsSpec& spec) {
    try {
      study::validateConstraints(spec, "case.study.json");
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "case.study.json");
      return e.key();
    }
    return std::string("(accepted)");
  };
  study::ConstraintsSpec spec;
  EXPECT_EQ(keyOf(spec), "(accepted)");
  spec.frequency_placement = study::FrequencyPlacementSpec{};
  spec.frequency_placement->margin_per_rev = 0.6;
  EXPECT_EQ(keyOf(spec), "constraints.frequency_placement.margin_per_rev");
  spec.frequency_placement = study::FrequencyPlacementSpec{};
  spec.frequency_placement->speed_max = 1.05;  // a range with one speed
  EXPECT_EQ(keyOf(spec), "constraints.frequency_placement.speeds");
  spec.frequency_placement = study::FrequencyPlacementSpec{};
  spec.frequency_placement->exclude = {"flapping 1"};
  EXPECT_EQ(keyOf(spec), "constraints.frequency_placement.exclude");
  spec.frequency_placement.reset();
  spec.blade_mass = study::FractionBoundsSpec{1.1, 0.9};
  EXPECT_EQ(keyOf(spec), "constraints.blade_mass.max_fraction");
  spec.blade_mass.reset();
  spec.collective = study::CollectiveBoundsSpec{10.0, 4.0};
  EXPECT_EQ(keyOf(spec), "constraints.collective.lower_deg");
}

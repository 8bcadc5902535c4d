// A constrained study (study/design_constraints.hpp; docs/validation.md item 27) run by the
// paper's GA and by CMA-ES: every candidate that violates the constraint ranks behind every one
// that meets it (feasibility first, the same rule for both optimizers), each candidate's
// constraint values come with its generation, and the run's best meets the constraint. The
// constraint (blade mass at least the baseline's) cuts the paper's mass bounds in half, so both
// kinds of candidate occur.
#include <gtest/gtest.h>

#include "rotorstudio/optim/genetic_operators.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "support/source_resources.hpp"

using namespace rotorstudio;

namespace {

// Case II reduced to flap stiffness and mass, quasi-steady airloads, the blade at least as
// heavy as the baseline.
study::StudySpec massConstrainedStudy(optim::OptimizerKind kind) {
  study::StudySpec s = study::presetStudy(2, test::findSourceResource);
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.variables[1].active = false;
  s.variables[2].active = false;
  s.constraints.blade_mass = study::FractionBoundsSpec{1.0, 0.0};
  s.ga.population = 6;
  s.ga.generations = 2;
  s.ga.seed = 3;
  s.threads = 2;
  if (kind != optim::OptimizerKind::PaperGa)
    study::switchOptimizer(s, kind);
  s.ga.generations = 2;
  return s;
}

}  // namespace

class ConstrainedStudy : public ::testing::TestWithParam<optim::OptimizerKind> {};

TEST_P(ConstrainedStudy, InfeasibleCandidatesRankBehindFeasibleOnesAndTheBestIsFeasible) {
  const study::StudySpec spec = massConstrainedStudy(GetParam());
  study::StudyRunner runner(spec);
  const double baseline_mass = spec.baseline().mass;
  const study::StudyResult r = runner.run();
  int feasible = 0, infeasible = 0;
  for (const study::StudyProgress& p : r.history) {
    ASSERT_EQ(p.constraints.size(), p.batch.size()) << p.generation;
    for (std::size_t i = 0; i < p.batch.size(); ++i) {
      ASSERT_EQ(p.constraints[i].values.size(), 1u);
      const bool heavy_enough = p.batch[i].design.mass >= baseline_mass * (1.0 - 1e-12);
      EXPECT_EQ(p.constraints[i].feasible(), heavy_enough) << p.batch[i].design.mass;
    }
    for (std::size_t i = 0; i < p.report.population.size(); ++i) {
      const double mass = runner.space().design(p.report.population[i]).mass;
      const bool heavy_enough = mass >= baseline_mass * (1.0 - 1e-12);
      EXPECT_EQ(optim::isFeasibleFitness(p.report.fitness[i]), heavy_enough) << mass;
      (heavy_enough ? feasible : infeasible)++;
    }
    EXPECT_TRUE(p.best_constraints.feasible()) << p.generation;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(infeasible, 0);
  EXPECT_GE(r.best.design.mass, baseline_mass * (1.0 - 1e-12));
  EXPECT_TRUE(r.best_constraints.feasible());
  EXPECT_LE(r.best_objective, r.baseline_objective);  // the baseline is feasible and competes
  EXPECT_LT(r.best_objective, optim::kInfeasibleFitness);
}

INSTANTIATE_TEST_SUITE_P(Optimizers, ConstrainedStudy,
                         ::testing::Values(optim::OptimizerKind::PaperGa,
                                           optim::OptimizerKind::Cmaes),
                         [](const auto& param_info) {
                           return param_info.param == optim::OptimizerKind::PaperGa ? "PaperGa"
                                                                                    : "Cmaes";
                         });

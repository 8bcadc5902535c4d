// A pareto objective's vector (pareto_objectives.hpp): every entry over the baseline's value (the
// baseline is 1 on each), the mass over the baseline's, a failure +infinity on every entry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/pareto_objectives.hpp"

using namespace rotorstudio;

namespace {

study::DesignResult result(const loads::LoadVector& normalized, double mass) {
  study::DesignResult r;
  r.design = {1.0, 2.0, 3.0, mass};
  r.converged = true;
  r.normalized = normalized;
  return r;
}

study::ObjectiveSpec pareto(std::vector<std::size_t> names) {
  study::ObjectiveSpec o;
  o.kind = study::ObjectiveKind::Pareto;
  o.pareto = std::move(names);
  return o;
}

}  // namespace

TEST(ParetoObjectives, AreNormalisedByTheBaseline) {
  const study::DesignResult baseline = result({0.1, 0.2, 0.4, 0.3, 0.5, 0.6}, 2.0);
  const study::DesignResult r = result({0.05, 0.2, 0.2, 0.6, 0.25, 0.6}, 2.5);
  // Fz, My, mass, minmax, euclidean
  const study::ObjectiveSpec o = pareto({2, 4, 8, 7, 6});
  const std::vector<double> one = study::paretoObjectives(baseline, o, baseline);
  for (const double v : one)
    EXPECT_DOUBLE_EQ(v, 1.0);
  const std::vector<double> f = study::paretoObjectives(r, o, baseline);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_DOUBLE_EQ(f[0], 0.5);
  EXPECT_DOUBLE_EQ(f[1], 0.5);
  EXPECT_DOUBLE_EQ(f[2], 1.25);
  EXPECT_DOUBLE_EQ(f[3], 2.0);  // Mx doubled
  const double euclid = std::hypot(0.05, 0.2, 0.2) + std::hypot(0.6, 0.25, 0.6);
  const double euclid_b = std::hypot(0.1, 0.2, 0.4) + std::hypot(0.3, 0.5, 0.6);
  EXPECT_DOUBLE_EQ(f[4], euclid / euclid_b);
  EXPECT_DOUBLE_EQ(study::objectiveOf(r, o, baseline), 0.5);  // the first objective
  EXPECT_THROW(study::objectiveOf(r, o, baseline.normalized), std::invalid_argument);
  study::DesignResult failed = r;
  failed.converged = false;
  for (const double v : study::paretoObjectives(failed, o, baseline))
    EXPECT_EQ(v, std::numeric_limits<double>::infinity());
  EXPECT_EQ(study::paretoObjectiveLabel(2), "Fz 4/rev / baseline");
  EXPECT_EQ(study::paretoObjectiveLabel(8), "mass / baseline");
}

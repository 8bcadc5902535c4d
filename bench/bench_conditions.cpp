// A study candidate over one and three flight conditions (case II's min-max objective, linear
// inflow, unsteady aerodynamics, one thread): what one more condition costs a candidate. Each
// iteration evaluates a new design near the baseline (a GA's next candidate), every condition
// warm-started from its own baseline. The three conditions are those of the shipped preset
// case2_constrained: mu 0.15, 0.3 and 0.35. The bound: three at most 3 times one.
#include <benchmark/benchmark.h>

#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"

namespace {

using namespace rotorstudio;

study::StudySpec caseTwo(bool three_conditions) {
  study::StudySpec s = study::presetStudy(2, resources::find);
  s.threads = 1;
  if (three_conditions) {
    const double ct = s.rotor.flight.ct_over_sigma;
    s.conditions = {{0.3, ct, 1.0}, {0.15, ct, 1.0}, {0.35, ct, 1.0}};
  }
  return s;
}

void BM_ConditionsCandidate(benchmark::State& state) {
  study::StudyRunner runner(caseTwo(state.range(0) == 3));
  runner.baseline();  // every condition's, outside the timing
  model::DesignVector x = runner.study().baseline();
  double objective = 0.0;
  for (auto _ : state) {
    x.EIz *= 1.001;  // a new design each time: no cache hit
    objective = runner.objective(x);
    if (!(objective < 1e6))
      state.SkipWithError("the candidate failed");
  }
  state.counters["conditions"] = static_cast<double>(state.range(0));
  state.counters["objective"] = objective;
}
BENCHMARK(BM_ConditionsCandidate)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

// The full aeroelastic evaluation of the baseline (the speed target: median <= 50 ms,
// unsteady aerodynamics, linear inflow, propulsive trim, one thread), and the re-evaluation of a
// nearby design. Figures and the profile are in docs/performance.md.
#include <benchmark/benchmark.h>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "rotorstudio/resources.hpp"

namespace {

using namespace rotorstudio;

model::RotorSpec baseline(model::Aerodynamics aerodynamics) {
  auto rotor = model::parseRotor(*resources::find("rotors/bo105-like.rotor.json"), "preset");
  rotor.analysis.aerodynamics = aerodynamics;
  return rotor;
}

void BM_BaselineEvaluation(benchmark::State& state) {
  const auto rotor =
      baseline(state.range(0) ? model::Aerodynamics::Unsteady : model::Aerodynamics::QuasiSteady);
  int trim_iterations = 0, solves = 0;
  for (auto _ : state) {
    const auto e = aeroelastic::evaluateRotor(rotor);
    if (!e.converged)
      state.SkipWithError(e.failure.c_str());
    trim_iterations = e.trim_iterations;
    solves = e.response_solves;
  }
  state.counters["trim_iterations"] = trim_iterations;
  state.counters["response_solves"] = solves;
}
BENCHMARK(BM_BaselineEvaluation)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same evaluation (unsteady aerodynamics) with the Floquet analysis of its trimmed response
// (EvaluationOptions::stability; docs/model.md section 4): its cost is the difference from
// BM_BaselineEvaluation/1.
void BM_BaselineStability(benchmark::State& state) {
  const auto rotor = baseline(model::Aerodynamics::Unsteady);
  aeroelastic::EvaluationOptions options;
  options.stability = true;
  std::size_t modes = 0;
  for (auto _ : state) {
    const auto e = aeroelastic::evaluateRotor(rotor, options);
    if (!e.converged || !e.stability || !e.stability->failure.empty())
      state.SkipWithError("the baseline's stability was not analysed");
    else
      modes = e.stability->floquet.modes.size();
  }
  state.counters["floquet_modes"] = static_cast<double>(modes);
}
BENCHMARK(BM_BaselineStability)->Unit(benchmark::kMillisecond)->Iterations(3);

// The free-wake baseline (the target: at most 1.0 s on one thread): unsteady aerodynamics,
// the wake coupled with the trim at the rotor file's default discretisation; Arg = threads of
// the Biot-Savart sums.
void BM_FreeWakeEvaluation(benchmark::State& state) {
  auto rotor = baseline(model::Aerodynamics::Unsteady);
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  numerics::ThreadPool pool(static_cast<std::size_t>(state.range(0)));
  aeroelastic::EvaluationOptions options;
  options.pool = &pool;
  int couplings = 0, solves = 0;
  for (auto _ : state) {
    const auto e = aeroelastic::evaluateRotor(rotor, options);
    if (!e.converged)
      state.SkipWithError(e.failure.c_str());
    couplings = e.wake.couplings;
    solves = e.response_solves;
  }
  state.counters["wake_couplings"] = couplings;
  state.counters["response_solves"] = solves;
}
BENCHMARK(BM_FreeWakeEvaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

// A design 5 % stiffer in lag, warm-started from the baseline's evaluation (Arg 1) or not (0),
// with the preset's linear inflow (BM_NearbyDesign) or the free wake (BM_NearbyFreeWakeDesign,
// one thread): a GA's next candidate of case I/II and of case III.
void evaluateNearbyDesign(benchmark::State& state, model::InflowKind inflow) {
  auto base = baseline(model::Aerodynamics::Unsteady);
  base.analysis.inflow = inflow;
  aeroelastic::EvaluationOptions options;
  if (state.range(0))
    options.warm_start = aeroelastic::evaluateRotor(base).warm_start;
  auto x = model::baselineDesign(base);
  x.EIz *= 1.05;
  const auto rotor = model::applyDesign(base, x, "bench");
  int solves = 0, couplings = 0;
  for (auto _ : state) {
    const auto e = aeroelastic::evaluateRotor(rotor, options);
    if (!e.converged)
      state.SkipWithError(e.failure.c_str());
    solves = e.response_solves;
    couplings = e.wake.couplings;
  }
  state.counters["response_solves"] = solves;
  if (inflow == model::InflowKind::FreeWake)
    state.counters["wake_couplings"] = couplings;
}
void BM_NearbyDesign(benchmark::State& state) {
  evaluateNearbyDesign(state, model::InflowKind::Linear);
}
BENCHMARK(BM_NearbyDesign)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
void BM_NearbyFreeWakeDesign(benchmark::State& state) {
  evaluateNearbyDesign(state, model::InflowKind::FreeWake);
}
BENCHMARK(BM_NearbyFreeWakeDesign)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

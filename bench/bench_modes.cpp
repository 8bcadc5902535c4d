// Cost of the structural model: the modes of the baseline rotor (static equilibrium + tangent
// assembly + generalised eigenproblem), and one evaluation of the nonlinear force vector with
// and without its tangents (what the response solver calls at every time point).
#include <benchmark/benchmark.h>

#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/structure/modes.hpp"

namespace {

rotorstudio::model::RotorSpec baseline(int elements) {
  auto rotor = rotorstudio::model::parseRotor(
      *rotorstudio::resources::find("rotors/bo105-like.rotor.json"), "preset");
  rotor.analysis.elements = elements;
  return rotor;
}

void BM_BaselineModes(benchmark::State& state) {
  const auto rotor = baseline(static_cast<int>(state.range(0)));
  const rotorstudio::structure::BladeModel blade(rotor);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rotorstudio::structure::computeModes(blade, 8));
  }
}
BENCHMARK(BM_BaselineModes)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_ForceVector(benchmark::State& state) {
  const auto rotor = baseline(10);
  const rotorstudio::structure::BladeModel blade(rotor);
  const auto n = blade.dofCount();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.01), qd = q, qdd = q;
  const bool tangents = state.range(0) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(blade.evaluate(q, qd, qdd, {}, tangents));
  }
}
BENCHMARK(BM_ForceVector)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The axial force alone (0) and with its two trajectory rates by jets (1), the axial
// condensation of every residual.
void BM_AxialForce(benchmark::State& state) {
  const auto rotor = baseline(10);
  const rotorstudio::structure::BladeModel blade(rotor);
  const auto n = blade.dofCount();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.01), qd = q, qdd = q;
  for (auto _ : state) {
    if (state.range(0) == 0)
      benchmark::DoNotOptimize(blade.axialForce(q, {}));
    else
      benchmark::DoNotOptimize(blade.axialForceRates(q, qd, qdd, {}));
  }
}
BENCHMARK(BM_AxialForce)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same rates from the reduced axial force on the static state plus 9 modes (what the
// evaluation uses since engine 0.3.4).
void BM_ReducedAxialForce(benchmark::State& state) {
  const auto rotor = baseline(10);
  const rotorstudio::structure::BladeModel blade(rotor);
  const auto basis = rotorstudio::structure::computeModes(blade, 9);
  Eigen::MatrixXd phi(blade.dofCount(), static_cast<Eigen::Index>(basis.modes.size()));
  for (std::size_t k = 0; k < basis.modes.size(); ++k)
    phi.col(static_cast<Eigen::Index>(k)) = basis.modes[k].shape;
  const auto reduced = blade.reducedAxialForce(basis.static_state, phi);
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(phi.cols(), 0.01), pd = p, pdd = p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reduced.rates(p, pd, pdd, {}));
  }
}
BENCHMARK(BM_ReducedAxialForce)->Unit(benchmark::kMicrosecond);

}  // namespace

// Studies over MPI ranks (docs/cluster.md; figures in docs/performance.md, "MPI"). An MPI
// program: started plainly (as `./dev bench` does) it starts itself again under
// `mpirun -n 2 --bind-to none`; rank 1 serves candidates, rank 0 runs the benchmarks:
// - BM_MpiRoundTrip: one candidate sent to the worker and its result back, for a design the
//   model refuses at once (a negative stiffness): the message round trip, polls included.
// - BM_CaseThreeGaEfficiency: a case-III GA run (free wake, min-max; population 20, 5
//   generations: about 140 computed candidates) in one process on one thread, then on two
//   ranks of one thread each; the parallel efficiency T1 / (2 T2), and the runs' equality.
// After them, rank 0 prints the model of the scaling against ranks (the speed-up of a run's
// generations under dynamic scheduling, from the case-III candidates' measured costs) for
// populations 20, 100 and 500, and that of an asynchronous (steady-state) GA.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "rotorstudio/distributed/mpi_distributor.hpp"
#include "rotorstudio/distributed/mpi_job.hpp"
#include "rotorstudio/distributed/mpi_worker.hpp"
#include "rotorstudio/numerics/heap_retention.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"

using namespace rotorstudio;

namespace {

std::unique_ptr<distributed::MpiCandidateDistributor> g_distributor;
// The case-III run's computed candidates: their costs (s) and how many each generation computed.
std::vector<double> g_costs;
std::vector<std::size_t> g_new_per_generation;

study::StudySpec caseThree() {
  study::StudySpec s = study::presetStudy(3, resources::find);
  s.ga.population = 20;
  s.ga.generations = 5;
  s.threads = 1;
  return s;
}

void BM_MpiRoundTrip(benchmark::State& state) {
  study::StudySpec s = caseThree();
  s.rotor.analysis.inflow = model::InflowKind::Linear;  // the worker's baseline: quick
  const std::string key = study::modelKey(s.rotor);
  g_distributor->setEvaluateHere(false);
  g_distributor->prepare(s, key);
  const std::vector<model::DesignVector> refused = {{-1.0, 0.0268, 0.00615, 1.0}};
  const study::CandidateDistributor::LocalEvaluation none = [](const model::DesignVector&) {
    return std::optional<study::DesignResult>();
  };
  for (auto _ : state) {
    const auto r = g_distributor->evaluate(s, key, refused, none, {});
    if (!r[0] || r[0]->converged) {
      state.SkipWithError("the refused design did not come back failed");
      break;
    }
  }
  g_distributor->setEvaluateHere(true);
}
BENCHMARK(BM_MpiRoundTrip)->Unit(benchmark::kMicrosecond);

double secondsOf(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_CaseThreeGaEfficiency(benchmark::State& state) {
  for (auto _ : state) {
    study::StudyResult serial, distributed;
    std::shared_ptr<study::EvaluationCache> cache;
    const double t1 = secondsOf([&] {
      study::StudyRunner runner(caseThree());
      serial = runner.run();
      cache = runner.cache();
    });
    const double t2 = secondsOf([&] {
      study::StudyRunner runner(caseThree());
      runner.distributeWith(std::shared_ptr<study::CandidateDistributor>(
          g_distributor.get(), [](study::CandidateDistributor*) {}));  // not owned
      distributed = runner.run();
    });
    state.SetIterationTime(t1 + t2);
    if (distributed.best.design != serial.best.design ||
        distributed.best_objective != serial.best_objective) {
      state.SkipWithError("the two-rank run differs from the single process's");
      break;
    }
    state.counters["computed"] = static_cast<double>(serial.computed);
    state.counters["one_process_s"] = t1;
    state.counters["two_ranks_s"] = t2;
    state.counters["efficiency"] = t1 / (2.0 * t2);
    // The candidates' costs, generation by generation, for the scaling model.
    g_costs.clear();
    g_new_per_generation.clear();
    std::vector<model::DesignVector> seen = {serial.baseline.design};
    for (const study::StudyProgress& p : serial.history) {
      std::size_t fresh = 0;
      for (const study::DesignResult& r : p.batch) {
        if (std::find(seen.begin(), seen.end(), r.design) != seen.end())
          continue;
        seen.push_back(r.design);
        g_costs.push_back(r.wall_ms / 1000.0);
        ++fresh;
      }
      g_new_per_generation.push_back(fresh);
    }
  }
}
BENCHMARK(BM_CaseThreeGaEfficiency)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// The time of one generation's batch on `ranks` evaluators, handed out in order to the first
// one free (what MpiCandidateDistributor does).
double makespan(const std::vector<double>& batch, int ranks) {
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int r = 0; r < ranks; ++r)
    free_at.push(0.0);
  double end = 0.0;
  for (const double c : batch) {
    const double start = free_at.top();
    free_at.pop();
    free_at.push(start + c);
    end = std::max(end, start + c);
  }
  return end;
}

// The speed-up of a GA of `population` over `ranks` evaluators, its batches drawn from the
// measured costs (as many new candidates per individual as the measured run computed).
void printScalingModel() {
  if (g_costs.empty() || g_new_per_generation.size() < 2)
    return;
  std::size_t later = 0;
  for (std::size_t g = 1; g < g_new_per_generation.size(); ++g)
    later += g_new_per_generation[g];
  const double new_per_individual =
      static_cast<double>(later) / (20.0 * static_cast<double>(g_new_per_generation.size() - 1));
  double mean = 0.0;
  for (const double c : g_costs)
    mean += c;
  mean /= static_cast<double>(g_costs.size());
  std::printf(
      "\nScaling model (case III, %zu measured candidates, mean %.3f s; %.2f new "
      "candidates per individual per generation):\n",
      g_costs.size(), mean, new_per_individual);
  std::printf("| ranks | population 20 | population 100 | population 500 |\n|---|---|---|---|\n");
  std::mt19937_64 draw(7);
  std::uniform_int_distribution<std::size_t> pick(0, g_costs.size() - 1);
  for (const int ranks : {1, 2, 4, 8, 16, 32, 64, 128, 256}) {
    std::printf("| %d |", ranks);
    for (const int population : {20, 100, 500}) {
      const auto batch_size = static_cast<std::size_t>(new_per_individual * population + 0.5);
      double serial = 0.0, parallel = 0.0;
      for (int generation = 0; generation < 50; ++generation) {
        std::vector<double> batch(batch_size);
        for (double& c : batch)
          c = g_costs[pick(draw)];
        for (const double c : batch)
          serial += c;
        parallel += makespan(batch, ranks);
      }
      std::printf(" %.1f (batch %zu) |", serial / parallel, batch_size);
    }
    std::printf("\n");
  }
  std::printf(
      "An asynchronous (steady-state) GA has no generation barrier: the speed-up is "
      "the ranks' number until they outnumber the candidates in flight.\n");
}

}  // namespace

int main(int argc, char** argv) {
  numerics::retainFreedHeap();
  if (!distributed::MpiJob::launchedByMpi()) {  // started plainly: again, under mpirun
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    std::vector<char*> args = {const_cast<char*>(ROTORSTUDIO_MPIEXEC), const_cast<char*>("-n"),
                               const_cast<char*>("2"), const_cast<char*>("--bind-to"),
                               const_cast<char*>("none")};
    for (int i = 0; i < argc; ++i)
      args.push_back(argv[i]);
    args.push_back(nullptr);
    ::execv(ROTORSTUDIO_MPIEXEC, args.data());
    std::perror("bench_mpi: cannot start mpirun");
    return 1;
  }
  distributed::MpiJob job(argc, argv);
  if (job.size() != 2) {
    if (job.rank() == 0)
      std::fprintf(stderr, "bench_mpi: run it on 2 ranks (mpirun -n 2), not %d\n", job.size());
    return 2;
  }
  if (job.rank() > 0) {
    distributed::serveCandidates();
    return 0;
  }
  g_distributor = std::make_unique<distributed::MpiCandidateDistributor>(2);
  benchmark::Initialize(&argc, argv);
  if (!benchmark::ReportUnrecognizedArguments(argc, argv))
    benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printScalingModel();
  g_distributor.reset();  // ends the worker's service
  return 0;
}

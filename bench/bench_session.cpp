// The cost of writing one generation to a study session: one transaction with the
// generation's row, its 20 individuals and the 60 evaluations of its batch (a default run's
// generation), against the 60 evaluations it records (about 0.5 s each, CHANGELOG.md, 0.2.0).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/resources.hpp"

namespace {

using namespace rotorstudio;

study::StudyProgress generation(int g) {
  study::StudyProgress p;
  p.generation = g;
  p.best_objective = 0.8;
  p.mean_objective = 0.9;
  p.worst_objective = 1.2;
  p.evaluations = static_cast<std::size_t>(20 + 60 * g);
  p.report.best_genome = {0.011, 0.025, 0.006, 1.05};
  for (int i = 0; i < 20; ++i) {
    p.report.population.push_back({0.011 + 1e-5 * i, 0.025, 0.006, 1.05});
    p.report.fitness.push_back(0.8 + 0.01 * i);
  }
  for (int i = 0; i < 60; ++i) {
    study::DesignResult r;
    r.design = {0.01 + 1e-6 * (g * 60 + i), 0.025, 0.006, 1.0};
    r.converged = true;
    r.normalized = {0.006, 0.006, 0.006, 0.027, 0.028, 0.017};
    p.batch.push_back(r);
  }
  p.best = p.batch.front();
  return p;
}

void BM_RecordGeneration(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("rotorstudio-bench-" + std::to_string(::getpid()) + ".rotorstudy");
  std::filesystem::remove(path);
  study::StudySpec spec;
  spec.name = "bench";
  spec.rotor = model::parseRotor(*resources::find("rotors/bo105-like.rotor.json"), "preset");
  spec.variables = study::paperBounds(spec.baseline());
  {
    auto session = database::Session::create(path, spec);
    const long long run = session.beginRun(spec, "0123456789abcdef");
    int g = 0;
    for (auto _ : state)
      session.recordGeneration(run, generation(g++));
  }
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(path.string() + suffix);
}
BENCHMARK(BM_RecordGeneration)->Unit(benchmark::kMillisecond);

}  // namespace

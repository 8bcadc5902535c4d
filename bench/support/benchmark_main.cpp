// The benchmarks' main: Google Benchmark's, after the allocator setting of the programs that run
// evaluations (numerics/heap_retention.hpp), so that the figures are those of rotorstudio and
// rotorstudio-cli.
#include <benchmark/benchmark.h>

#include "rotorstudio/numerics/heap_retention.hpp"

int main(int argc, char** argv) {
  rotorstudio::numerics::retainFreedHeap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

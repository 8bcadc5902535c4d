#pragma once
// The single-objective optimizers of pagmo2 (CMA-ES and self-adaptive differential evolution)
// beside the paper's GA, on the same interface: a box of real variables, one batch call per
// generation (the project's batch evaluator: cache, threads, warm starts), a GenerationReport per
// generation and a GaResult at the end (genetic_algorithm.hpp).
//
// Generation 0 is `population` genomes: `initial_genomes` first, then genomes uniform within the
// bounds from Rng::stream(seed, 0, j), as the GA draws them, evaluated in one batch. Each later
// generation is one generation of the pagmo algorithm (CMA-ES: `population` new samples,
// non-elitist; SaDE: one trial per member, a member replaced by a trial at least as fit) over
// the unit box mapped linearly onto the bounds. pagmo evaluates a generation's candidates one by
// one; to evaluate them as one batch, the generation is first dry-run on a copy of the
// algorithm's state (its candidates are drawn before any of them is evaluated, so the copy asks
// for exactly the same points), the asked points are evaluated in one batch, and the generation
// is then run on the real state with the batch's fitness served back. A point the real run asks
// for that the dry run did not (none for these two algorithms) is evaluated alone. pagmo's
// multi-objective NSGA-II runs through the same machinery (nsga2.hpp).
//
// Determinism: a run depends only on the bounds, the settings and the fitness values, never on
// the evaluation order or the threads. pagmo draws from std::mt19937 through the standard
// library's distributions, so runs are bit-identical for one build and standard library (the
// paper's GA is bit-identical across compilers as well).
// Resume: the state lives inside the pagmo algorithm and cannot be rebuilt from a report; a run
// is continued by replay (the same settings with every stored evaluation served from a cache),
// which gives the uninterrupted run exactly.
// Restart: when a generation's population has collapsed (PagmoSettings::restart_tolerance), the
// next generation is a new population uniform within the bounds from Rng::stream(seed,
// generation, j), evaluated as one batch, with a new pagmo state: the rest of the budget searches
// afresh instead of sampling one point (case II's seed 3 collapsed in a local basin at J = 0.93),
// and with a larger population each time (PagmoSettings::restart_growth, IPOP), which searches
// more widely (case II's seed 3 collapsed again at J = 0.8428 with restarts of the same size).
// Best: report.best_genome and best_fitness are the best candidate ever evaluated (the first on
// a tie), mean and worst are over the current population. Termination, stop and failures are as
// for the GA (Completed after `generations`, Stalled after `stall_generations` without
// improvement of the best, Stopped with the last complete generation).
#include <array>
#include <stop_token>

#include "rotorstudio/optim/genetic_algorithm.hpp"

namespace rotorstudio::optim {

enum class OptimizerKind { PaperGa, Cmaes, De, Nsga2 };
inline constexpr std::array<const char*, 4> kOptimizerNames = {"paper_ga", "cmaes", "de", "nsga2"};

// NSGA-II's variation operators (Deb et al. 2002; pagmo::nsga2's defaults): simulated binary
// crossover with probability cr in [0, 1) and distribution index eta_c in [1, 100], polynomial
// mutation with probability m in [0, 1] per variable and distribution index eta_m in [1, 100].
struct Nsga2Settings {
  double cr = 0.95;
  double eta_c = 10.0;
  double m = 0.01;
  double eta_m = 50.0;
  bool operator==(const Nsga2Settings&) const = default;
};

// The settings the pagmo optimizers add to GaSettings' population, generations,
// stall_generations, seed and initial_genomes (the GA's operator settings are not used).
struct PagmoSettings {
  double sigma0 = 0.3;  // CMA-ES: the initial step size, a fraction of each variable's range
  int de_variant = 2;   // SaDE: pagmo's mutation variant 1..18 (2: rand/1/exp)
  // A restart once the population has collapsed: all its members finite and their fitness spread
  // (worst - best) at most this times |best|. 0: never.
  double restart_tolerance = 1e-4;
  // Each restart's population is this many times the last one's (2: IPOP, Auger & Hansen 2005),
  // within the run's budget of (generations + 1) x population evaluations; 1: the same size.
  int restart_growth = 2;
  Nsga2Settings nsga2{};  // NSGA-II only
  bool operator==(const PagmoSettings&) const = default;
};

// Throws std::invalid_argument ("optimizer settings: FIELD: PROBLEM (got VALUE)") unless `kind`
// is a pagmo optimizer, population >= 5 (CMA-ES), >= 7 (SaDE) or >= 8 and a multiple of 4
// (NSGA-II), generations >= 0, stall_generations >= 0, fewer initial_genomes than population,
// sigma0 in (0, 1], restart_tolerance finite and >= 0, de_variant in [1, 18], and the NSGA-II
// settings in their ranges.
void validatePagmoSettings(OptimizerKind kind, const GaSettings& common,
                           const PagmoSettings& settings);

// One run of CMA-ES or SaDE (validates bounds and settings: std::invalid_argument; NSGA-II is
// refused: it runs through runNsga2).
GaResult runPagmoOptimizer(OptimizerKind kind, const Bounds& bounds, const GaSettings& common,
                           const PagmoSettings& settings, const BatchEvaluator& evaluate,
                           const GenerationObserver& observe = {}, std::stop_token stop = {});

}  // namespace rotorstudio::optim

#include "rotorstudio/optim/pagmo_optimizers.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "optim/generation_steps.hpp"
#include "optim/pagmo_generation.hpp"

namespace rotorstudio::optim {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

[[noreturn]] void badSetting(const char* field, const std::string& problem,
                             const std::string& value) {
  throw std::invalid_argument(std::string("optimizer settings: ") + field + ": " + problem +
                              " (got " + value + ")");
}

struct DriverSettings {
  PagmoStepperSettings stepper;
  double restart_tolerance = 0.0;
  int restart_growth = 1;
};

// One run: generation 0 by the project's generator, then pagmo's generations.
class Driver {
 public:
  Driver(const DriverSettings& settings, const Bounds& bounds, const GaSettings& common,
         const BatchEvaluator& evaluate, const GenerationObserver& observe, std::stop_token stop)
      : settings_(settings),
        map_{bounds},
        common_(common),
        evaluate_(evaluate),
        observe_(observe),
        stop_(std::move(stop)),
        size_(static_cast<std::size_t>(common.population)),
        budget_(static_cast<std::size_t>(common.generations + 1) * size_) {}

  // Generations until `generations` or, with restarts that grow the population, until the next
  // batch would exceed the budget of (generations + 1) x population evaluations.
  GaResult run() {
    if (!initialize())
      return finish(GaStatus::Stopped);
    while (true) {
      const GenerationReport& last = result_.history.back();
      if (last.generation >= common_.generations)
        return finish(GaStatus::Completed);
      if (common_.stall_generations > 0 &&
          last.generations_without_improvement >= common_.stall_generations)
        return finish(GaStatus::Stalled);
      const bool restarting = collapsed(last);
      const std::size_t next =
          restarting ? size_ * static_cast<std::size_t>(settings_.restart_growth) : size_;
      if (settings_.restart_growth > 1 && result_.evaluations + next > budget_)
        return finish(GaStatus::Completed);
      if (stop_.stop_requested())
        return finish(GaStatus::Stopped);
      if (!(restarting ? restart(last.generation + 1, next) : advance()))
        return finish(GaStatus::Stopped);
    }
  }

 private:
  bool initialize() {
    if (stop_.stop_requested())
      return false;
    return start(0, initialGenomes(map_.bounds, common_), settings_.stepper.seed);
  }

  // Generation `generation` as a new start: `genomes` evaluated as one batch, a new pagmo state
  // from them with the generator seeded `seed`. False if a stop was requested.
  bool start(int generation, std::vector<Genome> genomes, unsigned seed) {
    std::vector<double> fitness = evaluateBatch(genomes);
    if (stop_.stop_requested())
      return false;
    PagmoStepperSettings stepper = settings_.stepper;
    stepper.seed = seed;
    stepper_ = startStepper(stepper, map_, genomes, vectors(fitness));
    considerBest(genomes, fitness);
    const int failed = countFailures(fitness);
    record(generation, std::move(genomes), std::move(fitness), failed);
    return true;
  }

  // Whether the population of `last` has collapsed: every member finite and the spread of their
  // fitness (worst - best) at most restart_tolerance times the best's magnitude.
  bool collapsed(const GenerationReport& last) const {
    if (settings_.restart_tolerance <= 0.0 || last.failed > 0 || last.fitness.empty())
      return false;
    const auto [low, high] = std::minmax_element(last.fitness.begin(), last.fitness.end());
    return *high - *low <= settings_.restart_tolerance * std::max(std::abs(*low), 1e-300);
  }

  // A restart as generation `generation`: a new population of `n` uniform within the bounds from
  // Rng::stream(seed, generation, j), evaluated as one batch, and a new pagmo state (its seed
  // offset by the generation); the best so far is kept. False if a stop was requested.
  bool restart(int generation, std::size_t n) {
    size_ = n;
    std::vector<Genome> genomes(n);
    for (std::size_t j = 0; j < n; ++j) {
      Rng rng = Rng::stream(common_.seed, static_cast<std::uint64_t>(generation), j);
      genomes[j] = randomGenome(map_.bounds, rng);
    }
    return start(generation, std::move(genomes),
                 settings_.stepper.seed + 7919u * static_cast<unsigned>(generation));
  }

  // One pagmo generation through one batch; false if a stop was requested.
  bool advance() {
    const ObjectiveBatch batch = [this](const std::vector<Genome>& designs) {
      return vectors(evaluateBatch(designs));
    };
    std::optional<SteppedGeneration> step = stepThroughBatch(*stepper_, map_, batch, stop_);
    if (!step)
      return false;
    const std::vector<double> fitness = firstObjectives(step->fitness);
    considerBest(step->candidates, fitness);
    std::vector<double> member_fitness = firstObjectives(step->member_fitness);
    for (double& f : member_fitness)
      f = fitnessOrInfinity(f);
    record(result_.history.back().generation + 1, std::move(step->members),
           std::move(member_fitness), countFailures(fitness));
    return true;
  }

  std::vector<double> evaluateBatch(const std::vector<Genome>& designs) {
    return evaluateCounted(evaluate_, designs, stop_, result_.evaluations);
  }

  // Single-objective fitness as the stepper's vectors of one value (back: firstObjectives).
  static std::vector<ObjectiveVector> vectors(const std::vector<double>& fitness) {
    std::vector<ObjectiveVector> out;
    out.reserve(fitness.size());
    for (const double f : fitness)
      out.push_back({f});
    return out;
  }

  // The best candidate ever evaluated: the first strictly fitter one replaces it.
  void considerBest(const std::vector<Genome>& designs, const std::vector<double>& fitness) {
    for (std::size_t i = 0; i < designs.size(); ++i) {
      if (fitness[i] < best_fitness_ || best_genome_.empty()) {
        best_fitness_ = fitness[i];
        best_genome_ = designs[i];
      }
    }
  }

  void record(int generation, std::vector<Genome> members, std::vector<double> fitness,
              int failed_candidates) {
    GenerationReport report =
        summarizeGeneration(generation, std::move(members), std::move(fitness));
    report.best_fitness = best_fitness_;
    report.best_genome = best_genome_;
    recordGeneration(result_, std::move(report), failed_candidates, observe_);
  }

  GaResult finish(GaStatus status) {
    result_.status = status;
    return std::move(result_);
  }

  DriverSettings settings_;
  UnitMap map_;
  const GaSettings& common_;
  const BatchEvaluator& evaluate_;
  const GenerationObserver& observe_;
  std::stop_token stop_;
  std::unique_ptr<PagmoStepper> stepper_;
  std::size_t size_;          // the population's current size
  const std::size_t budget_;  // evaluations
  GaResult result_;
  Genome best_genome_;
  double best_fitness_ = kInfinity;
};

}  // namespace

void validatePagmoSettings(OptimizerKind kind, const GaSettings& common,
                           const PagmoSettings& settings) {
  if (kind == OptimizerKind::PaperGa)
    badSetting("kind", "is not a pagmo optimizer", kOptimizerNames[0]);
  const int minimum = kind == OptimizerKind::Cmaes ? 5 : kind == OptimizerKind::De ? 7 : 8;
  if (common.population < minimum)
    badSetting("population", "must be at least " + std::to_string(minimum),
               std::to_string(common.population));
  if (kind == OptimizerKind::Nsga2 && common.population % 4 != 0)
    badSetting("population", "must be a multiple of 4 for nsga2",
               std::to_string(common.population));
  if (common.generations < 0)
    badSetting("generations", "must be at least 0", std::to_string(common.generations));
  if (common.stall_generations < 0)
    badSetting("stall_generations", "must be at least 0", std::to_string(common.stall_generations));
  if (common.initial_genomes.size() >= static_cast<std::size_t>(common.population))
    badSetting("initial_genomes",
               "must be fewer than the population of " + std::to_string(common.population),
               std::to_string(common.initial_genomes.size()));
  if (!std::isfinite(settings.sigma0) || !(settings.sigma0 > 0.0) || settings.sigma0 > 1.0)
    badSetting("sigma0", "must be in (0, 1]", std::to_string(settings.sigma0));
  if (!std::isfinite(settings.restart_tolerance) || settings.restart_tolerance < 0.0)
    badSetting("restart_tolerance", "must be finite and non-negative",
               std::to_string(settings.restart_tolerance));
  if (settings.restart_growth < 1 || settings.restart_growth > 8)
    badSetting("restart_growth", "must be an integer in [1, 8]",
               std::to_string(settings.restart_growth));
  if (settings.de_variant < 1 || settings.de_variant > 18)
    badSetting("variant", "must be in [1, 18]", std::to_string(settings.de_variant));
  const Nsga2Settings& n = settings.nsga2;
  if (!(n.cr >= 0.0 && n.cr < 1.0))
    badSetting("cr", "must be in [0, 1)", std::to_string(n.cr));
  if (!(n.m >= 0.0 && n.m <= 1.0))
    badSetting("m", "must be in [0, 1]", std::to_string(n.m));
  if (!(n.eta_c >= 1.0 && n.eta_c <= 100.0))
    badSetting("eta_c", "must be in [1, 100]", std::to_string(n.eta_c));
  if (!(n.eta_m >= 1.0 && n.eta_m <= 100.0))
    badSetting("eta_m", "must be in [1, 100]", std::to_string(n.eta_m));
}

GaResult runPagmoOptimizer(OptimizerKind kind, const Bounds& bounds, const GaSettings& common,
                           const PagmoSettings& settings, const BatchEvaluator& evaluate,
                           const GenerationObserver& observe, std::stop_token stop) {
  bounds.validate();
  validatePagmoSettings(kind, common, settings);
  if (kind == OptimizerKind::Nsga2)
    badSetting("kind", "is multi-objective (runNsga2)", kOptimizerNames[3]);
  for (const Genome& g : common.initial_genomes) {
    if (!bounds.contains(g))
      throw std::invalid_argument(
          "optimizer settings: initial_genomes: a genome outside the "
          "bounds");
  }
  DriverSettings driver_settings;
  PagmoStepperSettings& stepper = driver_settings.stepper;
  stepper.algorithm = kind == OptimizerKind::Cmaes ? PagmoAlgorithm::Cmaes : PagmoAlgorithm::Sade;
  stepper.sigma0 = settings.sigma0;
  stepper.variant = static_cast<unsigned>(settings.de_variant);
  stepper.seed = pagmoSeed(common.seed);
  driver_settings.restart_tolerance = settings.restart_tolerance;
  driver_settings.restart_growth = settings.restart_growth;
  Driver driver(driver_settings, bounds, common, evaluate, observe, std::move(stop));
  return driver.run();
}

}  // namespace rotorstudio::optim

#include "rotorstudio/optim/nsga2.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "optim/generation_steps.hpp"
#include "optim/pagmo_generation.hpp"
#include "rotorstudio/optim/pareto_front.hpp"

namespace rotorstudio::optim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class Nsga2Driver {
 public:
  Nsga2Driver(const PagmoStepperSettings& settings, const Bounds& bounds, const GaSettings& common,
              const ObjectiveBatchEvaluator& evaluate, const GenerationObserver& observe,
              std::stop_token stop)
      : settings_(settings),
        map_{bounds},
        common_(common),
        evaluate_(evaluate),
        observe_(observe),
        stop_(std::move(stop)) {}

  GaResult run() {
    if (!initialize())
      return finish(GaStatus::Stopped);
    while (result_.history.back().generation < common_.generations) {
      if (stop_.stop_requested() || !advance())
        return finish(GaStatus::Stopped);
    }
    return finish(GaStatus::Completed);
  }

 private:
  bool initialize() {
    if (stop_.stop_requested())
      return false;
    std::vector<Genome> genomes = initialGenomes(map_.bounds, common_);
    std::vector<ObjectiveVector> objectives = evaluateBatch(genomes);
    if (stop_.stop_requested())
      return false;
    stepper_ = startStepper(settings_, map_, genomes, objectives);
    const int failed = countFailures(firstObjectives(objectives));
    record(0, std::move(genomes), std::move(objectives), failed);
    return true;
  }

  bool advance() {
    const ObjectiveBatch batch = [this](const std::vector<Genome>& designs) {
      return evaluateBatch(designs);
    };
    std::optional<SteppedGeneration> step = stepThroughBatch(*stepper_, map_, batch, stop_);
    if (!step)
      return false;
    const int failed = countFailures(firstObjectives(step->fitness));
    record(result_.history.back().generation + 1, std::move(step->members),
           std::move(step->member_fitness), failed);
    return true;
  }

  // The objective vectors of a batch: a failure (an entry left empty, of the wrong length, or
  // with a NaN or +infinity) is +infinity on every objective. The batch's size is counted unless
  // a stop was requested meanwhile.
  std::vector<ObjectiveVector> evaluateBatch(const std::vector<Genome>& designs) {
    std::vector<ObjectiveVector> out(designs.size());
    if (!designs.empty())
      evaluate_(designs, out, stop_);
    for (ObjectiveVector& f : out) {
      bool good = f.size() == settings_.objectives;
      for (std::size_t i = 0; good && i < f.size(); ++i)
        good = std::isfinite(f[i]);
      if (!good)
        f.assign(settings_.objectives, kInfinity);
    }
    if (!stop_.stop_requested())
      result_.evaluations += designs.size();
    return out;
  }

  void record(int generation, std::vector<Genome> members, std::vector<ObjectiveVector> objectives,
              int failed_candidates) {
    std::vector<std::size_t> front = nonDominatedFront(objectives);
    std::vector<double> first = firstObjectives(objectives);
    GenerationReport report = summarizeGeneration(generation, std::move(members), std::move(first));
    const std::size_t best = front.empty() ? 0 : front.front();
    report.best_fitness = report.fitness[best];
    report.best_genome = report.population[best];
    report.objectives = std::move(objectives);
    report.front = std::move(front);
    recordGeneration(result_, std::move(report), failed_candidates, observe_);
  }

  GaResult finish(GaStatus status) {
    result_.status = status;
    return std::move(result_);
  }

  PagmoStepperSettings settings_;
  UnitMap map_;
  const GaSettings& common_;
  const ObjectiveBatchEvaluator& evaluate_;
  const GenerationObserver& observe_;
  std::stop_token stop_;
  std::unique_ptr<PagmoStepper> stepper_;
  GaResult result_;
};

}  // namespace

GaResult runNsga2(const Bounds& bounds, const GaSettings& common, const Nsga2Settings& settings,
                  std::size_t objectives, const ObjectiveBatchEvaluator& evaluate,
                  const GenerationObserver& observe, std::stop_token stop) {
  bounds.validate();
  PagmoSettings pagmo;
  pagmo.nsga2 = settings;
  validatePagmoSettings(OptimizerKind::Nsga2, common, pagmo);
  if (common.stall_generations != 0)
    throw std::invalid_argument(
        "optimizer settings: stall_generations: nsga2 has no stall termination (got " +
        std::to_string(common.stall_generations) + ")");
  if (objectives < 2)
    throw std::invalid_argument("optimizer settings: objectives: nsga2 needs at least 2 (got " +
                                std::to_string(objectives) + ")");
  for (const Genome& g : common.initial_genomes) {
    if (!bounds.contains(g))
      throw std::invalid_argument(
          "optimizer settings: initial_genomes: a genome outside the bounds");
  }
  PagmoStepperSettings stepper;
  stepper.algorithm = PagmoAlgorithm::Nsga2;
  stepper.cr = settings.cr;
  stepper.eta_c = settings.eta_c;
  stepper.m = settings.m;
  stepper.eta_m = settings.eta_m;
  stepper.objectives = static_cast<unsigned>(objectives);
  stepper.seed = pagmoSeed(common.seed);
  Nsga2Driver driver(stepper, bounds, common, evaluate, observe, std::move(stop));
  return driver.run();
}

}  // namespace rotorstudio::optim

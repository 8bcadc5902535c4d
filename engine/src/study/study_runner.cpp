#include "rotorstudio/study/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <span>
#include <stdexcept>

#include "rotorstudio/aeroelastic/warm_started_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "rotorstudio/optim/nsga2.hpp"
#include "rotorstudio/optim/pagmo_optimizers.hpp"
#include "rotorstudio/study/pareto_objectives.hpp"

namespace rotorstudio::study {

namespace {

// What a candidate whose evaluation was cancelled gets: failed, never cached.
DesignResult cancelledResult(const model::DesignVector& x) {
  DesignResult r;
  r.design = x;
  r.failure = "the evaluation was cancelled";
  return r;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

StudyRunner::StudyRunner(StudySpec study, std::shared_ptr<EvaluationCache> cache)
    : study_(std::move(study)),
      space_(study_),
      model_key_(study::modelKey(study_.rotor)),
      cache_(cache ? std::move(cache) : std::make_shared<EvaluationCache>()) {
  validateStudy(study_, "study");
}

aeroelastic::Evaluation StudyRunner::evaluateInDetail(const model::DesignVector& x,
                                                      std::stop_token stop,
                                                      bool keep_airloads) const {
  aeroelastic::EvaluationOptions options;
  options.keep_airloads = keep_airloads;
  options.budget = {study_.budget.response_iterations, study_.budget.wall_s, std::move(stop)};
  return aeroelastic::evaluateWarmStarted(
             model::applyDesign(study_.rotor, x, "design"), options,
             baseline_evaluation_ ? baseline_evaluation_->warm_start : nullptr)
      .evaluation;
}

const DesignResult& StudyRunner::baseline() {
  if (!baseline_) {
    // Always computed (not taken from the cache): its solution is every candidate's warm start;
    // with its sectional airloads, which a user compares designs with.
    const model::DesignVector x = study_.baseline();
    // The run's reference: from rest, no budget.
    aeroelastic::EvaluationOptions options;
    options.keep_airloads = true;
    aeroelastic::Evaluation e =
        aeroelastic::evaluateRotor(model::applyDesign(study_.rotor, x, "design"), options);
    DesignResult r = toDesignResult(x, e);
    if (!r.converged)
      throw std::runtime_error("the baseline design does not converge: " + r.failure);
    baseline_evaluation_ = std::move(e);
    cache_->insert(model_key_, r);
    baseline_ = std::move(r);
  }
  return *baseline_;
}

const aeroelastic::Evaluation& StudyRunner::baselineEvaluation() {
  baseline();
  return *baseline_evaluation_;
}

std::optional<DesignResult> StudyRunner::compute(const model::DesignVector& x,
                                                 std::stop_token stop) const {
  try {
    return toDesignResult(x, evaluateInDetail(x, std::move(stop)));
  } catch (const aeroelastic::EvaluationCancelled&) {
    return std::nullopt;  // no result: not cached, computed again when the run resumes
  } catch (const std::exception& e) {
    // A design the model refuses (InputError: a zero stiffness) or one the engine cannot solve
    // (a static equilibrium that does not converge, a singular matrix, ...): a failed candidate.
    DesignResult r;
    r.design = x;
    r.failure = e.what();
    return r;
  }
}

DesignResult StudyRunner::evaluate(const model::DesignVector& x, bool* computed,
                                   std::stop_token stop) {
  baseline();
  if (computed)
    *computed = false;
  if (auto cached = cache_->find(model_key_, x))
    return *cached;
  if (computed)
    *computed = true;
  std::optional<DesignResult> r = compute(x, std::move(stop));
  if (!r)
    return cancelledResult(x);
  cache_->insert(model_key_, *r);
  return *r;
}

std::size_t StudyRunner::computeMissing(std::span<const model::DesignVector> designs,
                                        numerics::ThreadPool& pool, std::stop_token stop) {
  std::vector<model::DesignVector> missing;
  for (const model::DesignVector& x : designs) {
    if (!cache_->contains(model_key_, x) &&
        std::find(missing.begin(), missing.end(), x) == missing.end())
      missing.push_back(x);
  }
  std::vector<std::optional<DesignResult>> results(missing.size());
  if (distributor_) {
    const CandidateDistributor::LocalEvaluation local =
        [this, &stop](const model::DesignVector& x) { return compute(x, stop); };
    results = distributor_->evaluate(study_, model_key_, missing, local, stop);
  } else {
    pool.parallelFor(0, missing.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end && !stop.stop_requested(); ++i)
        results[i] = compute(missing[i], stop);
    });
  }
  std::size_t computed = 0;
  for (const std::optional<DesignResult>& r : results) {
    if (r) {
      cache_->insert(model_key_, *r);
      ++computed;
    }
  }
  return computed;
}

StudyResult StudyRunner::run(const StudyObserver& observe, std::stop_token stop) {
  return execute(nullptr, observe, std::move(stop));
}

StudyResult StudyRunner::resume(const optim::GaResult& previous, const StudyObserver& observe,
                                std::stop_token stop) {
  return execute(&previous, observe, std::move(stop));
}

StudyResult StudyRunner::execute(const optim::GaResult* previous, const StudyObserver& observe,
                                 std::stop_token stop) {
  const auto start = std::chrono::steady_clock::now();
  if (distributor_)  // the helpers evaluate their baselines while this process does
    distributor_->prepare(study_, model_key_);
  StudyResult out;
  out.baseline = baseline();
  const loads::LoadVector& reference = out.baseline.normalized;
  out.baseline_objective = objectiveOf(out.baseline, study_.objective, out.baseline);
  out.best = out.baseline;
  out.best_objective = out.baseline_objective;

  numerics::ThreadPool pool(static_cast<std::size_t>(study_.threads));
  std::vector<DesignResult> results;  // of the current batch, one slot per candidate
  std::size_t computed = 0;
  const optim::BatchEvaluator batch = [&](std::span<const optim::Genome> designs,
                                          std::span<double> fitness, std::stop_token token) {
    std::vector<model::DesignVector> xs;
    xs.reserve(designs.size());
    for (const optim::Genome& g : designs)
      xs.push_back(space_.design(g));
    computed += computeMissing(xs, pool, token);
    results.clear();
    for (std::size_t i = 0; i < xs.size(); ++i) {
      results.push_back(cache_->find(model_key_, xs[i]).value_or(cancelledResult(xs[i])));
      fitness[i] = objectiveOf(results[i], study_.objective, out.baseline);
    }
  };
  // A pareto objective's vectors (pareto_objectives.hpp) through the same batch.
  const optim::ObjectiveBatchEvaluator objective_batch =
      [&](std::span<const optim::Genome> designs, std::span<std::vector<double>> objectives,
          std::stop_token token) {
        std::vector<double> first(designs.size());
        batch(designs, first, std::move(token));
        for (std::size_t i = 0; i < results.size(); ++i)
          objectives[i] = paretoObjectives(results[i], study_.objective, out.baseline);
      };
  const optim::GenerationObserver report = [&](const optim::GenerationReport& g) {
    StudyProgress p;
    p.generation = g.generation;
    p.best_objective = g.best_fitness;
    p.mean_objective = g.mean_fitness;
    p.worst_objective = g.worst_fitness;
    p.failed = g.failed_candidates;
    p.best = g.best_genome.empty() ? out.baseline : evaluate(space_.design(g.best_genome));
    p.reduction_percent = reductionPercent(p.best.normalized, reference);
    p.evaluations = g.evaluations;
    p.computed = computed;
    p.wall_s = secondsSince(start);
    for (const std::size_t i : g.front)
      p.front.push_back({space_.design(g.population[i]), g.objectives[i]});
    p.report = g;
    p.batch = results;
    out.history.push_back(p);
    if (observe)
      observe(p);
  };

  // The baseline starts in the initial population when it lies inside the bounds, so that the
  // run's best is never worse than the design it started from (the GA keeps its elite).
  optim::GaSettings settings = study_.ga;
  const optim::Bounds bounds = space_.bounds();
  const optim::Genome start_genome = space_.genome(study_.baseline());
  if (bounds.contains(start_genome))
    settings.initial_genomes = {start_genome};
  if (study_.optimizer == optim::OptimizerKind::PaperGa) {
    const optim::GeneticAlgorithm ga(bounds, settings);
    out.ga = previous ? ga.resume(*previous, batch, report, stop) : ga.run(batch, report, stop);
  } else if (study_.optimizer == optim::OptimizerKind::Nsga2) {
    // Replayed like the other pagmo optimizers (nsga2.hpp).
    out.ga = optim::runNsga2(bounds, settings, study_.pagmo.nsga2, study_.objective.pareto.size(),
                             objective_batch, report, stop);
  } else {
    // No state to restore from `previous`: a resume replays the run, the cache serving what the
    // previous part evaluated (pagmo_optimizers.hpp).
    out.ga = optim::runPagmoOptimizer(study_.optimizer, bounds, settings, study_.pagmo, batch,
                                      report, stop);
  }
  if (!out.ga.best_genome.empty()) {
    out.best = evaluate(space_.design(out.ga.best_genome));
    out.best_objective = objectiveOf(out.best, study_.objective, out.baseline);
  }
  if (!out.history.empty())
    out.front = out.history.back().front;
  out.reduction_percent = reductionPercent(out.best.normalized, reference);
  out.computed = computed;
  out.wall_s = secondsSince(start);
  return out;
}

}  // namespace rotorstudio::study

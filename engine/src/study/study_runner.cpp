#include "rotorstudio/study/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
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
      primary_(conditionStudy(study_, 0)),
      space_(study_),
      model_key_(study::modelKey(primary_.rotor)),
      cache_(cache ? std::move(cache) : std::make_shared<EvaluationCache>()) {
  validateStudy(study_, "study");
  for (std::size_t c = 1; c < study_.conditions.size(); ++c)
    others_.push_back(std::make_unique<StudyRunner>(conditionStudy(study_, c), cache_));
}

StudyRunner::~StudyRunner() = default;

void StudyRunner::distributeWith(std::shared_ptr<CandidateDistributor> distributor) {
  for (const auto& other : others_)
    other->distributeWith(distributor);
  distributor_ = std::move(distributor);
}

aeroelastic::Evaluation StudyRunner::evaluateInDetail(const model::DesignVector& x,
                                                      std::stop_token stop,
                                                      bool keep_airloads) const {
  aeroelastic::EvaluationOptions options;
  options.keep_airloads = keep_airloads;
  options.budget = {study_.budget.response_iterations, study_.budget.wall_s, std::move(stop)};
  return aeroelastic::evaluateWarmStarted(
             model::applyDesign(primary_.rotor, x, "design"), options,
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
        aeroelastic::evaluateRotor(model::applyDesign(primary_.rotor, x, "design"), options);
    DesignResult r = toDesignResult(x, e);
    if (!r.converged)
      throw std::runtime_error("the baseline design does not converge: " + r.failure);
    baseline_evaluation_ = std::move(e);
    constraint_reference_ = constraintReference(model::applyDesign(primary_.rotor, x, "design"), r);
    cache_->insert(model_key_, r);
    baseline_objectives_ = {objectiveOf(r, study_.objective, r)};
    for (const auto& other : others_) {
      const DesignResult& b = other->baseline();
      baseline_objectives_.push_back(objectiveOf(b, study_.objective, b));
    }
    baseline_ = std::move(r);
  }
  return *baseline_;
}

const aeroelastic::Evaluation& StudyRunner::baselineEvaluation() {
  baseline();
  return *baseline_evaluation_;
}

ConstraintReport StudyRunner::constraints(const DesignResult& r) {
  baseline();
  return constraintsAfterBaseline(r);
}

ConstraintReport StudyRunner::constraintsAfterBaseline(const DesignResult& r) const {
  if (!study_.constraints.any())
    return {};
  try {
    return evaluateConstraints(study_.constraints,
                               model::applyDesign(primary_.rotor, r.design, "design"), r,
                               *constraint_reference_);
  } catch (const std::exception&) {
    // A blade whose modes the model cannot resolve: as bad as a failed evaluation.
    ConstraintReport failed;
    failed.total_violation = std::numeric_limits<double>::infinity();
    return failed;
  }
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

double StudyRunner::combinedObjective(const DesignResult& primary) {
  baseline();
  const double first = objectiveOf(primary, study_.objective, *baseline_);
  if (others_.empty() || !(first < kFailedObjective))
    return first;  // failed (or cancelled) at the primary condition: not evaluated at the others
  std::vector<double> objectives = {first};
  for (const auto& other : others_) {
    const DesignResult r = other->evaluate(primary.design);
    objectives.push_back(objectiveOf(r, study_.objective, other->baseline()));
  }
  return combineConditions(study_, objectives, baseline_objectives_);
}

double StudyRunner::objective(const model::DesignVector& x) {
  return combinedObjective(evaluate(x));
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
    results = distributor_->evaluate(primary_, model_key_, missing, local, stop);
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
  // The other conditions' (a candidate's conditions count as one computed evaluation).
  for (const auto& other : others_)
    other->computeMissing(designs, pool, stop);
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
    distributor_->prepare(primary_, model_key_);
  StudyResult out;
  out.baseline = baseline();
  const loads::LoadVector& reference = out.baseline.normalized;
  out.baseline_objective = combinedObjective(out.baseline);
  out.best = out.baseline;
  out.best_objective = out.baseline_objective;

  numerics::ThreadPool pool(static_cast<std::size_t>(study_.threads));
  std::vector<DesignResult> results;               // of the current batch, one slot per candidate
  std::vector<ConstraintReport> reports;           // their constraints (empty without constraints)
  std::vector<ConditionResult> condition_results;  // their results at the other conditions
  std::size_t computed = 0;
  const optim::BatchEvaluator batch = [&](std::span<const optim::Genome> designs,
                                          std::span<double> fitness, std::stop_token token) {
    std::vector<model::DesignVector> xs;
    xs.reserve(designs.size());
    for (const optim::Genome& g : designs)
      xs.push_back(space_.design(g));
    computed += computeMissing(xs, pool, token);
    results.clear();
    for (const model::DesignVector& x : xs)
      results.push_back(cache_->find(model_key_, x).value_or(cancelledResult(x)));
    condition_results.clear();
    for (const auto& other : others_) {
      for (const model::DesignVector& x : xs) {
        if (auto r = cache_->find(other->model_key_, x))
          condition_results.push_back({other->model_key_, std::move(*r)});
      }
    }
    reports.assign(study_.constraints.any() ? results.size() : 0, {});
    pool.parallelFor(0, reports.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        reports[i] = constraintsAfterBaseline(results[i]);
    });
    for (std::size_t i = 0; i < results.size(); ++i) {
      const double objective = combinedObjective(results[i]);
      fitness[i] = reports.empty() ? objective : constrainedFitness(objective, reports[i]);
    }
  };
  // A pareto objective's vectors (pareto_objectives.hpp) through the same batch.
  const optim::ObjectiveBatchEvaluator objective_batch =
      [&](std::span<const optim::Genome> designs, std::span<std::vector<double>> objectives,
          std::stop_token token) {
        std::vector<double> first(designs.size());
        batch(designs, first, std::move(token));
        for (std::size_t i = 0; i < results.size(); ++i) {
          objectives[i] = paretoObjectives(results[i], study_.objective, out.baseline);
          if (!reports.empty()) {
            for (double& v : objectives[i])
              v = constrainedFitness(v, reports[i]);
          }
        }
      };
  const optim::GenerationObserver report = [&](const optim::GenerationReport& g) {
    StudyProgress p;
    p.generation = g.generation;
    p.best_objective = g.best_fitness;
    p.mean_objective = g.mean_fitness;
    p.worst_objective = g.worst_fitness;
    p.failed = g.failed_candidates;
    p.best = g.best_genome.empty() ? out.baseline : evaluate(space_.design(g.best_genome));
    p.best_constraints = constraintsAfterBaseline(p.best);
    if (!optim::isFeasibleFitness(p.best_objective) && std::isfinite(p.best_objective))
      p.best_objective = combinedObjective(p.best);  // no feasible design yet
    p.reduction_percent = reductionPercent(p.best.normalized, reference);
    p.evaluations = g.evaluations;
    p.computed = computed;
    p.wall_s = secondsSince(start);
    for (const std::size_t i : g.front)
      p.front.push_back({space_.design(g.population[i]), g.objectives[i]});
    p.report = g;
    p.batch = results;
    p.condition_results = condition_results;
    p.constraints = reports;
    for (std::size_t i = 0; i < reports.size(); ++i)
      p.infeasible += results[i].converged && !reports[i].feasible() ? 1 : 0;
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
    out.best_objective = combinedObjective(out.best);
  }
  out.best_constraints = constraintsAfterBaseline(out.best);
  if (!out.history.empty())
    out.front = out.history.back().front;
  out.reduction_percent = reductionPercent(out.best.normalized, reference);
  out.computed = computed;
  out.wall_s = secondsSince(start);
  return out;
}

}  // namespace rotorstudio::study

#pragma once
// StudyRunner: one optimization run of a study (docs/model.md sections 8-9): the baseline evaluated
// once with the run's model, then the study's optimizer (the paper's genetic algorithm,
// genetic_algorithm.hpp, a pagmo optimizer, pagmo_optimizers.hpp, or NSGA-II for a pareto
// objective, nsga2.hpp) over the study's design space, every batch of candidates evaluated in
// parallel on a thread pool.
//
// Determinism: an evaluation is a pure function of the design and the model (each candidate is
// warm-started from the baseline's solution, never from whichever candidate a thread did before;
// a warm start that fails is retried from rest), every result goes to the slot of its candidate,
// and the optimizers' draws do not depend on evaluation order: a run is bit-identical for any
// thread count.
// Cache: identical designs (bit for bit, same model) are evaluated once, within a batch too; a
// cache passed in (for example filled from a session database) serves a resumed run.
// Distribution: with a CandidateDistributor (distributeWith), a batch's designs that the cache
// does not hold are spread over other processes as well as this one's threads; the results are
// the same (candidate_distributor.hpp).
// Failures: a design whose evaluation fails (trim or response not converged, bad design, any
// exception the engine throws for it) gets an infinite objective and its reason is kept in its
// DesignResult; the run goes on. Only the baseline's failure ends a run (no objective without it).
// Budget: every candidate's evaluation within the study's EvaluationBudgetSpec (the baseline's,
// the run's reference, without it); a candidate that spends it is a failed candidate with that
// reason (not retried from rest).
// Stop: the token is checked before every evaluation and, through the evaluations' budget, at
// every response iteration of the candidates in flight, which are cancelled: their results are
// discarded (not cached), the generation is not recorded and a resumed run computes them again.
// The result is then the last complete generation (status Stopped).
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "rotorstudio/study/candidate_distributor.hpp"
#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/design_space.hpp"
#include "rotorstudio/study/evaluation_cache.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::numerics {
class ThreadPool;
}

namespace rotorstudio::study {

// A member of a pareto run's non-dominated front: its design and its objective vector (the
// study's pareto names in order, each over the baseline's value: pareto_objectives.hpp).
// A result at one of a study's other flight conditions, with the model key it is stored under.
struct ConditionResult {
  std::string model_key;
  DesignResult result;
};

struct FrontPoint {
  model::DesignVector design;
  std::vector<double> objectives;
  bool operator==(const FrontPoint&) const = default;
};

// What an observer (the CLI's progress line, the GUI's plots) gets after every generation. For a
// pareto run the objective statistics are the first objective's (best: the front's lowest; mean
// and worst over the population) and `best` is the front's member with the lowest first
// objective.
struct StudyProgress {
  int generation = 0;  // 0: the initial population
  double best_objective = 0.0, mean_objective = 0.0, worst_objective = 0.0;
  int failed = 0;      // candidates of the generation that failed
  int infeasible = 0;  // candidates of the batch that violate a constraint (evaluated ones)
  DesignResult best;   // the best design so far and its loads
  std::array<double, 6> reduction_percent{};  // of the best against the baseline
  std::size_t evaluations = 0;                // candidates sent so far (cache hits included)
  std::size_t computed = 0;                   // evaluations actually computed (not from the cache)
  double wall_s = 0.0;                        // since the run started (baseline included)
  optim::GenerationReport report;             // the GA's own report (population, fitness)
  std::vector<DesignResult> batch;  // the results of the generation's batch (what a store keeps)
  // With several flight conditions, the batch's results at the other conditions.
  std::vector<ConditionResult> condition_results;
  // With constraints, each batch entry's (else empty), and the best design's.
  std::vector<ConstraintReport> constraints;
  ConstraintReport best_constraints;
  std::vector<FrontPoint> front;  // a pareto run's front, by the first objective (else empty)
};

struct StudyResult {
  optim::GaResult ga;
  DesignResult baseline;
  double baseline_objective = 0.0;
  DesignResult best;  // the best design found (the baseline's result if nothing was evaluated)
  double best_objective = 0.0;
  std::array<double, 6> reduction_percent{};
  std::vector<StudyProgress> history;
  std::vector<FrontPoint> front;      // a pareto run's final front (else empty)
  ConstraintReport best_constraints;  // with constraints: the best design's
  std::size_t computed = 0;
  double wall_s = 0.0;
};

using StudyObserver = std::function<void(const StudyProgress&)>;

class StudyRunner {
 public:
  // Validates the study (InputError). `cache` may be shared with other runs; one is made if null.
  explicit StudyRunner(StudySpec study, std::shared_ptr<EvaluationCache> cache = nullptr);
  ~StudyRunner();
  StudyRunner(const StudyRunner&) = delete;
  StudyRunner& operator=(const StudyRunner&) = delete;

  const StudySpec& study() const { return study_; }
  const DesignSpace& space() const { return space_; }
  // The model of the study's primary condition (its rotor's own flight condition, or the first
  // of its conditions), whose results evaluate() returns and a store keeps as the run's.
  const std::string& modelKey() const { return model_key_; }
  const std::shared_ptr<EvaluationCache>& cache() const { return cache_; }
  // The runs' batches are evaluated with `distributor`'s help (none: on this process's threads).
  void distributeWith(std::shared_ptr<CandidateDistributor> distributor);

  // The baseline design's result (evaluated on first use, from rest). Throws std::runtime_error
  // when the baseline itself does not converge: no objective can be formed then.
  const DesignResult& baseline();
  // One design with the run's model (cache first; warm-started from the baseline). Never throws
  // for the design: an exception of its evaluation is a failed result with the exception's
  // message as its reason. `computed`, if given, says whether it was evaluated now rather than
  // served by the cache. A stop requested on `stop` during the evaluation cancels it: the
  // result is then failed with the reason "the evaluation was cancelled" and is not cached.
  DesignResult evaluate(const model::DesignVector& x, bool* computed = nullptr,
                        std::stop_token stop = {});
  // The study's objective of a design over all its conditions (combineConditions; its objective
  // at the primary one without conditions), each condition's evaluation through the cache.
  double objective(const model::DesignVector& x);
  // The study's constraints at a result of this runner's model (design_constraints.hpp), against
  // the baseline's reference: an empty report without constraints. A design whose modes
  // cannot be computed gets an infinite total violation and no values.
  ConstraintReport constraints(const DesignResult& r);
  // The baseline's full evaluation (responses over azimuth and sectional airloads included),
  // from baseline().
  const aeroelastic::Evaluation& baselineEvaluation();
  // The full aeroelastic evaluation of a design (responses over azimuth included), not cached:
  // what a user looks at (plots, reports). Warm-started from the baseline; a warm start that does
  // not converge (but within its budget) or throws is retried from rest, whose exceptions go to
  // the caller; a stop requested on `stop` throws aeroelastic::EvaluationCancelled. With
  // keep_airloads the sectional airloads too (EvaluationOptions::keep_airloads).
  aeroelastic::Evaluation evaluateInDetail(const model::DesignVector& x, std::stop_token stop = {},
                                           bool keep_airloads = false) const;

  StudyResult run(const StudyObserver& observe = {}, std::stop_token stop = {});
  // Continues a run from its last complete generation (GeneticAlgorithm::resume); a pagmo
  // optimizer's run is replayed from the start instead, the cache serving what `previous`
  // evaluated (with this runner's cache, or one filled from a session, nothing is recomputed).
  StudyResult resume(const optim::GaResult& previous, const StudyObserver& observe = {},
                     std::stop_token stop = {});

 private:
  StudyResult execute(const optim::GaResult* previous, const StudyObserver& observe,
                      std::stop_token stop);
  // The result of evaluating `x` now (the cache neither read nor written); nullopt if cancelled
  // by `stop`. Needs baseline().
  std::optional<DesignResult> compute(const model::DesignVector& x, std::stop_token stop) const;
  // The objective over the conditions of the design whose primary result is `primary`.
  double combinedObjective(const DesignResult& primary);
  // constraints(r) once baseline() has run (safe from several threads).
  ConstraintReport constraintsAfterBaseline(const DesignResult& r) const;
  // The distinct designs of `designs` not in the cache, computed (distributed if so set) and
  // cached; returns how many were computed.
  std::size_t computeMissing(std::span<const model::DesignVector> designs,
                             numerics::ThreadPool& pool, std::stop_token stop);

  StudySpec study_;
  StudySpec primary_;  // the study at its primary condition alone (conditionStudy(study_, 0))
  DesignSpace space_;
  std::string model_key_;
  std::shared_ptr<EvaluationCache> cache_;
  std::shared_ptr<CandidateDistributor> distributor_;
  std::optional<DesignResult> baseline_;
  std::optional<ConstraintReference> constraint_reference_;
  // The study's other conditions, one runner each on this runner's cache, and the baseline's
  // objective at every condition (the primary first).
  std::vector<std::unique_ptr<StudyRunner>> others_;
  std::vector<double> baseline_objectives_;
  std::optional<aeroelastic::Evaluation> baseline_evaluation_;
};

}  // namespace rotorstudio::study

#pragma once
// The paper's reproduction (`rotorstudio-cli reproduce`): the three cases of
// resources/studies/ with the paper's GA and several seeds each, plus one run of the reference
// optimizer per case, run into one session database; the two cross-evaluations of the paper (the
// case-II optimum with the free wake, Fig. 3; the case-III optimum with linear inflow, Fig. 5) of
// the paper's GA's optima and, where another run found a better one, of the best optima too; and
// the azimuthal responses of the baseline and the optima with both inflow models (Fig. 7-12).
//
// The runs go on at once (reproduction.cpp, runAll), their candidates through one distributor:
// an MPI job's ranks, or this process's `threads` shared by all; each run gives what it gives
// alone, and its stored wall time is its own span, shared with the others.
//
// Runs already in the session are reused: a completed run of the same study (the preset with its
// seed, population and generations; threads do not matter) is replayed in memory from the
// session's evaluation cache without computing or rewriting it, an interrupted one is resumed. So a
// reproduction can be stopped and continued, and the report regenerated from a finished session in
// seconds.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/optim/pagmo_optimizers.hpp"

namespace rotorstudio::cli {

// The reference optimizer of every case (docs/optimizers.md: the one that finds the optimum),
// run beside the paper's GA with the case's own seed and the same evaluation budget, so that the
// report can say how much of the achievable reduction the paper's method reached.
inline constexpr optim::OptimizerKind kReferenceOptimizer = optim::OptimizerKind::Cmaes;

// The GA of --quick: a smoke test in a few minutes. Two generations were too few for case III
// to improve on its baseline after engine 0.3.0 (min-max 1.002 after 56 evaluations).
inline constexpr int kQuickPopulation = 8;
inline constexpr int kQuickGenerations = 4;

struct ReproductionSettings {
  std::filesystem::path db;  // the session (created if missing)
  bool quick = false;        // kQuickPopulation, kQuickGenerations, one seed per case
  int seeds = 3;             // the study's own seed and the next seeds - 1
  int threads = 2;           // evaluations in parallel (results do not depend on it)
  bool reference = true;     // also one run of kReferenceOptimizer per case
};

// One optimizer run of one case.
struct CaseRun {
  int case_number = 0;
  std::uint64_t seed = 0;
  std::string optimizer;  // kOptimizerNames: paper_ga, or the reference optimizer's
  bool primary = false;   // the paper's GA with the study's own seed: the run the figures show
  long long run_id = 0;
  bool reused = false;  // replayed from the session's cache (nothing computed now)
  std::string status;
  std::string objective;  // euclidean | minmax
  std::string inflow;     // linear | free_wake
  int population = 0, generations = 0;
  std::size_t evaluations = 0, computed = 0;
  int failed = 0;  // failed candidates over the run (StudyProgress::failed, summed)
  double wall_s = 0.0;
  model::DesignVector baseline_design, best_design;
  double baseline_objective = 0.0, best_objective = 0.0;
  loads::LoadVector baseline_normalized{}, best_normalized{};
  std::array<double, 6> reduction{};  // percent, positive = lower than the baseline

  // "seed 2" for the paper's GA, "cmaes, seed 2" for another optimizer.
  std::string name() const;
};

// A design of one case evaluated with another inflow model, against the baseline with that model.
struct CrossEvaluation {
  std::string label;  // e.g. "case II optimum, free wake"
  int from_case = 0;
  long long from_run = 0;  // CaseRun::run_id of the design's run
  std::string inflow;
  model::DesignVector design;
  bool converged = false;
  std::string failure;
  loads::LoadVector normalized{}, baseline_normalized{};
  std::array<double, 6> reduction{};
  double minmax = 0.0;  // max_i f_i / f_i,baseline
};

// Azimuthal responses of one design with one model.
struct ResponseCurves {
  std::string label;   // e.g. "baseline, linear"
  std::string inflow;  // linear | free_wake
  bool optimum = false;
  std::vector<double> psi;                             // rad
  std::vector<double> tip_flap, tip_lag, tip_torsion;  // w/R, v/R, rad
  std::vector<loads::LoadVector> hub_loads;            // fixed frame, model units
};

struct Reproduction {
  std::filesystem::path db;
  bool quick = false;
  std::vector<CaseRun> runs;
  std::vector<CrossEvaluation> cross;
  std::vector<ResponseCurves> responses;
  // The free-wake baseline's induced power factor and its time-mean inflow between the blades
  // over Glauert's (case III's model).
  double free_wake_ipf = 0.0, free_wake_inflow_ratio = 0.0;
  int modes = 0;  // the blade modes the cases' evaluations keep
  double wall_s = 0.0;

  const CaseRun& primary(int case_number) const;  // std::out_of_range if absent
  // The run of the case with the lowest objective, any optimizer (the first of equals).
  const CaseRun& best(int case_number) const;
  // The cross-evaluation of `run`'s best design with `inflow`; std::out_of_range if absent.
  const CrossEvaluation& crossOf(const CaseRun& run, const std::string& inflow) const;
};

// Progress lines for the user (stderr in the CLI).
using ReproductionLog = std::function<void(const std::string& line)>;

// Runs (or reuses) everything; throws InputError / DatabaseError for bad settings or files.
Reproduction reproduce(const ReproductionSettings& settings, const ReproductionLog& log);

}  // namespace rotorstudio::cli

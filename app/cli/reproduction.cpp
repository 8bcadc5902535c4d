#include "reproduction.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "distribution.hpp"
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/shared_threads_distributor.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_service.hpp"

namespace rotorstudio::cli {

namespace {

std::string inflowLabel(model::InflowKind kind) {
  return kind == model::InflowKind::FreeWake ? "free wake" : model::nameOf(kind);
}

const char* caseNumeral(int case_number) {
  static const char* numerals[] = {"0", "I", "II", "III"};
  return case_number >= 1 && case_number <= 3 ? numerals[case_number] : "?";
}

// The case's preset with `seed`, run by the paper's GA or (reference) by kReferenceOptimizer
// with the same evaluation budget.
study::StudySpec caseStudy(int case_number, std::uint64_t seed, const ReproductionSettings& s,
                           bool reference = false) {
  study::StudySpec spec = study::presetStudy(case_number, resources::find);
  spec.ga.seed = seed;
  if (s.quick) {
    spec.ga.population = kQuickPopulation;
    spec.ga.generations = kQuickGenerations;
  }
  if (reference)
    study::switchOptimizer(spec, kReferenceOptimizer);
  spec.threads = s.threads;
  study::validateStudy(spec, "reproduce");
  return spec;
}

// The study as it decides results: threads do not.
std::string resultDefiningText(study::StudySpec spec) {
  spec.threads = 1;
  return study::writeStudy(spec);
}

// A run of the session with this study, if any (the last one).
std::optional<database::RunRecord> findRun(database::Session& session,
                                           const study::StudySpec& spec) {
  const std::string wanted = resultDefiningText(spec);
  std::optional<database::RunRecord> found;
  for (const database::RunRecord& run : session.runs()) {
    if (resultDefiningText(session.runStudy(run.id)) == wanted)
      found = run;
  }
  return found;
}

CaseRun summarize(int case_number, const study::StudySpec& spec, const study::RunOutcome& outcome,
                  bool primary, bool reused) {
  const study::StudyResult& r = outcome.result;
  CaseRun c;
  c.case_number = case_number;
  c.seed = spec.ga.seed;
  c.optimizer = optim::kOptimizerNames[static_cast<std::size_t>(spec.optimizer)];
  c.primary = primary;
  c.run_id = outcome.run_id;
  c.reused = reused;
  c.status = optim::toString(r.ga.status);
  c.objective = study::kObjectiveNames[static_cast<std::size_t>(spec.objective.kind)];
  c.inflow = model::nameOf(spec.rotor.analysis.inflow);
  c.population = spec.ga.population;
  c.generations = r.history.empty() ? 0 : r.history.back().generation;
  c.evaluations = r.ga.evaluations;
  c.computed = r.computed;
  for (const study::StudyProgress& p : r.history)
    c.failed += p.failed;
  c.wall_s = r.wall_s;
  c.baseline_design = r.baseline.design;
  c.best_design = r.best.design;
  c.baseline_objective = r.baseline_objective;
  c.best_objective = r.best_objective;
  c.baseline_normalized = r.baseline.normalized;
  c.best_normalized = r.best.normalized;
  c.reduction = r.reduction_percent;
  return c;
}

// The session's evaluations, loaded on first use and shared by every replayed run (of any
// thread: the cache is thread-safe, and the session is read under the lock).
class ReplayCache {
 public:
  explicit ReplayCache(database::Session& session) : session_(session) {}
  std::shared_ptr<study::EvaluationCache> get() {
    const std::lock_guard lock(mutex_);
    if (!cache_) {
      cache_ = std::make_shared<study::EvaluationCache>();
      session_.loadCache(*cache_);
    }
    return cache_;
  }

 private:
  std::mutex mutex_;
  database::Session& session_;
  std::shared_ptr<study::EvaluationCache> cache_;
};

// One StudyRunner per model (StudyRunner::modelKey), so that a model's baseline is evaluated
// once for the responses and the cross-evaluations; what they use of a runner (baseline loads,
// full evaluations) does not depend on the study's objective.
class Runners {
 public:
  study::StudyRunner& of(const study::StudySpec& spec) {
    auto runner = std::make_unique<study::StudyRunner>(spec);
    const std::string key = runner->modelKey();
    return *by_model_.try_emplace(key, std::move(runner)).first->second;
  }

 private:
  std::map<std::string, std::unique_ptr<study::StudyRunner>> by_model_;
};

// The runs start in the jobs' order, one after the other, so that their ids in the session and
// the log's opening lines do not depend on the threads' timing; once started they go on
// together. Job k waits for its turn, and gives it on when its run's row exists (or it found
// its run in the session, or it failed).
class StartOrder {
 public:
  void waitFor(std::size_t job) {
    std::unique_lock lock(mutex_);
    turn_.wait(lock, [&] { return next_ == job; });
  }
  void started(std::size_t job) {
    {
      const std::lock_guard lock(mutex_);
      if (next_ == job)
        next_ = job + 1;
    }
    turn_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable turn_;
  std::size_t next_ = 0;
};

// One optimizer run of a reproduction.
struct RunJob {
  study::StudySpec spec;
  int case_number = 0;
  bool primary = false;
};

// What the runs share: the session's replay cache, where their candidates are evaluated, the
// log, and the stop that ends them all when one fails.
struct RunContext {
  const ReproductionSettings& settings;
  ReplayCache& replay;
  std::shared_ptr<study::CandidateDistributor> distributor;
  const ReproductionLog& log;
  std::stop_token stop;
};

// `job` in `session`: replayed if the session holds it completed, resumed if it holds it
// unfinished, else a new run. `started` once its run is known (found or begun).
CaseRun runCase(database::Session& session, const RunJob& job, const RunContext& context,
                const std::function<void()>& started) {
  const study::StudySpec& spec = job.spec;
  char label[120];
  std::snprintf(label, sizeof label, "case %s, %s, seed %llu", caseNumeral(job.case_number),
                optim::kOptimizerNames[static_cast<std::size_t>(spec.optimizer)],
                static_cast<unsigned long long>(spec.ga.seed));
  const std::string line = std::string(label) + ": population " +
                           std::to_string(spec.ga.population) + ", " +
                           std::to_string(spec.ga.generations) + " generations";
  const std::optional<database::RunRecord> existing = findRun(session, spec);
  const auto progress = [&](const study::StudyProgress& p) {
    char g[220];
    std::snprintf(g, sizeof g,
                  "  %s, generation %d: best %.5f, %zu evaluations (%zu computed), %.0f s", label,
                  p.generation, p.best_objective, p.evaluations, p.computed, p.wall_s);
    context.log(g);
  };
  study::StudyService service(session, context.distributor);
  if (existing)
    started();
  if (existing && existing->status == "completed") {
    // Replayed in memory from the session's evaluations: the stored run is not rewritten, and
    // its own computed count and wall time are reported.
    context.log(line + ": run " + std::to_string(existing->id) +
                " of the session (completed), replayed from its evaluations");
    study::StudyRunner runner(spec, context.replay.get());
    runner.distributeWith(context.distributor);
    study::RunOutcome outcome{existing->id, runner.run(progress, context.stop)};
    const bool replayed = outcome.result.computed == 0;
    outcome.result.computed = static_cast<std::size_t>(existing->computed);
    outcome.result.wall_s = existing->wall_s;
    return summarize(job.case_number, spec, outcome, job.primary, replayed);
  }
  if (existing) {
    context.log(line + ": run " + std::to_string(existing->id) + " of the session (" +
                existing->status + "), resumed");
    return summarize(job.case_number, spec,
                     service.resume(existing->id, std::nullopt, context.settings.threads,
                                    study::RunCallbacks(progress), context.stop),
                     job.primary, false);
  }
  context.log(line + ": a new run");
  study::RunCallbacks callbacks(progress);
  callbacks.started = [&](long long) { started(); };
  return summarize(job.case_number, spec, service.start(spec, callbacks, context.stop), job.primary,
                   false);
}

// Every job at once (started in order: StartOrder), each on its own connection to the session,
// their candidates evaluated through one distributor: the MPI job's ranks, or this process's
// `threads` shared by all (so that no core waits for one run's slowest candidate while another run
// has work). The runs do not depend on one another, so each gives what it gives alone. The first
// failure stops the others (they stay in the session, resumable) and is rethrown once all have
// ended.
std::vector<CaseRun> runAll(database::Session& session, const std::vector<RunJob>& jobs,
                            const ReproductionSettings& s, const ReproductionLog& log) {
  std::shared_ptr<study::CandidateDistributor> distributor = candidateDistributor();
  if (!distributor)
    distributor = std::make_shared<study::SharedThreadsDistributor>(s.threads);
  std::mutex log_mutex;
  const ReproductionLog serialized = [&](const std::string& line) {
    const std::lock_guard lock(log_mutex);
    log(line);
  };
  ReplayCache replay(session);
  std::stop_source stop;
  const RunContext context{s, replay, distributor, serialized, stop.get_token()};
  std::vector<std::optional<CaseRun>> done(jobs.size());
  std::vector<std::exception_ptr> failures(jobs.size());
  StartOrder order;
  {
    std::vector<std::jthread> threads;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      threads.emplace_back([&, k] {
        order.waitFor(k);
        try {
          database::Session own = database::Session::open(s.db);
          done[k] = runCase(own, jobs[k], context, [&] { order.started(k); });
        } catch (...) {
          failures[k] = std::current_exception();
          stop.request_stop();
        }
        order.started(k);  // if it failed before
      });
    }
  }
  for (const std::exception_ptr& failure : failures) {
    if (failure)
      std::rethrow_exception(failure);
  }
  std::vector<CaseRun> runs;
  for (std::optional<CaseRun>& run : done)
    runs.push_back(std::move(*run));
  return runs;
}

ResponseCurves curves(const std::string& label, model::InflowKind inflow, bool optimum,
                      const aeroelastic::Evaluation& e) {
  ResponseCurves c;
  c.label = label;
  c.inflow = model::nameOf(inflow);
  c.optimum = optimum;
  c.psi = e.psi;
  c.tip_flap = e.tip_flap;
  c.tip_lag = e.tip_lag;
  c.tip_torsion = e.tip_torsion;
  c.hub_loads = e.hub_loads;
  return c;
}

// The best design of `from` evaluated with `inflow`, stored in the session like
// `cross-evaluate` stores it; the responses of a primary run's design are added to `out`.
// `spec` is the case's study as caseStudy() makes it (not the session's copy: its JSON round
// trip moves angles given in degrees by an ulp, and the numbers must be evaluate's exactly).
CrossEvaluation crossEvaluate(database::Session& session, Runners& runners, const CaseRun& from,
                              study::StudySpec spec, model::InflowKind inflow, Reproduction& out) {
  spec.rotor.analysis.inflow = inflow;
  study::StudyRunner& runner = runners.of(spec);
  const study::DesignResult& baseline = runner.baseline();
  // Cold, as `evaluate` computes it (a warm start from the baseline would move the free-wake
  // coupling's result within its tolerance), so the reported numbers are evaluate's exactly.
  const aeroelastic::Evaluation e =
      aeroelastic::evaluateRotor(model::applyDesign(spec.rotor, from.best_design, "reproduce"));
  const study::DesignResult result = study::toDesignResult(from.best_design, e);
  session.storeEvaluation(runner.modelKey(), result);
  session.storeResponse(from.run_id, std::string("cross-evaluate ") + model::nameOf(inflow),
                        runner.modelKey(), from.best_design, e);
  CrossEvaluation c;
  c.label = std::string("case ") + caseNumeral(from.case_number) +
            (from.primary ? " optimum, " : " best optimum (" + from.optimizer + "), ") +
            inflowLabel(inflow);
  c.from_case = from.case_number;
  c.from_run = from.run_id;
  c.inflow = model::nameOf(inflow);
  c.design = from.best_design;
  c.converged = result.converged;
  c.failure = result.failure;
  c.baseline_normalized = baseline.normalized;
  if (result.converged) {
    c.normalized = result.normalized;
    c.reduction = study::reductionPercent(result.normalized, baseline.normalized);
    c.minmax = optim::minMaxObjective(result.normalized, baseline.normalized);
    if (from.primary)  // the figures of the responses show the paper's GA's optima
      out.responses.push_back(curves(c.label, inflow, true, e));
  }
  return c;
}

// The baseline and optimum responses of a case with its own inflow.
void caseResponses(Runners& runners, const CaseRun& run, const study::StudySpec& spec,
                   Reproduction& out) {
  study::StudyRunner& runner = runners.of(spec);
  const model::InflowKind inflow = spec.rotor.analysis.inflow;
  out.responses.push_back(
      curves("baseline, " + inflowLabel(inflow), inflow, false, runner.baselineEvaluation()));
  const aeroelastic::Evaluation best = runner.evaluateInDetail(run.best_design);
  if (best.converged) {
    out.responses.push_back(curves(
        std::string("case ") + caseNumeral(run.case_number) + " optimum, " + inflowLabel(inflow),
        inflow, true, best));
  }
}

}  // namespace

Reproduction reproduce(const ReproductionSettings& s, const ReproductionLog& log) {
  if (s.seeds < 1 || s.seeds > 20)
    throw InputError("--seeds", "", "must be between 1 and 20");
  if (s.threads < 1 || s.threads > 256)
    throw InputError("--threads", "", "must be between 1 and 256");
  const auto start = std::chrono::steady_clock::now();
  Reproduction out;
  out.db = s.db;
  out.quick = s.quick;
  const int seeds = s.quick ? 1 : s.seeds;
  auto session = std::filesystem::exists(s.db)
                     ? database::Session::open(s.db)
                     : database::Session::create(s.db, caseStudy(1, 1, s));
  if (session.readOnly())
    throw InputError(s.db.string(), "(file)", "is read-only: the reproduction cannot be stored");
  std::vector<RunJob> jobs;
  for (int case_number = 1; case_number <= 3; ++case_number) {
    const std::uint64_t seed0 = study::presetStudy(case_number, resources::find).ga.seed;
    for (int k = 0; k < seeds; ++k) {
      jobs.push_back(
          {caseStudy(case_number, seed0 + static_cast<std::uint64_t>(k), s), case_number, k == 0});
    }
    if (s.reference)
      jobs.push_back({caseStudy(case_number, seed0, s, true), case_number, false});
  }
  out.runs = runAll(session, jobs, s, log);
  log("cross-evaluations and responses");
  const CaseRun &two = out.primary(2), &three = out.primary(3);
  const study::StudySpec two_spec = caseStudy(2, two.seed, s),
                         three_spec = caseStudy(3, three.seed, s);
  Runners runners;
  caseResponses(runners, two, two_spec, out);
  caseResponses(runners, three, three_spec, out);
  const aeroelastic::Evaluation& wake = runners.of(three_spec).baselineEvaluation();
  out.free_wake_ipf = wake.performance.induced_power_factor;
  out.modes = three_spec.rotor.analysis.modes;
  out.free_wake_inflow_ratio = wake.wake.momentum_lambda_i > 0.0
                                   ? wake.wake.disk_mean_lambda_i / wake.wake.momentum_lambda_i
                                   : 0.0;
  out.cross.push_back(
      crossEvaluate(session, runners, two, two_spec, model::InflowKind::FreeWake, out));
  out.cross.push_back(
      crossEvaluate(session, runners, three, three_spec, model::InflowKind::Linear, out));
  // The best optima, where another run found a better one than the paper's GA's study seed.
  const CaseRun &best_two = out.best(2), &best_three = out.best(3);
  if (best_two.run_id != two.run_id) {
    out.cross.push_back(
        crossEvaluate(session, runners, best_two, two_spec, model::InflowKind::FreeWake, out));
  }
  if (best_three.run_id != three.run_id) {
    out.cross.push_back(
        crossEvaluate(session, runners, best_three, three_spec, model::InflowKind::Linear, out));
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rotorstudio::cli

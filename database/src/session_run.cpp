#include "rotorstudio/database/session_run.hpp"

#include <memory>

#include "rotorstudio/database/statement.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/study/study_file.hpp"

namespace rotorstudio::database {

namespace {

// What a run had computed, and for how long, before this process took it over.
struct EarlierWork {
  std::size_t computed = 0;
  double wall_s = 0.0;
};

// Executes `runner` as run `id` of the session, recording as it goes. The stored computed count
// and wall time add `earlier` to this process's (a resumed run keeps its history).
RunOutcome recordRun(Session& session, long long id, study::StudyRunner& runner,
                     const study::StudyObserver& observe, std::stop_token stop,
                     EarlierWork earlier) {
  const auto storeResponse = [&](const std::string& label, const model::DesignVector& x) {
    session.storeResponse(id, label, runner.modelKey(), x, runner.evaluateInDetail(x));
  };
  session.storeResponse(id, "baseline", runner.modelKey(), runner.study().baseline(),
                        runner.baselineEvaluation());
  // The baseline's loads too: a reopened run's reductions are measured against them.
  session.storeEvaluation(runner.modelKey(), runner.baseline());
  std::optional<model::DesignVector> shown_best;
  const study::StudyObserver write = [&](const study::StudyProgress& p) {
    study::StudyProgress stored = p;
    stored.computed += earlier.computed;
    stored.wall_s += earlier.wall_s;
    session.recordGeneration(id, stored);
    if (!shown_best || !(*shown_best == p.best.design)) {
      storeResponse("best of generation " + std::to_string(p.generation), p.best.design);
      shown_best = p.best.design;
    }
    if (observe)
      observe(p);
  };
  RunOutcome out{id, runner.run(write, std::move(stop))};
  out.result.computed += earlier.computed;
  out.result.wall_s += earlier.wall_s;
  session.finishRun(id, out.result);
  return out;
}

// recordRun, and a run that cannot go on (the baseline does not converge, the file cannot be
// written, ...) is marked failed with the reason before the exception goes on to the caller.
RunOutcome record(Session& session, long long id, study::StudyRunner& runner,
                  const study::StudyObserver& observe, std::stop_token stop,
                  EarlierWork earlier = {}) {
  try {
    return recordRun(session, id, runner, observe, std::move(stop), earlier);
  } catch (const std::exception& e) {
    try {
      session.failRun(id, e.what());
    } catch (const std::exception&) {  // the file cannot take it either: the run stays as it was
    }
    throw;
  }
}

}  // namespace

RunOutcome startRun(Session& session, const study::StudySpec& spec,
                    const study::StudyObserver& observe, std::stop_token stop) {
  study::StudyRunner runner(spec);
  const long long id = session.beginRun(spec, runner.modelKey());
  return record(session, id, runner, observe, std::move(stop));
}

RunOutcome resumeRun(Session& session, long long run_id, std::optional<int> generations,
                     std::optional<int> threads, const study::StudyObserver& observe,
                     std::stop_token stop) {
  study::StudySpec spec = session.runStudy(run_id);
  if (generations) {
    if (*generations < spec.ga.generations)
      throw InputError("--generations", "",
                       "a resumed run keeps at least its " + std::to_string(spec.ga.generations) +
                           " generations");
    spec.ga.generations = *generations;
  }
  if (threads)
    spec.threads = *threads;
  study::validateStudy(spec, session.path().string());
  auto cache = std::make_shared<study::EvaluationCache>();
  session.loadCache(*cache);
  study::StudyRunner runner(spec, cache);
  const RunRecord before = session.run(run_id);
  if (runner.modelKey() != before.model_key)
    throw DatabaseError(session.path().string() + ": run " + std::to_string(run_id) +
                        " was computed with another model or engine version; it cannot be "
                        "replayed exactly");
  session.takeOverRun(run_id);
  Statement(session.connection(), "UPDATE runs SET definition = ? WHERE id = ?")
      .bind(1, study::writeStudy(spec))
      .bind(2, run_id)
      .run();
  return record(session, run_id, runner, observe, std::move(stop),
                {static_cast<std::size_t>(before.computed), before.wall_s});
}

}  // namespace rotorstudio::database

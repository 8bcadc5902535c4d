#include "rotorstudio/study/study_service.hpp"

#include <exception>
#include <memory>

#include "rotorstudio/input_error.hpp"

namespace rotorstudio::study {

namespace {

// Executes `runner` as run `id`, recording as it goes. The recorded computed count and wall time
// add `earlier`'s to this process's (a resumed run keeps its history).
RunOutcome recordRun(RunRecorder& recorder, long long id, StudyRunner& runner,
                     const RunCallbacks& callbacks, std::stop_token stop,
                     const RecordedRun& earlier) {
  if (callbacks.started)
    callbacks.started(id);
  const auto storeResponse = [&](const std::string& label, const model::DesignVector& x,
                                 const aeroelastic::Evaluation& e) {
    recorder.storeResponse(id, label, runner.modelKey(), x, e);
    if (callbacks.response)
      callbacks.response(label, e);
  };
  storeResponse("baseline", runner.study().baseline(), runner.baselineEvaluation());
  // The baseline's loads too: a reopened run's reductions are measured against them.
  recorder.storeEvaluation(runner.modelKey(), runner.baseline());
  std::optional<model::DesignVector> shown_best;
  const StudyObserver write = [&](const StudyProgress& p) {
    StudyProgress stored = p;
    stored.computed += static_cast<std::size_t>(earlier.computed);
    stored.wall_s += earlier.wall_s;
    recorder.recordGeneration(id, stored);
    if (!shown_best || !(*shown_best == p.best.design)) {
      storeResponse("best of generation " + std::to_string(p.generation), p.best.design,
                    runner.evaluateInDetail(p.best.design));
      shown_best = p.best.design;
    }
    if (callbacks.generation)
      callbacks.generation(p);
  };
  RunOutcome out{id, runner.run(write, std::move(stop))};
  out.result.computed += static_cast<std::size_t>(earlier.computed);
  out.result.wall_s += earlier.wall_s;
  recorder.finishRun(id, out.result);
  return out;
}

}  // namespace

RunOutcome StudyService::record(long long id, StudyRunner& runner, const RunCallbacks& callbacks,
                                std::stop_token stop, const RecordedRun& earlier) {
  runner.distributeWith(distributor_);
  try {
    return recordRun(recorder_, id, runner, callbacks, std::move(stop), earlier);
  } catch (const std::exception& e) {
    try {
      recorder_.failRun(id, e.what());
    } catch (const std::exception&) {  // the store cannot take it either: the run stays as it was
    }
    throw;
  }
}

RunOutcome StudyService::start(const StudySpec& spec, const RunCallbacks& callbacks,
                               std::stop_token stop) {
  StudyRunner runner(spec);
  const long long id = recorder_.beginRun(spec, runner.modelKey());
  return record(id, runner, callbacks, std::move(stop), {});
}

RunOutcome StudyService::resume(long long run_id, std::optional<int> generations,
                                std::optional<int> threads, const RunCallbacks& callbacks,
                                std::stop_token stop) {
  StudySpec spec = recorder_.runStudy(run_id);
  if (generations) {
    if (*generations < spec.ga.generations)
      throw InputError("--generations", "",
                       "a resumed run keeps at least its " + std::to_string(spec.ga.generations) +
                           " generations");
    spec.ga.generations = *generations;
  }
  if (threads)
    spec.threads = *threads;
  validateStudy(spec, recorder_.name());
  auto cache = std::make_shared<EvaluationCache>();
  recorder_.loadCache(*cache);
  StudyRunner runner(spec, cache);
  const RecordedRun before = recorder_.recordedRun(run_id);
  if (runner.modelKey() != before.model_key)
    throw InputError(recorder_.name(), "run " + std::to_string(run_id),
                     "was computed with another model or engine version; it cannot be replayed "
                     "exactly");
  recorder_.takeOverRun(run_id, spec);
  return record(run_id, runner, callbacks, std::move(stop), before);
}

}  // namespace rotorstudio::study

// rotorstudio-cli cross-evaluate: a run's best design evaluated with another inflow model (the
// paper's Fig. 3 and Fig. 5), printed as `evaluate` prints it and stored in the same session
// (its evaluation, and its responses under the label "cross-evaluate INFLOW").
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "evaluation_json.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/study/study_runner.hpp"

namespace rotorstudio::cli {

namespace {

struct CrossEvaluateOptions {
  std::string db, inflow;
  long long run = 0;
  bool json = false;
};

model::InflowKind inflowKind(const std::string& name) {
  int i = 0;
  for (const char* n : model::kInflowNames) {
    if (name == n)
      return static_cast<model::InflowKind>(i);
    ++i;
  }
  throw InputError("--inflow", "", "unknown value \"" + name + "\" (uniform, linear, free_wake)");
}

int runCrossEvaluate(const CrossEvaluateOptions& o) {
  const model::InflowKind inflow = inflowKind(o.inflow);
  auto session = database::Session::open(o.db);
  if (session.readOnly())
    throw InputError(o.db, "(file)", "is read-only: the cross-evaluation cannot be stored");
  const database::RunRecord run = session.run(o.run);
  if (run.best_design.size() != 4)
    throw InputError(o.db, "runs", "run " + std::to_string(o.run) + " has no best design yet");
  study::StudySpec spec = session.runStudy(o.run);
  spec.rotor.analysis.inflow = inflow;
  study::StudyRunner runner(spec);
  const model::DesignVector x = model::DesignVector::fromArray(
      {run.best_design[0], run.best_design[1], run.best_design[2], run.best_design[3]});
  // The baseline with the same model: the reference of min-max.
  const study::DesignResult& baseline = runner.baseline();
  const aeroelastic::Evaluation e = runner.evaluateInDetail(x);
  const study::DesignResult result = study::toDesignResult(x, e);
  session.storeEvaluation(runner.modelKey(), result);
  session.storeResponse(o.run, "cross-evaluate " + o.inflow, runner.modelKey(), x, e);
  const std::optional<double> minmax =
      result.converged
          ? std::optional(optim::minMaxObjective(result.normalized, baseline.normalized))
          : std::nullopt;
  nlohmann::json out = toJson(e, minmax);
  out["run_id"] = o.run;
  out["design"] = {x.EIy, x.EIz, x.GJ, x.mass};
  out["baseline_normalized"] = loadsJson(baseline.normalized);
  const auto reduction = study::reductionPercent(result.normalized, baseline.normalized);
  out["reduction_percent"] = loadsJson(reduction);
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::printf("run %lld best design [%.5g, %.5g, %.5g, %.4g] with %s inflow: %s", o.run, x.EIy,
                x.EIz, x.GJ, x.mass, o.inflow.c_str(),
                e.converged ? "trimmed" : ("NOT trimmed (" + e.failure + ")").c_str());
    if (minmax) {
      std::printf(", min-max %.4f\n", *minmax);
      std::printf("4/rev reductions against the baseline with the same inflow (%%):");
      for (std::size_t i = 0; i < 6; ++i)
        std::printf(" %s %.1f", loads::kLoadNames[i], reduction[i]);
    }
    std::printf("\n");
  }
  return e.converged ? 0 : 1;
}

}  // namespace

void addCrossEvaluateCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<CrossEvaluateOptions>();
  CLI::App* cmd = app.add_subcommand("cross-evaluate",
                                     "A run's best design evaluated with another inflow model");
  cmd->add_option("--db", options->db, "Study session database (*.rotorstudy)")->required();
  cmd->add_option("--run", options->run, "The run whose best design to evaluate")->required();
  cmd->add_option("--inflow", options->inflow, "uniform | linear | free_wake")->required();
  cmd->add_flag("--json", options->json, "Print one JSON document on stdout");
  cmd->callback(
      [options, &runner] { runner.set([options] { return runCrossEvaluate(*options); }); });
}

}  // namespace rotorstudio::cli

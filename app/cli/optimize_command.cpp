// rotorstudio-cli optimize: one optimization run of a study (docs/interfaces.md) with its optimizer
// (the paper's GA, CMA-ES or differential evolution), with a
// progress line per generation on stderr and the result on stdout.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "constraints_output.hpp"
#include "distribution.hpp"
#include "front_output.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_service.hpp"

namespace rotorstudio::cli {

namespace {

struct OptimizeOptions {
  std::string study, db;
  bool resume = false;
  std::optional<long long> run;
  int case_number = 0;
  std::string preset;
  std::optional<long long> seed;
  std::optional<int> population, generations, threads;
  std::string optimizer;  // empty: the study's
  bool json = false;
};

// The study run with another optimizer: with its budget of evaluations (study::switchOptimizer)
// unless --generations is given.
void chooseOptimizer(const OptimizeOptions& o, study::StudySpec& s) {
  const auto& names = optim::kOptimizerNames;
  const auto found = std::find(names.begin(), names.end(), o.optimizer);
  if (found == names.end())
    throw InputError(
        "--optimizer", "",
        "unknown optimizer \"" + o.optimizer + "\" (expected paper_ga, cmaes, de or nsga2)");
  const auto kind = static_cast<optim::OptimizerKind>(found - names.begin());
  if (o.generations)
    s.optimizer = kind;
  else
    study::switchOptimizer(s, kind);
}

study::StudySpec loadStudy(const OptimizeOptions& o) {
  if (!o.study.empty() + (o.case_number != 0) + !o.preset.empty() != 1)
    throw InputError("optimize", "",
                     "give exactly one of --study FILE, --case 1|2|3 and --preset NAME");
  study::StudySpec s = !o.study.empty() ? study::readStudyFile(o.study)
                       : o.case_number  ? study::presetStudy(o.case_number, resources::find)
                                        : study::presetStudy(o.preset, resources::find);
  if (o.seed) {
    // What a study file's ga.seed takes; CLI11 saturates a longer number at 2^63 - 1.
    if (*o.seed < 0 || *o.seed > INT_MAX)
      throw InputError("--seed", "", "must be an integer in [0, 2147483647]");
    s.ga.seed = static_cast<std::uint64_t>(*o.seed);
  }
  if (o.population)
    s.ga.population = *o.population;
  if (!o.optimizer.empty())
    chooseOptimizer(o, s);
  if (o.generations)
    s.ga.generations = *o.generations;
  if (o.threads)
    s.threads = *o.threads;
  study::validateStudy(s, "command line");
  return s;
}

nlohmann::json designJson(const model::DesignVector& x) {
  return {x.EIy, x.EIz, x.GJ, x.mass};
}

nlohmann::json loadsJson(const std::array<double, 6>& v) {
  nlohmann::json j;
  for (std::size_t i = 0; i < 6; ++i)
    j[loads::kLoadNames[i]] = v[i];
  return j;
}

void printProgress(const study::StudyProgress& p) {
  const auto& x = p.best.design;
  const std::string infeasible =
      p.constraints.empty() ? "" : " infeasible " + std::to_string(p.infeasible);
  std::fprintf(stderr,
               "generation %3d: best %.5f mean %.5f worst %.5f failed %d%s | design [%.5g, %.5g, "
               "%.5g, %.4g] | evaluations %zu (%zu computed) | %.1f s\n",
               p.generation, p.best_objective, p.mean_objective, p.worst_objective, p.failed,
               infeasible.c_str(), x.EIy, x.EIz, x.GJ, x.mass, p.evaluations, p.computed, p.wall_s);
}

void announce(const study::StudySpec& s) {
  std::fprintf(stderr, "%s: %s, population %d, %d generations, seed %llu, %d thread(s)\n",
               s.name.c_str(), optim::kOptimizerNames[static_cast<std::size_t>(s.optimizer)],
               s.ga.population, s.ga.generations, static_cast<unsigned long long>(s.ga.seed),
               s.threads);
}

// The run: in memory, as a new run of a session, or the continuation of a session's run;
// `objective` is set to the run's.
study::RunOutcome execute(const OptimizeOptions& o, study::ObjectiveSpec& objective) {
  if (o.db.empty()) {
    if (o.resume || o.run)
      throw InputError("--resume", "", "needs --db FILE (the session to continue)");
    study::StudyRunner runner(loadStudy(o));
    runner.distributeWith(candidateDistributor());
    announce(runner.study());
    objective = runner.study().objective;
    return {0, runner.run(printProgress)};
  }
  if (!o.resume) {
    if (o.run)
      throw InputError("--run", "", "selects the run to continue: use it with --resume");
    const study::StudySpec spec = loadStudy(o);
    auto session = std::filesystem::exists(o.db) ? database::Session::open(o.db)
                                                 : database::Session::create(o.db, spec);
    if (session.readOnly())
      throw InputError(o.db, "(file)", "is read-only: a run cannot be written to it");
    announce(spec);
    objective = spec.objective;
    return study::StudyService(session, candidateDistributor())
        .start(spec, study::RunCallbacks(printProgress));
  }
  if (!o.study.empty() || o.case_number != 0 || !o.preset.empty() || o.seed || o.population ||
      !o.optimizer.empty())
    throw InputError("--resume", "",
                     "continues a stored run with its own study, seed and population (give "
                     "only --db, --run, --generations and --threads)");
  auto session = database::Session::open(o.db);
  if (session.readOnly())
    throw InputError(o.db, "(file)", "is read-only: a run cannot be continued in it");
  const auto runs = session.runs();
  if (runs.empty())
    throw InputError(o.db, "runs", "the session has no run to continue");
  const long long id = o.run ? *o.run : runs.back().id;
  session.run(id);  // an unknown id is refused here
  std::fprintf(stderr, "resuming run %lld of %s\n", id, o.db.c_str());
  objective = session.runStudy(id).objective;
  return study::StudyService(session, candidateDistributor())
      .resume(id, o.generations, o.threads, study::RunCallbacks(printProgress));
}

int runOptimize(const OptimizeOptions& o) {
  study::ObjectiveSpec objective;
  const study::RunOutcome outcome = execute(o, objective);
  const study::StudyResult& r = outcome.result;
  const study::ObjectiveSpec* pareto =
      objective.kind == study::ObjectiveKind::Pareto ? &objective : nullptr;
  nlohmann::json out = {
      {"run_id", o.db.empty() ? nlohmann::json(nullptr) : nlohmann::json(outcome.run_id)},
      {"status", optim::toString(r.ga.status)},
      {"generations", r.history.empty() ? 0 : r.history.back().generation},
      {"evaluations", r.ga.evaluations},
      {"computed_evaluations", r.computed},
      {"baseline",
       {{"design", designJson(r.baseline.design)},
        {"objective", r.baseline_objective},
        {"normalized", loadsJson(r.baseline.normalized)}}},
      {"best",
       {{"design", designJson(r.best.design)},
        {"objective", r.best_objective},
        {"normalized", loadsJson(r.best.normalized)},
        {"reduction_percent", loadsJson(r.reduction_percent)}}},
      {"wall_s", r.wall_s}};
  if (pareto) {
    out["front_objectives"] = frontObjectiveNames(*pareto);
    out["front"] = frontJson(r.front);
  }
  if (!r.best_constraints.values.empty()) {
    out["best"]["constraints"] = constraintsJson(r.best_constraints.values);
    out["best"]["feasible"] = r.best_constraints.feasible();
  }
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    const auto& x = r.best.design;
    std::printf("%s after %d generations, %zu evaluations, %.1f s\n", optim::toString(r.ga.status),
                out["generations"].get<int>(), r.ga.evaluations, r.wall_s);
    std::printf(
        "best design [EIy, EIz, GJ, mass] = [%.5g, %.5g, %.5g, %.4g], objective %.5f "
        "(baseline %.5f)\n",
        x.EIy, x.EIz, x.GJ, x.mass, r.best_objective, r.baseline_objective);
    std::printf("4/rev reductions (%%):");
    for (std::size_t i = 0; i < 6; ++i)
      std::printf(" %s %.1f", loads::kLoadNames[i], r.reduction_percent[i]);
    std::printf("\n");
    printConstraints(stdout, r.best_constraints.values);
    if (pareto) {
      std::printf("the best is the front's lowest %s; ",
                  study::kParetoObjectiveNames.at(pareto->pareto.front()));
      printFront(stdout, *pareto, r.front);
    }
  }
  return r.ga.status == optim::GaStatus::Stopped ? 1 : 0;
}

}  // namespace

void addOptimizeCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Optimization of a study (the paper's GA, CMA-ES, DE or NSGA-II)");
  cmd->add_option("--study", options->study, "Study file (*.study.json)");
  cmd->add_option("--case", options->case_number, "One of the paper's cases: 1, 2 or 3");
  cmd->add_option("--preset", options->preset,
                  "A shipped study: case1, case2, case3 or case2_constrained (case II over three "
                  "flight conditions with frequency placement)");
  cmd->add_option("--db", options->db,
                  "Study session database (*.rotorstudy): created if missing, else the run is "
                  "added to it");
  cmd->add_flag("--resume", options->resume,
                "Continue the session's last run (or --run ID) to its end, or to --generations");
  cmd->add_option("--run", options->run, "The run to continue (with --resume)");
  cmd->add_option("--seed", options->seed, "Random seed (overrides the study's)");
  cmd->add_option("--population", options->population, "Population size");
  cmd->add_option("--optimizer", options->optimizer,
                  "paper_ga, cmaes, de or nsga2 (overrides the study's; a pagmo optimizer gets "
                  "the study's budget of evaluations unless --generations is given; nsga2 "
                  "needs a pareto objective)");
  cmd->add_option("--generations", options->generations, "Generations after the initial one");
  cmd->add_option("--threads", options->threads, "Evaluations in parallel");
  cmd->add_flag("--json", options->json, "Print one JSON document on stdout");
  cmd->callback([options, &runner] { runner.set([options] { return runOptimize(*options); }); });
}

}  // namespace rotorstudio::cli

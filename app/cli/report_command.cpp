// rotorstudio-cli report: the runs of a study session, or one run's generation history, as text,
// JSON, or CSV files (one per table the GUI plots); --follow watches a run another process is
// writing.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "constraints_output.hpp"
#include "front_output.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct ReportOptions {
  std::string db, csv;
  std::optional<long long> run;
  bool json = false;
  bool follow = false;
};

// How often --follow looks at the session for new generations.
constexpr std::chrono::milliseconds kFollowInterval{500};

// A JSON number, or null for +infinity (a failed objective).
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json runJson(const database::RunRecord& r) {
  return {{"id", r.id},
          {"status", r.status},
          {"failure", r.failure},
          {"seed", r.seed},
          {"population", r.population},
          {"generations", r.generations},
          {"last_generation", r.last_generation},
          {"evaluations", r.evaluations},
          {"computed_evaluations", r.computed},
          {"baseline_objective", number(r.baseline_objective)},
          {"best_objective", number(r.best_objective)},
          {"best_design", r.best_design},
          {"wall_s", r.wall_s},
          {"started_at", r.started_at},
          {"finished_at", r.finished_at},
          {"engine_version", r.engine_version}};
}

nlohmann::json generationJson(const database::GenerationRecord& g) {
  nlohmann::json loads;
  for (std::size_t i = 0; i < g.best_normalized.size() && i < 6; ++i)
    loads[loads::kLoadNames[i]] = g.best_normalized[i];
  return {{"generation", g.generation}, {"best", number(g.best)}, {"mean", number(g.mean)},
          {"worst", number(g.worst)},   {"failed", g.failed},     {"evaluations", g.evaluations},
          {"computed", g.computed},     {"wall_s", g.wall_s},     {"best_design", g.best_design},
          {"best_normalized", loads}};
}

std::ofstream openCsv(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out)
    throw InputError(path.string(), "(file)", "cannot write the CSV file");
  out.precision(17);
  return out;
}

// The folder the CSV files go to: `dir` itself, created if missing, but never its parents (a
// mistyped path must not leave a tree of folders behind). InputError naming `dir` otherwise.
void prepareFolder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    return;
  if (fs::exists(dir, ec))
    throw InputError(dir.string(), "(folder)", "exists and is not a folder");
  // "out/" names the folder out, whose parent is the current folder.
  const fs::path named = dir.has_filename() ? dir : dir.parent_path();
  const fs::path parent = named.has_parent_path() ? named.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError(dir.string(), "(folder)",
                     "cannot create the folder: " + parent.string() +
                         " is not an existing folder (only the named folder is created)");
  if (!fs::create_directory(dir, ec) && ec)
    throw InputError(dir.string(), "(folder)", "cannot create the folder: " + ec.message());
}

void writeCsv(database::Session& session, const std::vector<database::RunRecord>& runs,
              const std::filesystem::path& dir) {
  prepareFolder(dir);
  auto table = openCsv(dir / "runs.csv");
  table << "run,status,seed,population,generations,last_generation,evaluations,best_objective,"
           "EIy,EIz,GJ,mass\n";
  for (const auto& r : runs) {
    table << r.id << ',' << r.status << ',' << r.seed << ',' << r.population << ',' << r.generations
          << ',' << r.last_generation << ',' << r.evaluations << ',' << r.best_objective;
    for (const double x : r.best_design)
      table << ',' << x;
    table << '\n';
    auto history = openCsv(dir / ("run_" + std::to_string(r.id) + "_generations.csv"));
    history << "generation,best,mean,worst,failed,evaluations,EIy,EIz,GJ,mass,Fx,Fy,Fz,Mx,My,Mz\n";
    for (const auto& g : session.generations(r.id)) {
      history << g.generation << ',' << g.best << ',' << g.mean << ',' << g.worst << ',' << g.failed
              << ',' << g.evaluations;
      for (const double x : g.best_design)
        history << ',' << x;
      for (const double f : g.best_normalized)
        history << ',' << f;
      history << '\n';
    }
    auto responses = openCsv(dir / ("run_" + std::to_string(r.id) + "_responses.csv"));
    responses << "label,psi_deg,tip_flap,tip_lag,tip_torsion_deg,Fx,Fy,Fz,Mx,My,Mz\n";
    for (const auto& resp : session.responses(r.id)) {
      for (std::size_t k = 0; k < resp.psi.size(); ++k) {
        responses << '"' << resp.label << '"' << ',' << resp.psi[k] * kDeg << ','
                  << resp.tip_flap[k] << ',' << resp.tip_lag[k] << ','
                  << resp.tip_torsion[k] * kDeg;
        for (const double l : resp.hub_loads[k])
          responses << ',' << l;
        responses << '\n';
      }
    }
  }
}

// The line under a run that did not finish by itself: why it failed, or that it was interrupted.
void printWhy(const database::RunRecord& r) {
  if (r.status == "interrupted")
    std::printf(
        "      interrupted: its process ended before finishing it (optimize --resume --run "
        "%lld continues it)\n",
        r.id);
  if (!r.failure.empty())
    std::printf("      failed: %s\n", r.failure.c_str());
}

void printGeneration(const database::GenerationRecord& g) {
  std::printf("%4d %10.5f %10.5f %10.5f %6d %11lld\n", g.generation, g.best, g.mean, g.worst,
              g.failed, g.evaluations);
}

// --follow: the run's generations as they are committed by the process writing it (read-only,
// through SQLite's WAL), until the run is no longer running; its history first. Text lines as
// `report --run`, or with --json one JSON document a line: the run as followed, each generation,
// the run as it ended.
int followRun(const ReportOptions& o) {
  if (!o.csv.empty())
    throw InputError("--follow", "", "prints as the run goes: give --csv without it");
  auto session = database::Session::open(o.db, true);
  const auto runs = session.runs();
  if (runs.empty() && !o.run)
    throw InputError(o.db, "runs", "the session has no run to follow");
  const long long id = o.run ? *o.run : runs.back().id;
  database::RunRecord run = session.run(id);
  if (o.json) {
    std::cout << nlohmann::json{{"following", runJson(run)}}.dump() << std::endl;
  } else {
    std::printf("%s: run %lld (%s), seed %llu\n", o.db.c_str(), id, run.status.c_str(),
                static_cast<unsigned long long>(run.seed));
    std::printf("%4s %10s %10s %10s %6s %11s\n", "gen", "best", "mean", "worst", "failed",
                "evaluations");
    std::fflush(stdout);
  }
  int printed = -1;  // the last generation printed
  for (;;) {
    run = session.run(id);  // the status first: generations up to its end are then all stored
    for (const auto& g : session.generations(id)) {
      if (g.generation <= printed)
        continue;
      if (o.json)
        std::cout << nlohmann::json{{"generation", generationJson(g)}}.dump() << std::endl;
      else
        printGeneration(g);
      printed = g.generation;
    }
    std::fflush(stdout);
    if (run.status != "running")
      break;
    std::this_thread::sleep_for(kFollowInterval);
  }
  if (o.json) {
    std::cout << nlohmann::json{{"ended", runJson(run)}}.dump() << std::endl;
  } else {
    std::printf("run %lld %s: best %.5f after %lld evaluations\n", id, run.status.c_str(),
                run.best_objective, run.evaluations);
    printWhy(run);
  }
  return 0;
}

int runReport(const ReportOptions& o) {
  if (o.follow)
    return followRun(o);
  auto session = database::Session::open(o.db, true);
  std::vector<database::RunRecord> runs;
  if (o.run)
    runs.push_back(session.run(*o.run));
  else
    runs = session.runs();
  if (!o.csv.empty())
    writeCsv(session, runs, o.csv);
  nlohmann::json out;
  out["study"] = session.study().name;
  // A pareto run's final front (the last stored generation's).
  std::optional<study::StudySpec> pareto;
  std::vector<study::FrontPoint> front;
  std::vector<study::ConstraintValue> best_constraints;  // a constrained run's best's
  if (o.run) {
    const std::vector<double>& best = runs.front().best_design;
    if (best.size() == 4) {
      best_constraints =
          session.constraintValues(*o.run, model::DesignVector{best[0], best[1], best[2], best[3]});
    }
    if (!best_constraints.empty())
      out["best_constraints"] = constraintsJson(best_constraints);
    out["run"] = runJson(runs.front());
    out["generations"] = nlohmann::json::array();
    for (const auto& g : session.generations(*o.run))
      out["generations"].push_back(generationJson(g));
    study::StudySpec spec = session.runStudy(*o.run);
    if (spec.objective.kind == study::ObjectiveKind::Pareto) {
      front = session.front(*o.run, runs.front().last_generation);
      out["front_objectives"] = frontObjectiveNames(spec.objective);
      out["front"] = frontJson(front);
      pareto = std::move(spec);
    }
  } else {
    out["runs"] = nlohmann::json::array();
    for (const auto& r : runs)
      out["runs"].push_back(runJson(r));
  }
  if (o.json) {
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::printf("%s: %s\n", o.db.c_str(), out["study"].get<std::string>().c_str());
  if (!o.run) {
    std::printf("%4s  %-11s %6s %4s %9s %11s %10s\n", "run", "status", "seed", "pop", "gens",
                "evaluations", "best");
    for (const auto& r : runs) {
      std::printf("%4lld  %-11s %6llu %4d %4d/%-4d %11lld %10.5f\n", r.id, r.status.c_str(),
                  static_cast<unsigned long long>(r.seed), r.population, r.last_generation,
                  r.generations, r.evaluations, r.best_objective);
      printWhy(r);
    }
    return 0;
  }
  std::printf("run %lld (%s), seed %llu\n", runs.front().id, runs.front().status.c_str(),
              static_cast<unsigned long long>(runs.front().seed));
  printWhy(runs.front());
  std::printf("%4s %10s %10s %10s %6s %11s\n", "gen", "best", "mean", "worst", "failed",
              "evaluations");
  for (const auto& g : session.generations(*o.run))
    printGeneration(g);
  printConstraints(stdout, best_constraints);
  if (pareto) {
    std::printf("best, mean and worst are the first objective's (%s); ",
                study::kParetoObjectiveNames.at(pareto->objective.pareto.front()));
    printFront(stdout, pareto->objective, front);
  }
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Runs of a study session, or one run's history");
  cmd->add_option("--db", options->db, "Study session database (*.rotorstudy)")->required();
  cmd->add_option("--run", options->run, "One run's generation history");
  cmd->add_option("--csv", options->csv, "Also write the tables as CSV files into this folder");
  cmd->add_flag("--json", options->json,
                "Print one JSON document on stdout (with --follow: one a line)");
  cmd->add_flag("--follow", options->follow,
                "Print the run's generations (the last run, or --run) as another process "
                "commits them, until the run ends");
  cmd->callback([options, &runner] { runner.set([options] { return runReport(*options); }); });
}

}  // namespace rotorstudio::cli

// rotorstudio-cli reproduce: the paper's three cases with several seeds, its two
// cross-evaluations and the azimuthal responses, into one session database, and a report
// (DIR/results.md, the figures' CSV data and, with Qt, their PNG plots) from it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <variant>
#include <vector>

#include "commands.hpp"
#include "reproduction.hpp"
#include "reproduction_figures.hpp"
#include "results_report.hpp"
#include "rotorstudio/input_error.hpp"
#if ROTORSTUDIO_HAS_PLOTS
#include "rotorstudio/report/report_plots.hpp"
#endif

namespace rotorstudio::cli {

namespace {

struct ReproduceOptions {
  std::string db, out = "reproduction";
  bool quick = false, no_reference = false, json = false;
  int seeds = 3;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

std::string isoNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

std::string commandLine(const ReproduceOptions& o) {
  std::string c = "rotorstudio-cli reproduce";
  if (o.quick)
    c += " --quick";
  if (!o.quick && o.seeds != 3)
    c += " --seeds " + std::to_string(o.seeds);
  if (o.no_reference)
    c += " --no-reference";
  return c;
}

// Renders the figures as PNG if this build can; returns whether it did.
bool renderFigures(const std::vector<Figure>& figures, const std::filesystem::path& dir) {
#if ROTORSTUDIO_HAS_PLOTS
  const report::OffscreenSession session;
  for (const Figure& f : figures) {
    const std::string path = (dir / (f.stem + ".png")).string();
    std::visit([&](const auto& chart) { report::renderPng(chart, path); }, f.chart);
  }
  return true;
#else
  (void)figures;
  (void)dir;
  return false;
#endif
}

int runReproduce(const ReproduceOptions& o) {
  const std::filesystem::path dir = o.out;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("--out", "", "cannot create the directory " + dir.string());
  ReproductionSettings settings;
  settings.db = o.db.empty() ? dir / (o.quick ? "quick.rotorstudy" : "reproduction.rotorstudy")
                             : std::filesystem::path(o.db);
  settings.quick = o.quick;
  settings.seeds = o.seeds;
  settings.threads = o.threads;
  settings.reference = !o.no_reference;
  const Reproduction r = reproduce(
      settings, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  const std::vector<Figure> figures = reproductionFigures(r);
  for (const Figure& f : figures)
    writeFigureCsv(f, dir / (f.stem + ".csv"));
  ReportContext context;
  context.command = commandLine(o);
  context.date = isoNow();
  context.png = renderFigures(figures, dir);
  writeResultsMarkdown(r, figures, context, dir);
  writeResultsJson(r, dir);
  if (o.json) {
    std::printf("%s\n", resultsJson(r).dump(2).c_str());
    return 0;
  }
  std::printf("%s: %zu runs, %zu cross-evaluations, %zu figures, %.0f s\n",
              (dir / "results.md").string().c_str(), r.runs.size(), r.cross.size(), figures.size(),
              r.wall_s);
  for (const Conclusion& c : testConclusions(r, ConclusionBasis::PaperGa))
    std::printf("  %s %s\n", c.holds ? "holds:        " : "does not hold:", c.claim.c_str());
  return 0;
}

}  // namespace

void addReproduceCommand(CLI::App& app, CommandRunner& runner) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "The paper's cases I-III, its cross-evaluations and a results report");
  cmd->add_option("--db", options->db,
                  "Session database (default DIR/reproduction.rotorstudy; runs already in it are "
                  "reused)");
  cmd->add_option("--out", options->out, "Directory of results.md and the figures");
  cmd->add_flag("--quick", options->quick,
                "Population " + std::to_string(kQuickPopulation) + ", " +
                    std::to_string(kQuickGenerations) +
                    " generations, one seed per case: a few minutes");
  cmd->add_option("--seeds", options->seeds, "Seeds per case (default 3)");
  cmd->add_flag("--json", options->json, "Print results.json's document on stdout");
  cmd->add_flag("--no-reference", options->no_reference,
                std::string("Without the reference optimizer's run per case (") +
                    optim::kOptimizerNames[static_cast<std::size_t>(kReferenceOptimizer)] + ")");
  cmd->add_option("--threads", options->threads, "Evaluations in parallel");
  cmd->callback([options, &runner] { runner.set([options] { return runReproduce(*options); }); });
}

}  // namespace rotorstudio::cli

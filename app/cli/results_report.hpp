#pragma once
// results.md of a reproduction: the runs, the paper's numbers (docs/model.md section 10) beside
// ours for every case, the spread over seeds, the cross-evaluations, the three conclusions of the
// paper tested against our numbers, and the figures.
#include <filesystem>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reproduction.hpp"
#include "reproduction_figures.hpp"

namespace rotorstudio::cli {

struct ReportContext {
  std::string command;  // the command line that produced it
  std::string date;     // ISO date and time of the run
  bool png = false;     // whether the figures were rendered as PNG (else CSV only)
};

// One verdict of the paper's conclusions: computed from the numbers, never asserted.
struct Conclusion {
  std::string claim;     // the paper's words, shortened
  bool holds = false;    // whether our numbers show it
  std::string evidence;  // the numbers behind the verdict
};

// Which runs the verdicts are computed from: the paper's GA with each study's own seed (the
// primary runs and their cross-evaluations), or the best design any run found per case.
enum class ConclusionBasis { PaperGa, BestFound };

std::vector<Conclusion> testConclusions(const Reproduction& r, ConclusionBasis basis);

// The runs, cross-evaluations and verdicts as numbers (results.json, `reproduce --json`).
nlohmann::json resultsJson(const Reproduction& r);

// Writes dir/results.json: the runs, cross-evaluations and verdicts as numbers, for scripts and
// tests (throws std::runtime_error naming the file if it cannot).
void writeResultsJson(const Reproduction& r, const std::filesystem::path& dir);

// Writes dir/results.md (throws std::runtime_error naming the file if it cannot).
void writeResultsMarkdown(const Reproduction& r, const std::vector<Figure>& figures,
                          const ReportContext& context, const std::filesystem::path& dir);

}  // namespace rotorstudio::cli

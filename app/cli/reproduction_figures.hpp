#pragma once
// The figures of the reproduction report (the paper's Fig. 1-12) as plain chart data: the CSV
// files are written from it always, the PNG files when the CLI is built with Qt and Qwt
// (rotorstudio_report).
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "reproduction.hpp"
#include "rotorstudio/report/charts.hpp"

namespace rotorstudio::cli {

struct Figure {
  std::string stem;     // file name without extension, e.g. "fig01_case1_reductions"
  std::string caption;  // one sentence: what it shows and what the paper's figure is
  std::variant<report::BarChart, report::LineChart> chart;
};

// Fig. 1, 2, 4: per-load reductions of each case, one series per seed; Fig. 3, 5: the
// cross-evaluations; Fig. 6: the optimal designs over the baseline, ours and the paper's;
// Fig. 7-9: tip flap, lag and torsion over azimuth; Fig. 10-12: hub My, Mx, Fz over azimuth
// (baseline and optimum, linear and free wake).
std::vector<Figure> reproductionFigures(const Reproduction& r);

// The chart's data as CSV (bar: category then one column per series; line: one block of
// x,y columns per curve, padded). Throws std::runtime_error naming the file if it cannot be
// written.
void writeFigureCsv(const Figure& figure, const std::filesystem::path& file);

}  // namespace rotorstudio::cli

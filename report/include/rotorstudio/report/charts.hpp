#pragma once
// The report's chart data (plain values, no Qt): what report_plots.hpp renders as PNG and what
// the CLI writes as CSV in builds with or without Qt.
#include <string>
#include <vector>

namespace rotorstudio::report {

// Grouped bars: one group per category, one bar per series. Values may be negative (e.g. percent
// reductions); a zero baseline is always drawn and in view.
struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;      // e.g. Fx Fy Fz Mx My Mz
  std::vector<std::string> series;          // legend entries
  std::vector<std::vector<double>> values;  // [series][category]
  std::string x_label = {};                 // bottom axis title; none when empty
};

struct Curve {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Curve> curves;
};

}  // namespace rotorstudio::report

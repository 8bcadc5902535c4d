#include "reproduction_figures.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The paper's optimal designs (docs/model.md section 10), Eq. 18 and Section 6.
constexpr std::array<std::array<double, 4>, 3> kPaperOptima = {{{0.0122, 0.0189, 0.00689, 1.09},
                                                                {0.0120, 0.0206, 0.005965, 1.15},
                                                                {0.0124, 0.0306, 0.00633, 1.16}}};

std::vector<std::string> loadNames() {
  return {loads::kLoadNames.begin(), loads::kLoadNames.end()};
}

std::vector<double> toVector(const std::array<double, 6>& a) {
  return {a.begin(), a.end()};
}

Figure caseReductions(const Reproduction& r, int case_number, const std::string& stem,
                      const std::string& title, const std::string& caption) {
  report::BarChart chart;
  chart.title = title;
  chart.y_label = "4/rev reduction against the baseline (%)";
  chart.categories = loadNames();
  for (const CaseRun& run : r.runs) {
    if (run.case_number != case_number)
      continue;
    chart.series.push_back(run.name());
    chart.values.push_back(toVector(run.reduction));
  }
  return {stem, caption, chart};
}

Figure crossReductions(const CrossEvaluation& c, const std::string& stem,
                       const std::string& caption) {
  report::BarChart chart;
  chart.title = c.label;
  chart.y_label = "4/rev reduction against the baseline, same inflow (%)";
  chart.categories = loadNames();
  chart.series = {c.converged ? c.label : c.label + " (did not trim)"};
  chart.values = {toVector(c.reduction)};
  return {stem, caption, chart};
}

Figure designs(const Reproduction& r) {
  report::BarChart chart;
  chart.title = "Optimal designs over the baseline";
  chart.y_label = "X / X_baseline";
  chart.categories = {model::kDesignVariableNames.begin(), model::kDesignVariableNames.end()};
  const char* numerals[] = {"I", "II", "III"};
  for (int c = 1; c <= 3; ++c) {
    const CaseRun& run = r.primary(c);
    const auto x = run.best_design.asArray(), b = run.baseline_design.asArray();
    std::vector<double> ours, paper;
    for (std::size_t i = 0; i < 4; ++i) {
      ours.push_back(x[i] / b[i]);
      paper.push_back(kPaperOptima[static_cast<std::size_t>(c - 1)][i] / b[i]);
    }
    chart.series.push_back(std::string("case ") + numerals[c - 1] + ", ours");
    chart.values.push_back(ours);
    chart.series.push_back(std::string("case ") + numerals[c - 1] + ", paper");
    chart.values.push_back(paper);
  }
  return {"fig06_designs",
          "Fig. 6: the optimal design variables of the three cases (study seed) and the paper's, "
          "over the baseline.",
          chart};
}

// One azimuthal quantity of every response set (baseline dashed).
template <class Value>
Figure azimuthFigure(const Reproduction& r, const std::string& stem, const std::string& title,
                     const std::string& y_label, const std::string& caption, Value value) {
  report::LineChart chart;
  chart.title = title;
  chart.x_label = "azimuth (deg)";
  chart.y_label = y_label;
  for (const ResponseCurves& c : r.responses) {
    report::Curve curve;
    curve.label = c.label;
    curve.dashed = !c.optimum;
    for (std::size_t k = 0; k < c.psi.size(); ++k) {
      curve.x.push_back(c.psi[k] * kDeg);
      curve.y.push_back(value(c, k));
    }
    chart.curves.push_back(std::move(curve));
  }
  return {stem, caption, chart};
}

std::string responsesCaption(const std::string& figure, const std::string& what) {
  return figure + ": " + what +
         " over azimuth, baseline (dashed) and optimum, linear inflow (case II) and free wake "
         "(case III), with the cross-evaluated optima.";
}

void writeBarCsv(const report::BarChart& chart, std::ostream& out) {
  out << "category";
  for (const std::string& s : chart.series)
    out << ',' << s;
  out << '\n';
  for (std::size_t i = 0; i < chart.categories.size(); ++i) {
    out << chart.categories[i];
    for (const std::vector<double>& v : chart.values)
      out << ',' << v.at(i);
    out << '\n';
  }
}

void writeLineCsv(const report::LineChart& chart, std::ostream& out) {
  std::size_t rows = 0;
  for (const report::Curve& c : chart.curves) {
    out << (&c == &chart.curves.front() ? "" : ",") << '"' << c.label << " x\",\"" << c.label
        << " y\"";
    rows = std::max(rows, c.x.size());
  }
  out << '\n';
  for (std::size_t k = 0; k < rows; ++k) {
    for (const report::Curve& c : chart.curves) {
      if (&c != &chart.curves.front())
        out << ',';
      if (k < c.x.size())
        out << c.x[k] << ',' << c.y[k];
      else
        out << ',';
    }
    out << '\n';
  }
}

}  // namespace

std::vector<Figure> reproductionFigures(const Reproduction& r) {
  std::vector<Figure> f;
  f.push_back(caseReductions(r, 1, "fig01_case1_reductions",
                             "Case I: Euclidean norm, linear inflow",
                             "Fig. 1: case I (Euclidean norm, linear inflow), the 4/rev reductions "
                             "of the best design of each run."));
  f.push_back(caseReductions(r, 2, "fig02_case2_reductions", "Case II: min-max, linear inflow",
                             "Fig. 2: case II (min-max, linear inflow), the 4/rev reductions of "
                             "the best design of each run."));
  f.push_back(crossReductions(r.cross.at(0), "fig03_case2_optimum_free_wake",
                              "Fig. 3: the case-II optimum (study seed) evaluated with the free "
                              "wake, against the free-wake baseline."));
  f.push_back(caseReductions(r, 3, "fig04_case3_reductions", "Case III: min-max, free wake",
                             "Fig. 4: case III (min-max, free wake), the 4/rev reductions of the "
                             "best design of each run."));
  f.push_back(crossReductions(r.cross.at(1), "fig05_case3_optimum_linear",
                              "Fig. 5: the case-III optimum (study seed) evaluated with linear "
                              "inflow, against the linear-inflow baseline."));
  f.push_back(designs(r));
  const auto tip = [](const std::vector<double> ResponseCurves::*member) {
    return [member](const ResponseCurves& c, std::size_t k) { return (c.*member)[k]; };
  };
  f.push_back(azimuthFigure(r, "fig07_tip_flap", "Tip flap response", "w / R",
                            responsesCaption("Fig. 7", "tip flap displacement w/R"),
                            tip(&ResponseCurves::tip_flap)));
  f.push_back(azimuthFigure(r, "fig08_tip_lag", "Tip lag response", "v / R",
                            responsesCaption("Fig. 8", "tip lag displacement v/R"),
                            tip(&ResponseCurves::tip_lag)));
  const auto torsion = [](const ResponseCurves& c, std::size_t k) {
    return c.tip_torsion[k] * kDeg;
  };
  f.push_back(azimuthFigure(r, "fig09_tip_torsion", "Tip torsion response", "elastic twist (deg)",
                            responsesCaption("Fig. 9", "tip elastic torsion"), torsion));
  const auto hub = [](std::size_t component) {
    return
        [component](const ResponseCurves& c, std::size_t k) { return c.hub_loads[k][component]; };
  };
  f.push_back(azimuthFigure(r, "fig10_hub_My", "Hub pitching moment My", "My (m0 Omega^2 R^3)",
                            responsesCaption("Fig. 10", "fixed-frame hub pitching moment My"),
                            hub(loads::kMy)));
  f.push_back(azimuthFigure(r, "fig11_hub_Mx", "Hub rolling moment Mx", "Mx (m0 Omega^2 R^3)",
                            responsesCaption("Fig. 11", "fixed-frame hub rolling moment Mx"),
                            hub(loads::kMx)));
  f.push_back(azimuthFigure(r, "fig12_hub_Fz", "Hub vertical force Fz", "Fz (m0 Omega^2 R^2)",
                            responsesCaption("Fig. 12", "fixed-frame hub vertical force Fz"),
                            hub(loads::kFz)));
  return f;
}

void writeFigureCsv(const Figure& figure, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out)
    throw std::runtime_error(file.string() + ": cannot be written");
  out.precision(10);
  if (const auto* bar = std::get_if<report::BarChart>(&figure.chart))
    writeBarCsv(*bar, out);
  else
    writeLineCsv(std::get<report::LineChart>(figure.chart), out);
  if (!out)
    throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace rotorstudio::cli

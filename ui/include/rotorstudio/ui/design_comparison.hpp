#pragma once
// Designs compared side by side (the Explore tab): the baseline of a study and other designs,
// each evaluated with the study's model (rotor, inflow, aerodynamics), with their 4/rev loads,
// the reductions against the baseline and the study's objective. compareDesigns is a plain
// function, run off the GUI thread by DesignEvaluator.
#include <QString>

#include <array>
#include <optional>
#include <stop_token>
#include <vector>

#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/airloads_plots.hpp"
#include "rotorstudio/ui/tip_vortex_plot.hpp"

namespace rotorstudio::ui {

struct NamedDesign {
  QString label;
  model::DesignVector design;
};

struct ComparisonColumn {
  QString label;
  study::DesignResult result;
  std::array<double, 6> reduction_percent{};  // against the baseline column (0 for itself)
  double objective = 0.0;                     // the study's; +infinity when not trimmed
  study::ConstraintReport constraints;        // the study's constraints at the design
};

struct Comparison {
  QString model;  // "Linear (Drees) inflow, quasi-steady aerodynamics" (what was evaluated)
  std::vector<ComparisonColumn> columns;           // the baseline first, then the designs in order
  std::vector<study::ConstraintInfo> constraints;  // the study's, in report order (may be none)
  DesignAirloads airloads;  // of the last design, when it converged (else empty)
  // The last design's free wake (its inflow named; a geometry when it converged with the free
  // wake).
  DesignWake wake;
};

// What a model evaluates, for titles and tables: "Linear (Drees) inflow, quasi-steady
// aerodynamics".
QString modelName(const model::AnalysisSettings& analysis);

// Evaluates the study's baseline, then each design (warm-started from the baseline), the last
// one in detail, keeping its sectional airloads (not from the cache, so that it has them). Returns
// nullopt when `stop` is requested (checked between evaluations). Throws what the engine
// throws: InputError for a study or design it refuses, std::runtime_error when the baseline
// does not trim (no reference then).
// Whether column `k` (not the baseline's) trimmed with an objective above the baseline's: under
// the model compared the design is worse than the one it started from (J > 1 for the min-max
// objective), as a design optimized with one inflow may be under another.
bool worseThanBaseline(const Comparison& comparison, std::size_t k);
// The warning for such a column: "<sign> best of run 2: J 1.0832 above the baseline's 1.0000
// (<model>): worse than the baseline".
QString worseThanBaselineText(const Comparison& comparison, std::size_t k);

std::optional<Comparison> compareDesigns(const study::StudySpec& study,
                                         const std::vector<NamedDesign>& designs,
                                         std::stop_token stop);

}  // namespace rotorstudio::ui

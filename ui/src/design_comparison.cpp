#include "rotorstudio/ui/design_comparison.hpp"

#include <QLocale>
#include <QObject>

#include <cmath>
#include <exception>

#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/ui/choice_box.hpp"

namespace rotorstudio::ui {

QString modelName(const model::AnalysisSettings& a) {
  return QObject::tr("%1 inflow, %2 aerodynamics")
      .arg(labelOf(a.inflow), labelOf(a.aerodynamics).toLower());
}

bool worseThanBaseline(const Comparison& comparison, std::size_t k) {
  if (k == 0 || k >= comparison.columns.size())
    return false;
  const ComparisonColumn& c = comparison.columns[k];
  const double reference = comparison.columns.front().objective;
  return c.result.converged && std::isfinite(c.objective) && std::isfinite(reference) &&
         c.objective > reference * (1.0 + 1e-9);
}

QString worseThanBaselineText(const Comparison& comparison, std::size_t k) {
  const QLocale locale = QLocale::c();
  return QObject::tr("\u26a0 %1: J %2 above the baseline's %3 (%4): worse than the baseline")
      .arg(comparison.columns[k].label, locale.toString(comparison.columns[k].objective, 'f', 4),
           locale.toString(comparison.columns.front().objective, 'f', 4), comparison.model);
}

std::optional<Comparison> compareDesigns(const study::StudySpec& study,
                                         const std::vector<NamedDesign>& designs,
                                         std::stop_token stop) {
  study::StudyRunner runner(study);
  Comparison out;
  out.model = modelName(study.rotor.analysis);
  out.wake.inflow = labelOf(study.rotor.analysis.inflow);
  out.wake.blades = study.rotor.blades;
  const auto keepWake = [&out](const QString& label, const aeroelastic::Evaluation& e) {
    out.wake.label = label;
    if (e.wake.used)
      out.wake.geometry = e.wake.geometry;
  };
  out.constraints = study::activeConstraints(study.constraints);
  const study::DesignResult baseline = runner.baseline();
  // Over several flight conditions the study's objective combines them (evaluated through the
  // runner's cache); the loads shown are the primary condition's.
  const bool conditions = study.conditions.size() > 1;
  const auto column = [&](const QString& label, const study::DesignResult& r) {
    return ComparisonColumn{
        label, r, study::reductionPercent(r.normalized, baseline.normalized),
        conditions ? runner.objective(r.design) : study::objectiveOf(r, study.objective, baseline),
        runner.constraints(r)};
  };
  out.columns.push_back(column(QObject::tr("baseline"), baseline));
  for (std::size_t i = 0; i < designs.size(); ++i) {
    if (stop.stop_requested())
      return std::nullopt;
    const NamedDesign& d = designs[i];
    if (i + 1 < designs.size()) {
      out.columns.push_back(column(d.label, runner.evaluate(d.design)));
      continue;
    }
    if (d.design == baseline.design) {  // the baseline's own result and airloads
      const aeroelastic::Evaluation& e = runner.baselineEvaluation();
      out.airloads = {d.label, e.airloads, e.psi};
      keepWake(d.label, e);
      out.columns.push_back(column(d.label, baseline));
      continue;
    }
    study::DesignResult r;
    try {
      aeroelastic::Evaluation e = runner.evaluateInDetail(d.design, {}, true);
      r = study::toDesignResult(d.design, e);
      if (r.converged) {
        keepWake(d.label, e);
        out.airloads = {d.label, std::move(e.airloads), std::move(e.psi)};
      }
    } catch (const std::exception& e) {  // a failed design, as StudyRunner::evaluate makes it
      r.design = d.design;
      r.failure = e.what();
    }
    out.columns.push_back(column(d.label, r));
  }
  return out;
}

}  // namespace rotorstudio::ui

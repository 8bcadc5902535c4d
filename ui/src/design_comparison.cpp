#include "rotorstudio/ui/design_comparison.hpp"

#include <QObject>

#include "rotorstudio/study/study_runner.hpp"

namespace rotorstudio::ui {

namespace {

QString modelName(const model::AnalysisSettings& a) {
  return QStringLiteral("%1 inflow, %2")
      .arg(QString::fromLatin1(model::nameOf(a.inflow)),
           QString::fromLatin1(model::nameOf(a.aerodynamics)));
}

}  // namespace

std::optional<Comparison> compareDesigns(const study::StudySpec& study,
                                         const std::vector<NamedDesign>& designs,
                                         std::stop_token stop) {
  study::StudyRunner runner(study);
  Comparison out;
  out.model = modelName(study.rotor.analysis);
  const study::DesignResult baseline = runner.baseline();
  const auto column = [&](const QString& label, const study::DesignResult& r) {
    return ComparisonColumn{label, r, study::reductionPercent(r.normalized, baseline.normalized),
                            study::objectiveOf(r, study.objective, baseline.normalized)};
  };
  out.columns.push_back(column(QObject::tr("baseline"), baseline));
  for (const NamedDesign& d : designs) {
    if (stop.stop_requested())
      return std::nullopt;
    out.columns.push_back(column(d.label, runner.evaluate(d.design)));
  }
  return out;
}

}  // namespace rotorstudio::ui

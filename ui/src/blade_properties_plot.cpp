#include "rotorstudio/ui/blade_properties_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QPen>
#include <QVector>

#include <exception>

#include "rotorstudio/ui/design_colours.hpp"

namespace rotorstudio::ui {

namespace {

struct Property {
  double model::SectionProperties::*value;
  QwtAxisId axis;
  const char* unit;  // for the CSV header
};

const std::array<Property, 4> kProperties = {{
    {&model::SectionProperties::EIy, QwtAxis::YLeft, "m0 Omega^2 R^4"},
    {&model::SectionProperties::EIz, QwtAxis::YLeft, "m0 Omega^2 R^4"},
    {&model::SectionProperties::GJ, QwtAxis::YLeft, "m0 Omega^2 R^4"},
    {&model::SectionProperties::mass, QwtAxis::YRight, "m0"},
}};

void setSamples(QwtPlotCurve* curve, const std::vector<model::SectionProperties>& sections,
                double model::SectionProperties::*value) {
  QVector<QPointF> points;
  for (const model::SectionProperties& s : sections)
    points.push_back(QPointF(s.x, s.*value));
  curve->setSamples(points);
}

}  // namespace

BladePropertiesPlot::BladePropertiesPlot(QWidget* parent)
    : LivePlot(tr("Blade properties along the span"), parent) {
  setObjectName(QStringLiteral("bladePropertiesPlot"));
  setAxisTitle(QwtAxis::XBottom, tr("station r/R"));
  setAxisScale(QwtAxis::XBottom, 0.0, 1.0);
  setAxisTitle(QwtAxis::YLeft, tr("EIy, EIz, GJ (m\u2080\u03a9\u00b2R\u2074)"));
  setAxisVisible(QwtAxis::YRight, true);
  setAxisTitle(QwtAxis::YRight, tr("mass per length (m\u2080)"));
  for (std::size_t k = 0; k < kProperties.size(); ++k) {
    const QString name = QString::fromLatin1(model::kDesignVariableNames[k]);
    baseline_[k] = new QwtPlotCurve(tr("%1 baseline").arg(name));
    baseline_[k]->setPen(designColours()[k], 1.5, Qt::DashLine);
    design_[k] = new QwtPlotCurve(tr("%1 design").arg(name));
    design_[k]->setPen(designColours()[k], 2.0, Qt::SolidLine);
    for (QwtPlotCurve* curve : {baseline_[k], design_[k]}) {
      curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
      curve->setYAxis(kProperties[k].axis);
      curve->attach(this);
    }
  }
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
}

void BladePropertiesPlot::setBlade(const model::RotorSpec& rotor,
                                   const std::optional<model::DesignVector>& design,
                                   const QString& label) {
  baseline_sections_ = rotor.sections;
  design_sections_.clear();
  QString footer = tr("dashed: the rotor's blade (baseline)");
  if (design) {
    try {
      design_sections_ = model::applyDesign(rotor, *design, "design").sections;
      footer += tr("; solid: %1").arg(label);
    } catch (const std::exception& e) {
      footer = tr("%1 not shown: %2").arg(label, QString::fromStdString(e.what()));
    }
  }
  for (std::size_t k = 0; k < kProperties.size(); ++k) {
    setSamples(baseline_[k], baseline_sections_, kProperties[k].value);
    setSamples(design_[k], design_sections_, kProperties[k].value);
  }
  setFooter(footer);
  markDirty();
}

QString BladePropertiesPlot::csv() const {
  QString out = QStringLiteral("r_over_R");
  for (std::size_t k = 0; k < kProperties.size(); ++k) {
    out += QStringLiteral(",%1 baseline (%2),%1 design (%2)")
               .arg(QString::fromLatin1(model::kDesignVariableNames[k]),
                    QString::fromLatin1(kProperties[k].unit));
  }
  out += QLatin1Char('\n');
  for (std::size_t i = 0; i < baseline_sections_.size(); ++i) {
    out += csvNumber(baseline_sections_[i].x);
    for (const Property& p : kProperties) {
      out += QLatin1Char(',') + csvNumber(baseline_sections_[i].*p.value) + QLatin1Char(',');
      if (i < design_sections_.size())
        out += csvNumber(design_sections_[i].*p.value);
    }
    out += QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui

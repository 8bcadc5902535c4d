#include "rotorstudio/ui/front_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>

#include <QMouseEvent>
#include <QPen>
#include <QVector>

#include <cmath>
#include <utility>

#include "rotorstudio/study/pareto_objectives.hpp"

namespace rotorstudio::ui {

namespace {
constexpr double kPickRadiusPx = 8.0;

QPointF pointOf(const study::FrontPoint& p) {
  return {p.objectives.at(0), p.objectives.at(1)};
}
}  // namespace

FrontPlot::FrontPlot(QWidget* parent) : LivePlot(tr("Pareto front"), parent) {
  setObjectName(QStringLiteral("frontPlot"));
  baseline_ = new QwtPlotMarker(tr("baseline"));
  baseline_->setValue(1.0, 1.0);
  baseline_->setSymbol(
      new QwtSymbol(QwtSymbol::Cross, QBrush(), QPen(Qt::black, 2.0), QSize(11, 11)));
  baseline_->setItemAttribute(QwtPlotItem::Legend, true);
  baseline_->attach(this);
  earlier_ = new QwtPlotCurve(tr("earlier generations' fronts"));
  earlier_->setStyle(QwtPlotCurve::NoCurve);
  earlier_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(190, 190, 190)),
                                    QPen(QColor(160, 160, 160)), QSize(5, 5)));
  earlier_->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  earlier_->attach(this);
  latest_ = new QwtPlotCurve(tr("latest front"));
  latest_->setPen(QColor(31, 119, 180), 1.0, Qt::DashLine);
  latest_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(31, 119, 180)),
                                   QPen(QColor(20, 80, 130)), QSize(8, 8)));
  latest_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  latest_->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  latest_->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  canvas()->installEventFilter(this);
  canvas()->setToolTip(tr("Click a point of the latest front to open its design in Explore"));
  study::ObjectiveSpec two;
  two.pareto = {0, 1};
  setObjectives(two);
  clear();
}

void FrontPlot::setObjectives(const study::ObjectiveSpec& objective) {
  names_.clear();
  for (const std::size_t name : objective.pareto)
    names_.push_back(QString::fromLatin1(study::kParetoObjectiveNames.at(name)));
  if (objective.pareto.size() >= 2) {
    setAxisTitle(QwtAxis::XBottom,
                 QString::fromStdString(study::paretoObjectiveLabel(objective.pareto[0])));
    setAxisTitle(QwtAxis::YLeft,
                 QString::fromStdString(study::paretoObjectiveLabel(objective.pareto[1])));
  }
  markDirty();
}

void FrontPlot::clear() {
  fronts_.clear();
  updateCurves();
}

void FrontPlot::append(GenerationFront front) {
  while (!fronts_.empty() && fronts_.back().generation >= front.generation)
    fronts_.pop_back();
  fronts_.push_back(std::move(front));
  updateCurves();
}

void FrontPlot::setHistory(std::vector<GenerationFront> fronts) {
  fronts_ = std::move(fronts);
  updateCurves();
}

void FrontPlot::updateCurves() {
  QVector<QPointF> earlier, latest;
  for (std::size_t g = 0; g < fronts_.size(); ++g) {
    for (const study::FrontPoint& p : fronts_[g].points)
      (g + 1 == fronts_.size() ? latest : earlier).push_back(pointOf(p));
  }
  earlier_->setSamples(earlier);
  latest_->setSamples(latest);
  baseline_->setVisible(!fronts_.empty());
  setAxisAutoScale(QwtAxis::XBottom, true);
  setAxisAutoScale(QwtAxis::YLeft, true);
  setHasData(!fronts_.empty());
  markDirty();
}

std::optional<std::size_t> FrontPlot::pointAt(const QPoint& canvas_position) const {
  if (fronts_.empty())
    return std::nullopt;
  std::optional<std::size_t> nearest;
  double best = kPickRadiusPx;
  const auto& points = fronts_.back().points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const QPointF f = pointOf(points[i]);
    const double dx = transform(QwtAxis::XBottom, f.x()) - canvas_position.x();
    const double dy = transform(QwtAxis::YLeft, f.y()) - canvas_position.y();
    const double d = std::hypot(dx, dy);
    if (d <= best) {
      best = d;
      nearest = i;
    }
  }
  return nearest;
}

bool FrontPlot::eventFilter(QObject* watched, QEvent* event) {
  if (watched == canvas() && event->type() == QEvent::MouseButtonRelease) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->button() == Qt::LeftButton) {
      if (const auto i = pointAt(mouse->position().toPoint())) {
        emit designChosen(fronts_.back().points[*i].design);
        return true;
      }
    }
  }
  return LivePlot::eventFilter(watched, event);
}

QString FrontPlot::csv() const {
  QString out = QStringLiteral("generation,latest");
  for (const QString& name : names_)
    out += QLatin1Char(',') + name + QStringLiteral("_over_baseline");
  out += QStringLiteral(",EIy,EIz,GJ,mass\n");
  for (std::size_t g = 0; g < fronts_.size(); ++g) {
    for (const study::FrontPoint& p : fronts_[g].points) {
      out += QString::number(fronts_[g].generation) + QLatin1Char(',') +
             QLatin1Char(g + 1 == fronts_.size() ? '1' : '0');
      for (const double f : p.objectives)
        out += QLatin1Char(',') + csvNumber(f);
      for (const double x : p.design.asArray())
        out += QLatin1Char(',') + csvNumber(x);
      out += QLatin1Char('\n');
    }
  }
  return out;
}

}  // namespace rotorstudio::ui

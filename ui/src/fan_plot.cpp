#include "rotorstudio/ui/fan_plot.hpp"

#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QLocale>
#include <QPen>
#include <QStringList>
#include <QVector>
#include <QtConcurrent/QtConcurrentRun>

#include <array>
#include <exception>

#include "rotorstudio/structure/blade_model.hpp"

namespace rotorstudio::ui {

namespace {

constexpr int kExcitations = 6;   // the 1/rev ... 6/rev lines
constexpr double kHighest = 8.0;  // per rev: the top of the frequency axis

QColor colourOf(structure::ModeKind kind) {
  switch (kind) {
    case structure::ModeKind::Flap:
      return {31, 119, 180};
    case structure::ModeKind::Lag:
      return {44, 160, 44};
    case structure::ModeKind::Torsion:
      return {214, 39, 40};
    case structure::ModeKind::Axial:
      break;
  }
  return {127, 127, 127};
}

// The point of the sweep nearest the nominal rotor speed.
const structure::FanPoint& nominalPoint(const std::vector<structure::FanPoint>& points) {
  const auto* nearest = &points.front();
  for (const auto& p : points) {
    if (std::abs(p.omega_ratio - 1.0) < std::abs(nearest->omega_ratio - 1.0))
      nearest = &p;
  }
  return *nearest;
}

}  // namespace

FanPlot::FanPlot(QWidget* parent) : LivePlot(tr("Fan plot"), parent) {
  setObjectName(QStringLiteral("fanPlot"));
  setAxisTitle(QwtAxis::XBottom, tr("rotor speed / nominal"));
  setAxisTitle(QwtAxis::YLeft, tr("frequency (/rev)"));
  setAxisScale(QwtAxis::XBottom, kFrom, kTo);
  setAxisScale(QwtAxis::YLeft, 0.0, kHighest);
  for (int n = 1; n <= kExcitations; ++n) {
    auto* line = new QwtPlotCurve(tr("%1/rev").arg(n));
    line->setPen(QColor(170, 170, 170), 1.0, Qt::DashLine);
    line->setSamples(QVector<QPointF>{{kFrom, n * kFrom}, {kTo, n * kTo}});
    line->setItemAttribute(QwtPlotItem::AutoScale, false);
    line->attach(this);
  }
  watcher_ = new QFutureWatcher<Result>(this);
  connect(watcher_, &QFutureWatcher<Result>::finished, this, &FanPlot::onFinished);
}

FanPlot::~FanPlot() {
  pending_.reset();
  watcher_->waitForFinished();
}

QString FanPlot::designTitle(const model::RotorSpec& rotor, const model::DesignVector& design,
                             const QString& label) {
  const auto x = design.asArray();
  const auto baseline = model::baselineDesign(rotor).asArray();
  if (x == baseline)
    return tr("Fan plot: %1").arg(label);
  QStringList ratios;
  for (std::size_t k = 0; k < 4; ++k) {
    ratios << QStringLiteral("%1 %2").arg(QString::fromLatin1(model::kDesignVariableNames[k]),
                                          QLocale::c().toString(x[k] / baseline[k], 'f', 2));
  }
  return tr("Fan plot: %1 (%2 \u00d7 baseline)").arg(label, ratios.join(QStringLiteral(", ")));
}

void FanPlot::showDesign(const model::RotorSpec& rotor, const model::DesignVector& design,
                         const QString& label) {
  Request request{rotor, design, designTitle(rotor, design, label)};
  if (busy_)
    pending_ = std::move(request);
  else
    start(std::move(request));
}

FanPlot::Result FanPlot::sweep(const Request& request) {
  Result result;
  try {
    const model::RotorSpec rotor = model::applyDesign(request.rotor, request.design, "design");
    const structure::BladeModel blade(rotor);
    result.points = structure::fanSweep(blade, rotor.analysis.modes, kFrom, kTo, kStep);
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

void FanPlot::start(Request request) {
  busy_ = true;
  running_title_ = request.title;
  watcher_->setFuture(QtConcurrent::run([request = std::move(request)] { return sweep(request); }));
}

void FanPlot::onFinished() {
  busy_ = false;
  const Result result = watcher_->result();
  points_ = result.points;
  error_ = result.error;
  setTitle(running_title_);
  updateCurves();
  if (pending_) {
    Request next = std::move(*pending_);
    pending_.reset();
    start(std::move(next));
  }
  emit computed();
}

void FanPlot::updateCurves() {
  for (QwtPlotCurve* curve : mode_curves_) {
    curve->detach();
    delete curve;
  }
  mode_curves_.clear();
  setFooter(error_.isEmpty() ? tr("flap blue, lag green, torsion red, axial grey; dashed: n/rev")
                             : error_);
  if (points_.empty()) {
    markDirty();
    return;
  }
  const structure::FanPoint& nominal = nominalPoint(points_);
  for (std::size_t m = 0; m < nominal.frequencies.size(); ++m) {
    QVector<QPointF> samples;
    for (const auto& p : points_) {
      if (m < p.frequencies.size())
        samples.push_back(QPointF(p.omega_ratio, p.frequencies[m]));
    }
    auto* curve =
        new QwtPlotCurve(tr("mode %1 (%2)")
                             .arg(m + 1)
                             .arg(QString::fromLatin1(structure::toString(nominal.kinds[m]))));
    curve->setPen(colourOf(nominal.kinds[m]), 2.0);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setSamples(samples);
    curve->attach(this);
    mode_curves_.push_back(curve);
  }
  markDirty();
}

QString FanPlot::csv() const {
  QString out = QStringLiteral("omega_ratio");
  if (points_.empty())
    return out + QLatin1Char('\n');
  // Each mode named by its kind at the nominal speed, as the curves are coloured.
  const structure::FanPoint& nominal = nominalPoint(points_);
  for (std::size_t m = 0; m < nominal.frequencies.size(); ++m) {
    out += QStringLiteral(",mode%1_%2_per_rev")
               .arg(m + 1)
               .arg(QString::fromLatin1(structure::toString(nominal.kinds[m])));
  }
  out += QLatin1Char('\n');
  for (const auto& p : points_) {
    out += csvNumber(p.omega_ratio);
    for (double f : p.frequencies)
      out += QLatin1Char(',') + csvNumber(f);
    out += QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui

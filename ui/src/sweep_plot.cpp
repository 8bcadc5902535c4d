#include "rotorstudio/ui/sweep_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QStringList>
#include <QVector>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::ui {

namespace {

const std::array<QColor, 6> kLoadColours = {QColor(31, 119, 180),  QColor(255, 127, 14),
                                            QColor(44, 160, 44),   QColor(214, 39, 40),
                                            QColor(148, 103, 189), QColor(140, 86, 75)};
const std::array<Qt::PenStyle, 4> kDesignLines = {Qt::DashLine, Qt::SolidLine, Qt::DotLine,
                                                  Qt::DashDotLine};
const std::array<QwtSymbol::Style, 4> kDesignMarkers = {QwtSymbol::Ellipse, QwtSymbol::Rect,
                                                        QwtSymbol::Triangle, QwtSymbol::Diamond};

// A curve whose non-finite samples are gaps: the finite runs between them are drawn apart (a
// run of one point is its marker alone), and the scale is that of the finite samples.
class GappedCurve : public QwtPlotCurve {
 public:
  using QwtPlotCurve::QwtPlotCurve;

  QRectF boundingRect() const override {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (std::size_t i = 0; i < dataSize(); ++i) {
      const QPointF p = sample(static_cast<int>(i));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        continue;
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    if (x0 > x1)
      return QRectF(1.0, 1.0, -2.0, -2.0);  // invalid: no say in the scale
    return QRectF(x0, y0, x1 - x0, y1 - y0);
  }

  void drawSeries(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                  const QRectF& canvas, int from, int to) const override {
    if (to < 0)
      to = static_cast<int>(dataSize()) - 1;
    int start = -1;
    for (int i = from; i <= to + 1; ++i) {
      const bool finite = i <= to && std::isfinite(sample(i).y());
      if (finite && start < 0)
        start = i;
      if (!finite && start >= 0) {
        QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas, start, i - 1);
        start = -1;
      }
    }
  }
};

QString designAt(const database::SweepRecord& sweep, std::size_t c, double value) {
  return QStringLiteral("%1 at %2 %3")
      .arg(QString::fromStdString(sweep.curves[c].label), sweepParameterSymbol(sweep.parameter),
           csvNumber(value));
}

// A CSV field in quotes, its own quotes doubled (RFC 4180).
QString quoted(const std::string& text) {
  QString t = QString::fromStdString(text);
  t.replace(QLatin1Char('"'), QStringLiteral("\"\""));
  return QLatin1Char('"') + t + QLatin1Char('"');
}

}  // namespace

QString sweepParameterTitle(study::SweepParameter parameter) {
  return parameter == study::SweepParameter::AdvanceRatio
             ? SweepPlot::tr("advance ratio \u03bc (V / \u03a9R)")
             : SweepPlot::tr("thrust coefficient C_T/\u03c3");
}

QString sweepParameterSymbol(study::SweepParameter parameter) {
  return parameter == study::SweepParameter::AdvanceRatio ? QStringLiteral("\u03bc")
                                                          : QStringLiteral("C_T/\u03c3");
}

SweepPlot::SweepPlot(QWidget* parent)
    : LivePlot(tr("4/rev hub loads vs flight condition"), parent) {
  setObjectName(QStringLiteral("sweepPlot"));
  setAxisVisible(QwtAxis::YRight, true);
  setAxisTitle(QwtAxis::YLeft, tr("4/rev force F / T (steady thrust)"));
  setAxisTitle(QwtAxis::YRight, tr("4/rev moment M / Q (steady torque)"));
  insertLegend(new QwtLegend, QwtPlot::RightLegend);
  setEmptyText(tr("No sweep yet: choose a range and the designs, then press Run the sweep"));
  clear();
}

void SweepPlot::setSweep(const database::SweepRecord& sweep) {
  sweep_ = sweep;
  refresh();
}

void SweepPlot::clear() {
  setSweep({});
}

void SweepPlot::setShownLoads(const std::array<bool, 6>& shown) {
  shown_ = shown;
  refresh();
}

const QwtPlotCurve* SweepPlot::curve(std::size_t curve, std::size_t load) const {
  for (const Drawn& d : curves_) {
    if (d.curve == curve && d.load == load)
      return d.item;
  }
  return nullptr;
}

QStringList SweepPlot::failedPoints() const {
  QStringList out;
  for (std::size_t c = 0; c < sweep_.curves.size(); ++c) {
    for (const database::SweepPointRecord& p : sweep_.curves[c].points) {
      if (!p.converged)
        out << designAt(sweep_, c, p.value);
    }
  }
  return out;
}

void SweepPlot::refresh() {
  for (const Drawn& d : curves_) {
    d.item->detach();
    delete d.item;
  }
  curves_.clear();
  bool forces = false, moments = false, points = false;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t c = 0; c < sweep_.curves.size(); ++c) {
    const database::SweepCurveRecord& design = sweep_.curves[c];
    points = points || !design.points.empty();
    for (const database::SweepPointRecord& p : design.points) {
      low = std::min(low, p.value);
      high = std::max(high, p.value);
    }
    for (std::size_t load = 0; load < 6; ++load) {
      if (!shown_[load])
        continue;
      const bool moment = load >= loads::kMx;
      (moment ? moments : forces) = true;
      auto* item = new GappedCurve(QStringLiteral("%1, %2").arg(
          QString::fromLatin1(loads::kLoadNames[load]), QString::fromStdString(design.label)));
      QVector<QPointF> samples;
      for (const database::SweepPointRecord& p : design.points) {
        samples.push_back(
            {p.value, p.converged ? p.normalized[load] : std::numeric_limits<double>::quiet_NaN()});
      }
      item->setSamples(samples);
      const QColor colour = kLoadColours[load];
      item->setPen(colour, 1.8, kDesignLines[c % kDesignLines.size()]);
      item->setSymbol(new QwtSymbol(kDesignMarkers[c % kDesignMarkers.size()], QBrush(colour),
                                    QPen(colour), QSize(7, 7)));
      item->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      item->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
      item->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
      item->setYAxis(moment ? QwtAxis::YRight : QwtAxis::YLeft);
      item->attach(this);
      curves_.push_back({c, load, item});
    }
  }
  const bool has_data = points && (forces || moments);
  if (!has_data)
    setAxisAutoScale(QwtAxis::XBottom, true);  // hidden by the empty state
  setHasData(has_data);
  if (has_data) {
    setAxisVisible(QwtAxis::YLeft, forces);
    setAxisVisible(QwtAxis::YRight, moments);
    setAxisTitle(QwtAxis::XBottom, sweepParameterTitle(sweep_.parameter));
    // 4 % of the range beyond the first and last points: their tick labels are not clipped.
    const double pad = 0.04 * std::max(high - low, 0.01);
    setAxisScale(QwtAxis::XBottom, low - pad, high + pad);
    setTitle(tr("4/rev hub loads vs %1").arg(sweepParameterTitle(sweep_.parameter)));
  }
  const QStringList failed = failedPoints();
  QString footer;
  if (!failed.isEmpty()) {
    const qsizetype listed = std::min<qsizetype>(failed.size(), 4);
    footer = tr("Not converged (gaps): %1").arg(failed.mid(0, listed).join(QStringLiteral("; ")));
    if (failed.size() > listed)
      footer += tr("; and %1 more").arg(failed.size() - listed);
  }
  QwtText text(footer);
  text.setColor(QColor(176, 0, 32));
  text.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
  setFooter(text);
  markDirty();
}

QString SweepPlot::csv() const {
  QString out = QStringLiteral("design,%1,converged,warm_started")
                    .arg(QString::fromLatin1(
                        study::kSweepParameterNames[static_cast<int>(sweep_.parameter)]));
  for (std::size_t i = 0; i < 6; ++i) {
    out += QStringLiteral(",%1_4rev (%2)")
               .arg(QString::fromLatin1(loads::kLoadNames[i]),
                    i < loads::kMx ? QStringLiteral("m0 Omega^2 R^2")
                                   : QStringLiteral("m0 Omega^2 R^3"));
  }
  for (std::size_t i = 0; i < 6; ++i) {
    out += QStringLiteral(",%1_4rev (%2)")
               .arg(QString::fromLatin1(loads::kLoadNames[i]),
                    i < loads::kMx ? QStringLiteral("/T") : QStringLiteral("/Q"));
  }
  out += QStringLiteral(",wall_ms,failure\n");
  for (const database::SweepCurveRecord& c : sweep_.curves) {
    for (const database::SweepPointRecord& p : c.points) {
      out += quoted(c.label) + QLatin1Char(',') + csvNumber(p.value) + QLatin1Char(',') +
             (p.converged ? QStringLiteral("true") : QStringLiteral("false")) + QLatin1Char(',') +
             (p.warm_started ? QStringLiteral("true") : QStringLiteral("false"));
      for (const loads::LoadVector* v : {&p.amplitude, &p.normalized}) {
        for (const double x : *v)
          out += QLatin1Char(',') + (p.converged ? csvNumber(x) : QString());
      }
      out += QLatin1Char(',') + csvNumber(p.wall_ms) + QLatin1Char(',') + quoted(p.failure) +
             QLatin1Char('\n');
    }
  }
  return out;
}

}  // namespace rotorstudio::ui

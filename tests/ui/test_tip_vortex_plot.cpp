// The free wake's tip vortices in the Explore tab: one curve per blade, each with every marker of
// the geometry (all ages), blade k starting at its tip at psi = 360 k / Nb, from above (x-y) and
// from the side (x-z), with the disk's outline; a CSV with units; empty states that say why
// (nothing evaluated, another inflow, a blade count the geometry does not fit); a coarse free-wake
// evaluation in Explore draws its own geometry.
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QTabWidget>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <stop_token>

#include "coarse_study.hpp"
#include "rotorstudio/ui/design_comparison.hpp"
#include "rotorstudio/ui/explore_panel.hpp"
#include "rotorstudio/ui/tip_vortex_plot.hpp"

using namespace rotorstudio;
using namespace rotorstudio::ui;

namespace {

constexpr int kAzimuths = 8, kNodes = 9, kFreeNodes = 7;
constexpr double kDpsi = 2.0 * std::numbers::pi / kAzimuths;

// A vortex released at the tip when the blade was at (i - j) dpsi, blown aft and down with age.
inflow::TipVortexGeometry builtGeometry() {
  inflow::TipVortexGeometry g;
  g.azimuths = kAzimuths;
  g.nodes = kNodes;
  g.free_nodes = kFreeNodes;
  g.dpsi = kDpsi;
  for (int i = 0; i < kAzimuths; ++i) {
    for (int j = 0; j < kNodes; ++j) {
      const double released = (i - j) * kDpsi;
      g.markers.emplace_back(std::cos(released) + 0.2 * j * kDpsi, std::sin(released),
                             0.0 - 0.01 * j);
    }
  }
  return g;
}

DesignWake builtWake(int blades) {
  return {QStringLiteral("hand design"), QStringLiteral("Free vortex wake"), builtGeometry(),
          blades};
}

}  // namespace

class TestTipVortexPlot : public QObject {
  Q_OBJECT

 private slots:
  void oneCurvePerBladeWithEveryMarker() {
    TipVortexPlot top(TipVortexPlot::View::Top), side(TipVortexPlot::View::Side);
    top.setWake(builtWake(4));
    side.setWake(builtWake(4));
    const inflow::TipVortexGeometry g = builtGeometry();
    for (TipVortexPlot* plot : {&top, &side}) {
      QVERIFY(!plot->isEmptyShown());
      QCOMPARE(plot->bladeCurves().size(), std::size_t{4});
      QVERIFY(plot->diskOutline()->isVisible());
      for (std::size_t k = 0; k < 4; ++k) {
        const QwtPlotCurve* c = plot->bladeCurves()[k];
        QCOMPARE(c->dataSize(), static_cast<std::size_t>(kNodes));
        for (int j = 0; j < kNodes; ++j) {  // the reference blade's vortex of time k N / Nb
          const Eigen::Vector3d& m = g.marker(static_cast<int>(k) * kAzimuths / 4, j);
          QCOMPARE(c->sample(j).x(), m.x());
          QCOMPARE(c->sample(j).y(), plot == &top ? m.y() : m.z());
        }
      }
      QVERIFY(plot->title().text().contains(QStringLiteral("x aft, y starboard, z up")));
      QCOMPARE(plot->axisTitle(QwtAxis::XBottom).text(), QStringLiteral("x/R (aft \u2192)"));
    }
    // Blade 2 (psi = 90 deg, advancing) starts at its tip, (0, 1).
    QVERIFY(std::abs(top.bladeCurves()[1]->sample(0).x()) < 1e-12);
    QCOMPARE(top.bladeCurves()[1]->sample(0).y(), 1.0);
    QCOMPARE(top.bladeCurves()[1]->title().text(), QStringLiteral("blade 2 (\u03c8 = 90 deg)"));
    QCOMPARE(top.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("y/R (starboard \u2192)"));
    QCOMPARE(side.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("z/R (up \u2191)"));

    const QStringList lines = top.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 4 * kNodes);
    QCOMPARE(lines[0], QStringLiteral("blade,age_deg,x_over_R,y_over_R,z_over_R,far"));
    QVERIFY2(lines[1].startsWith(QStringLiteral("1,0,1,0,0,0")), qPrintable(lines[1]));
    QVERIFY2(lines[kNodes].startsWith(QStringLiteral("1,360,")), qPrintable(lines[kNodes]));
    QVERIFY(lines[kNodes].endsWith(QStringLiteral(",1")));  // the last ages: the far wake
  }

  void emptyStatesSayWhy() {
    TipVortexPlot plot(TipVortexPlot::View::Top);
    QVERIFY(plot.isEmptyShown());
    QVERIFY(plot.bladeCurves().empty());
    QVERIFY(!plot.diskOutline()->isVisible());
    QVERIFY2(plot.emptyText().contains(QStringLiteral("Free vortex wake")),
             qPrintable(plot.emptyText()));
    plot.setWake({QStringLiteral("hand design"), QStringLiteral("Linear (Drees)"), {}, 4});
    QVERIFY(plot.isEmptyShown());
    QVERIFY2(plot.emptyText().startsWith(QStringLiteral("The last evaluation used Linear (Drees)")),
             qPrintable(plot.emptyText()));
    plot.setWake(builtWake(3));  // 8 azimuths do not split among 3 blades
    QVERIFY(plot.isEmptyShown());
    QVERIFY2(plot.emptyText().contains(QStringLiteral("cannot be drawn")),
             qPrintable(plot.emptyText()));
    QCOMPARE(plot.csv(), QStringLiteral("blade,age_deg,x_over_R,y_over_R,z_over_R,far\n"));
    plot.setWake(builtWake(4));
    QVERIFY(!plot.isEmptyShown());
  }

  // A coarse free wake (30 deg steps, one turn) in Explore: its own geometry, one curve per blade
  // with every marker; a linear-inflow comparison afterwards empties the views, saying why.
  void aFreeWakeEvaluationDrawsItsTipVortices() {
    study::StudySpec s = ui::testing::coarseStudy();
    s.rotor.analysis.inflow = model::InflowKind::FreeWake;
    s.rotor.analysis.free_wake.dpsi = std::numbers::pi / 6.0;
    s.rotor.analysis.free_wake.wake_turns = 1.0;
    s.rotor.analysis.free_wake.aero_stations = 10;
    const std::optional<Comparison> c =
        compareDesigns(s, {{QStringLiteral("baseline again"), s.baseline()}}, {});
    QVERIFY(c.has_value());
    QVERIFY(!c->wake.empty());
    QCOMPARE(c->wake.blades, 4);
    ExplorePanel panel([&s](QString*) { return std::optional(s); });
    panel.showComparison(*c);
    for (TipVortexPlot* plot : {panel.tipVortexTopView(), panel.tipVortexSideView()}) {
      QVERIFY(!plot->isEmptyShown());
      QCOMPARE(plot->bladeCurves().size(), std::size_t{4});
      for (const QwtPlotCurve* curve : plot->bladeCurves())
        QCOMPARE(curve->dataSize(), static_cast<std::size_t>(c->wake.geometry.nodes));
    }
    QCOMPARE(panel.views()->tabText(2), QStringLiteral("Free-wake tip vortices"));
    Comparison linear = *c;
    linear.wake = {QStringLiteral("hand design"), QStringLiteral("Linear (Drees)"), {}, 4};
    panel.showComparison(linear);
    QVERIFY(panel.tipVortexTopView()->isEmptyShown());
    QVERIFY(panel.tipVortexSideView()->emptyText().contains(QStringLiteral("Linear (Drees)")));
  }
};

QTEST_MAIN(TestTipVortexPlot)
#include "test_tip_vortex_plot.moc"

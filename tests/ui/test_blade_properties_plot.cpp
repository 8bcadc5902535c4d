// The blade's spanwise properties beside the section table: the edited blade dashed, a design
// (the blade scaled as a run evaluates it) solid, CSV with units, a refused design named.
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QtTest>

#include "rotorstudio/ui/blade_properties_plot.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_panel.hpp"
#include "short_study.hpp"

using namespace rotorstudio::ui;
using rotorstudio::ui::testing::threeStationRotor;

class TestBladePropertiesPlot : public QObject {
  Q_OBJECT

 private slots:
  void showsTheBladeAndTheDesign() {
    const rotorstudio::model::RotorSpec rotor = threeStationRotor();
    BladePropertiesPlot plot;
    plot.setBlade(rotor, std::nullopt, QString());
    QCOMPARE(plot.baselineCurve(0)->dataSize(), rotor.sections.size());
    QCOMPARE(plot.designCurve(0)->dataSize(), std::size_t{0});
    auto design = rotorstudio::model::baselineDesign(rotor);
    design.EIy *= 1.2;
    plot.setBlade(rotor, design, QStringLiteral("best of run 3"));
    QCOMPARE(plot.designCurve(0)->dataSize(), rotor.sections.size());
    for (std::size_t i = 0; i < rotor.sections.size(); ++i) {
      const auto k = static_cast<int>(i);
      QVERIFY(std::abs(plot.designCurve(0)->sample(k).y() - 1.2 * rotor.sections[i].EIy) < 1e-12);
      QCOMPARE(plot.designCurve(3)->sample(k).y(), rotor.sections[i].mass);  // mass unchanged
    }
    QVERIFY(plot.footer().text().contains(QStringLiteral("best of run 3")));
    const QStringList lines = plot.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(static_cast<std::size_t>(lines.size()), rotor.sections.size() + 1);
    QVERIFY(lines[0].startsWith(QStringLiteral(
        "r_over_R,EIy baseline (m0 Omega^2 R^4),EIy design (m0 Omega^2 R^4),EIz baseline")));
    QVERIFY(lines[0].endsWith(QStringLiteral("mass design (m0)")));
    QVERIFY(lines[2].startsWith(QStringLiteral("0.5,")));
  }

  void aRefusedDesignIsNamed() {
    BladePropertiesPlot plot;
    auto design = rotorstudio::model::baselineDesign(threeStationRotor());
    design.GJ = -1.0;
    plot.setBlade(threeStationRotor(), design, QStringLiteral("odd design"));
    QCOMPARE(plot.designCurve(2)->dataSize(), std::size_t{0});
    QVERIFY2(plot.footer().text().startsWith(QStringLiteral("odd design not shown")),
             qPrintable(plot.footer().text()));
  }

  // The rotor tab's plot follows the edited blade and the design set on the panel.
  void theRotorPanelShowsItsBlade() {
    RotorDocument document(threeStationRotor());
    RotorPanel panel(&document);
    BladePropertiesPlot* plot = panel.propertiesPlot();
    QCOMPARE(plot->baselineCurve(1)->dataSize(), std::size_t{3});
    panel.setDesign(rotorstudio::model::baselineDesign(document.rotor()),
                    QStringLiteral("baseline"));
    QCOMPARE(plot->designCurve(1)->dataSize(), std::size_t{3});
    QCOMPARE(document.removeStation(1), QString());
    QCOMPARE(plot->baselineCurve(1)->dataSize(), std::size_t{2});
    QCOMPARE(plot->designCurve(1)->dataSize(), std::size_t{2});
  }
};

QTEST_MAIN(TestBladePropertiesPlot)
#include "test_blade_properties_plot.moc"

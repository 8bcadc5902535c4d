// SettingsPanel: shows a study, returns the edited study, keeps free wake unavailable, uses the
// C locale whatever the default, and refuses bounds in the wrong order or no active variable.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QtTest>

#include "rotorstudio/ui/conditions_editor.hpp"
#include "rotorstudio/ui/constraints_editor.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "rotorstudio/ui/variable_editor.hpp"
#include "select_key.hpp"
#include "short_study.hpp"

using rotorstudio::ui::ConditionsEditor;
using rotorstudio::ui::ConstraintsEditor;
using rotorstudio::ui::SettingsPanel;
using rotorstudio::ui::testing::currentKey;
using rotorstudio::ui::testing::selectKey;
using rotorstudio::ui::testing::shortStudy;

class TestSettingsPanel : public QObject {
  Q_OBJECT

 private slots:
  void showsTheStudy() {
    const auto spec = shortStudy(6, 3);
    SettingsPanel panel(spec);
    QCOMPARE(panel.populationBox()->value(), 6);
    QCOMPARE(panel.generationsBox()->value(), 3);
    QCOMPARE(panel.seedBox()->value(), 2);
    QCOMPARE(panel.threadsBox()->value(), 2);
    QCOMPARE(currentKey(panel.objectiveBox()), QStringLiteral("minmax"));
    QCOMPARE(currentKey(panel.inflowBox()), QStringLiteral("linear"));
    QCOMPARE(currentKey(panel.aerodynamicsBox()), QStringLiteral("quasi_steady"));
    QVERIFY(panel.variable(0)->activeBox()->isChecked());
    QVERIFY(!panel.variable(3)->activeBox()->isChecked());
    QVERIFY(!panel.variable(3)->lowerBox()->isEnabled());  // fixed variable: bounds disabled
    QCOMPARE(panel.variable(1)->lowerBox()->value(), spec.variables[1].lower);
    QVERIFY(panel.problem().isEmpty());
    const auto back = panel.study();
    QVERIFY(back.has_value());
    QCOMPARE(back->variables, spec.variables);
    QCOMPARE(back->ga.population, 6);
  }

  // The lists show names a person reads; the key (as files spell it) is the item's data.
  void listsShowNamesAPersonReads() {
    SettingsPanel panel(shortStudy(4, 1));
    const auto texts = [](const QComboBox* box) {
      QStringList list;
      for (int i = 0; i < box->count(); ++i)
        list << box->itemText(i);
      return list;
    };
    QCOMPARE(texts(panel.inflowBox()),
             (QStringList{"Uniform momentum", "Linear (Drees)", "Free vortex wake"}));
    QCOMPARE(texts(panel.aerodynamicsBox()), (QStringList{"Quasi-steady", "Unsteady (indicial)"}));
    QCOMPARE(texts(panel.optimizerBox()),
             (QStringList{"Paper's GA", "CMA-ES", "Differential evolution (SaDE)",
                          "NSGA-II (pareto objective)"}));
    QCOMPARE(texts(panel.objectiveBox()),
             (QStringList{"Euclidean", "Min-max", "Weighted", "Pareto (NSGA-II)"}));
    QCOMPARE(panel.inflowBox()->currentText(), QStringLiteral("Linear (Drees)"));
    QVERIFY(selectKey(panel.inflowBox(), "free_wake"));
    QCOMPARE(panel.inflowBox()->currentText(), QStringLiteral("Free vortex wake"));
    QVERIFY(!selectKey(panel.inflowBox(), "Free vortex wake"));  // a label is not a key
  }

  void editsReachTheStudy() {
    SettingsPanel panel(shortStudy(4, 1));
    panel.populationBox()->setValue(12);
    panel.generationsBox()->setValue(7);
    panel.seedBox()->setValue(99);
    panel.threadsBox()->setValue(1);
    QVERIFY(selectKey(panel.objectiveBox(), "euclidean"));
    QVERIFY(selectKey(panel.inflowBox(), "uniform"));
    QVERIFY(selectKey(panel.aerodynamicsBox(), "unsteady"));
    panel.variable(3)->activeBox()->setChecked(true);
    panel.variable(3)->upperBox()->setValue(1.1);
    const auto s = panel.study();
    QVERIFY(s.has_value());
    QCOMPARE(s->ga.population, 12);
    QCOMPARE(s->ga.generations, 7);
    QCOMPARE(s->ga.seed, std::uint64_t{99});
    QCOMPARE(s->threads, 1);
    QVERIFY(s->objective.kind == rotorstudio::study::ObjectiveKind::Euclidean);
    QVERIFY(s->rotor.analysis.inflow == rotorstudio::model::InflowKind::Uniform);
    QVERIFY(s->rotor.analysis.aerodynamics == rotorstudio::model::Aerodynamics::Unsteady);
    QVERIFY(s->variables[3].active);
    QCOMPARE(s->variables[3].upper, 1.1);
  }

  // Case II's name says "linear (Drees) inflow": a run with the inflow changed is named after
  // its own settings.
  // Issue 35 item 5: the budget per candidate is the study's, shown and edited here.
  void theCandidateBudgetReachesTheStudy() {
    auto spec = rotorstudio::ui::testing::shortStudy(4, 2);
    spec.budget.response_iterations = 500;
    spec.budget.wall_s = 0.0;
    SettingsPanel panel(spec);
    QCOMPARE(panel.budgetIterationsBox()->value(), 500);
    QCOMPARE(panel.budgetSecondsBox()->text(), QStringLiteral("no limit"));
    panel.budgetIterationsBox()->setValue(250);
    panel.budgetSecondsBox()->setValue(12.5);
    const auto s = panel.study();
    QVERIFY(s.has_value());
    QCOMPARE(s->budget.response_iterations, 250);
    QCOMPARE(s->budget.wall_s, 12.5);
    panel.setEditable(false);
    QVERIFY(!panel.budgetSecondsBox()->isEnabled());
  }

  void theStudyIsNamedAfterItsSettings() {
    SettingsPanel panel(shortStudy(4, 1));
    QVERIFY(selectKey(panel.inflowBox(), "uniform"));
    QVERIFY(selectKey(panel.aerodynamicsBox(), "quasi_steady"));
    const auto s = panel.study();
    QVERIFY(s.has_value());
    QCOMPARE(QString::fromStdString(s->name),
             QStringLiteral("min-max objective, uniform inflow, quasi-steady aerodynamics"));
  }

  // Choosing another optimizer keeps the budget of evaluations: 20 + 30 x 10 x 6 = 1820 for the
  // paper's GA is 20 x (90 + 1) for CMA-ES or DE; the run is named after it too.
  void theOptimizerCanBeChosenAndKeepsTheBudget() {
    SettingsPanel panel(shortStudy(20, 30));
    QCOMPARE(currentKey(panel.optimizerBox()), QStringLiteral("paper_ga"));
    QVERIFY(selectKey(panel.optimizerBox(), "cmaes"));
    QCOMPARE(panel.generationsBox()->value(), 90);
    auto s = panel.study();
    QVERIFY(s.has_value());
    QVERIFY(s->optimizer == rotorstudio::optim::OptimizerKind::Cmaes);
    QCOMPARE(s->ga.generations, 90);
    QVERIFY(QString::fromStdString(s->name).endsWith(QStringLiteral(", CMA-ES")));
    QVERIFY(selectKey(panel.optimizerBox(), "de"));
    QCOMPARE(panel.generationsBox()->value(), 90);
    panel.populationBox()->setValue(6);  // SaDE needs 7
    QString error;
    QVERIFY(!panel.study(&error).has_value());
    QVERIFY2(error.contains(QStringLiteral("population")), qPrintable(error));
    panel.populationBox()->setValue(20);
    QVERIFY(selectKey(panel.optimizerBox(), "paper_ga"));
    QCOMPARE(panel.generationsBox()->value(), 30);
    s = panel.study();
    QVERIFY(s.has_value());
    QVERIFY(s->optimizer == rotorstudio::optim::OptimizerKind::PaperGa);
    // An opened study shows its optimizer without changing its generations.
    rotorstudio::study::StudySpec de = shortStudy(8, 5);
    de.optimizer = rotorstudio::optim::OptimizerKind::De;
    panel.setStudy(de);
    QCOMPARE(currentKey(panel.optimizerBox()), QStringLiteral("de"));
    QCOMPARE(panel.generationsBox()->value(), 5);
  }

  void freeWakeCanBeChosenAndSaysWhatItCosts() {
    SettingsPanel panel(shortStudy(4, 1));
    QComboBox* inflow = panel.inflowBox();
    const int index =
        inflow->findData(QStringLiteral("free_wake"), rotorstudio::ui::kChoiceKeyRole);
    QVERIFY(index >= 0);
    auto* items = qobject_cast<QStandardItemModel*>(inflow->model());
    QVERIFY(items != nullptr);
    QVERIFY(items->item(index)->isEnabled());
    QVERIFY(inflow->itemData(index, Qt::ToolTipRole).toString().contains(QStringLiteral("2 s")));
    inflow->setCurrentIndex(index);
    const auto s = panel.study();
    QVERIFY(s.has_value());
    QVERIFY(s->rotor.analysis.inflow == rotorstudio::model::InflowKind::FreeWake);
  }

  void boundsUseTheCLocale() {
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    SettingsPanel panel(shortStudy(4, 1));
    QLocale::setDefault(QLocale::c());
    QDoubleSpinBox* lower = panel.variable(3)->lowerBox();
    QVERIFY2(lower->text().contains(QLatin1Char('.')), qPrintable(lower->text()));
    QVERIFY(!lower->text().contains(QLatin1Char(',')));
  }

  void aLowerBoundAboveTheUpperIsRefused() {
    SettingsPanel panel(shortStudy(4, 1));
    panel.show();
    QSignalSpy validity(&panel, &SettingsPanel::validityChanged);
    rotorstudio::ui::VariableEditor* gj = panel.variable(2);
    gj->lowerBox()->setValue(gj->upperBox()->value() + 0.001);
    QCOMPARE(validity.count(), 1);
    QCOMPARE(validity.at(0).at(0).toBool(), false);
    QVERIFY(panel.messageLabel()->isVisible());
    QVERIFY(panel.messageLabel()->text().startsWith(QStringLiteral("GJ: the lower bound")));
    QString error;
    QVERIFY(!panel.study(&error).has_value());
    QCOMPARE(error, panel.messageLabel()->text());
    gj->lowerBox()->setValue(gj->upperBox()->value() - 0.001);
    QCOMPARE(validity.count(), 2);
    QVERIFY(!panel.messageLabel()->isVisible());
    QVERIFY(panel.study().has_value());
  }

  void noActiveVariableIsRefused() {
    SettingsPanel panel(shortStudy(4, 1));
    panel.variable(0)->activeBox()->setChecked(false);
    panel.variable(1)->activeBox()->setChecked(false);
    QVERIFY(panel.problem().contains(QStringLiteral("No design variable")));
    QVERIFY(!panel.study().has_value());
  }

  void theWeightedObjectiveTakesItsWeights() {
    SettingsPanel panel(shortStudy(4, 1));
    QVERIFY(!panel.weightBox(0)->isEnabled());  // min-max: no weights
    QVERIFY(selectKey(panel.objectiveBox(), "weighted"));
    QVERIFY(panel.weightBox(0)->isEnabled());
    panel.weightBox(2)->setValue(2.5);  // Fz
    panel.weightBox(5)->setValue(0.0);  // Mz
    const auto s = panel.study();
    QVERIFY(s.has_value());
    QVERIFY(s->objective.kind == rotorstudio::study::ObjectiveKind::Weighted);
    QCOMPARE(s->objective.weights[2], 2.5);
    QCOMPARE(s->objective.weights[5], 0.0);
    QCOMPARE(s->objective.weights[0], 1.0);
    SettingsPanel reopened(*s);  // a weighted study shows as such
    QCOMPARE(currentKey(reopened.objectiveBox()), QStringLiteral("weighted"));
    QCOMPARE(reopened.weightBox(2)->value(), 2.5);
  }

  void allWeightsZeroIsRefused() {
    SettingsPanel panel(shortStudy(4, 1));
    QVERIFY(selectKey(panel.objectiveBox(), "weighted"));
    for (std::size_t i = 0; i < 6; ++i)
      panel.weightBox(i)->setValue(0.0);
    QVERIFY(panel.problem().contains(QStringLiteral("every weight is zero")));
    QVERIFY(!panel.study().has_value());
    QVERIFY(selectKey(panel.objectiveBox(), "minmax"));  // weights not used
    QVERIFY(panel.study().has_value());
  }

  void paperBoundsFollowTheRotorsBaseline() {
    SettingsPanel panel(shortStudy(4, 1));
    auto rotor = shortStudy(4, 1).rotor;
    for (auto& station : rotor.sections)
      station.EIy *= 2.0;
    panel.setRotor(rotor);
    panel.paperBoundsButton()->click();
    const auto s = panel.study();
    QVERIFY(s.has_value());
    const double eiy = rotor.sections[0].EIy;
    QCOMPARE(s->variables[0].lower, 0.7 * eiy);
    QCOMPARE(s->variables[0].upper, 1.3 * eiy);
    QVERIFY(s->variables[3].active);  // all four active, mass within +-20 %
    QCOMPARE(s->variables[3].lower, 0.8 * rotor.sections[0].mass);
    QCOMPARE(s->rotor.sections[0].EIy, eiy);  // the run uses the rotor given
  }

  void lockedWhileRunning() {
    SettingsPanel panel(shortStudy(4, 1));
    panel.setEditable(false);
    QVERIFY(!panel.populationBox()->isEnabled());
    QVERIFY(!panel.variable(0)->lowerBox()->isEnabled());
    panel.setEditable(true);
    QVERIFY(panel.variable(0)->lowerBox()->isEnabled());
    QVERIFY(!panel.variable(3)->lowerBox()->isEnabled());  // still fixed
  }

  // The flight conditions: a study's shown, a row added (the first at the rotor's own
  // condition, the next copying the last), edited and removed; all weights zero refused.
  void editsTheFlightConditions() {
    auto spec = shortStudy(4, 1);
    SettingsPanel panel(spec);
    ConditionsEditor* editor = panel.conditionsEditor();
    QCOMPARE(editor->rows(), std::size_t{0});
    QVERIFY(panel.study()->conditions.empty());
    QVERIFY(!editor->combineBox()->isEnabled());  // nothing to combine
    editor->addButton()->click();
    QCOMPARE(editor->valueBox(0, 0)->value(), spec.rotor.flight.advance_ratio);
    QCOMPARE(editor->valueBox(0, 1)->value(), spec.rotor.flight.ct_over_sigma);
    editor->addButton()->click();
    editor->valueBox(1, 0)->setValue(0.15);
    editor->valueBox(1, 2)->setValue(2.0);
    QVERIFY(editor->combineBox()->isEnabled());
    editor->combineBox()->setCurrentIndex(1);
    auto edited = panel.study();
    QVERIFY(edited.has_value());
    QCOMPARE(edited->conditions.size(), std::size_t{2});
    QCOMPARE(edited->conditions[1],
             (rotorstudio::study::ConditionSpec{0.15, spec.rotor.flight.ct_over_sigma, 2.0}));
    QCOMPARE(edited->combine, rotorstudio::study::ConditionCombination::Worst);
    QCOMPARE(panel.pages()->tabText(1), QStringLiteral("Flight conditions (2)"));
    QCOMPARE(panel.pages()->tabText(2), QStringLiteral("Constraints"));
    // Shown again from the study.
    SettingsPanel again(*edited);
    QCOMPARE(again.conditionsEditor()->rows(), std::size_t{2});
    QCOMPARE(again.study()->conditions, edited->conditions);
    editor->valueBox(0, 2)->setValue(0.0);
    editor->valueBox(1, 2)->setValue(0.0);
    QVERIFY(panel.problem().contains(QStringLiteral("every weight is zero")));
    QVERIFY(!panel.study().has_value());
    editor->removeButton(0)->click();
    editor->removeButton(0)->click();
    QCOMPARE(editor->rows(), std::size_t{0});
    QVERIFY(panel.problem().isEmpty());
    panel.setEditable(false);
    QVERIFY(!editor->addButton()->isEnabled());
  }

  // The design constraints: a study's shown (its hidden settings kept), switched on and edited
  // through the boxes, their values disabled while off or while a run goes.
  void editsTheDesignConstraints() {
    auto spec = shortStudy(4, 1);
    spec.constraints.frequency_placement = rotorstudio::study::FrequencyPlacementSpec{};
    spec.constraints.frequency_placement->exclude = {"flap 1", "lag 1"};
    SettingsPanel panel(spec);
    ConstraintsEditor* editor = panel.constraintsEditor();
    QVERIFY(editor->enabledBox(0)->isChecked());
    QVERIFY(!editor->enabledBox(1)->isChecked());
    QVERIFY(!editor->valueBox(1, 0)->isEnabled());
    QCOMPARE(panel.study()->constraints, spec.constraints);
    QCOMPARE(panel.pages()->tabText(2), QStringLiteral("Constraints (1)"));
    editor->valueBox(0, 0)->setValue(0.15);
    editor->valueBox(0, 2)->setValue(95.0);
    editor->valueBox(0, 3)->setValue(105.0);
    editor->enabledBox(2)->setChecked(true);
    QVERIFY(editor->valueBox(2, 0)->isEnabled());
    editor->valueBox(2, 0)->setValue(0.95);
    editor->valueBox(2, 1)->setValue(0.0);  // no upper bound
    const auto edited = panel.study();
    QVERIFY(edited.has_value());
    const auto& placement = *edited->constraints.frequency_placement;
    QCOMPARE(placement.margin_per_rev, 0.15);
    QCOMPARE(placement.speed_min, 0.95);
    QCOMPARE(placement.speed_max, 1.05);
    QCOMPARE(placement.speeds, 3);
    QCOMPARE(placement.exclude, (std::vector<std::string>{"flap 1", "lag 1"}));
    QCOMPARE(edited->constraints.blade_mass->min_fraction, 0.95);
    QCOMPARE(edited->constraints.blade_mass->max_fraction, 0.0);
    QVERIFY(!edited->constraints.collective.has_value());
    panel.setEditable(false);
    QVERIFY(!editor->enabledBox(0)->isEnabled());
    QVERIFY(!editor->valueBox(0, 0)->isEnabled());
    panel.setEditable(true);
    QVERIFY(editor->valueBox(0, 0)->isEnabled());
    // Bounds that cross are refused with their key.
    editor->enabledBox(3)->setChecked(true);
    editor->valueBox(3, 0)->setValue(12.0);
    editor->valueBox(3, 1)->setValue(4.0);
    QString error;
    QVERIFY(!panel.study(&error).has_value());
    QVERIFY2(error.contains(QStringLiteral("constraints.collective")), qPrintable(error));
    QVERIFY(panel.problem().contains(QStringLiteral("constraints.collective")));
  }
};

QTEST_MAIN(TestSettingsPanel)
#include "test_settings_panel.moc"

// Rotor editing in the main window: a form edit reaches the rotor a Run uses, Edit > Undo and
// Redo (with the standard shortcuts) act on it, the title shows unsaved edits until the rotor is
// exported, a refused edit puts the widget back and says why, and a broken import names the file
// and leaves the rotor as it was.
#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_form.hpp"
#include "rotorstudio/ui/rotor_panel.hpp"
#include "rotorstudio/ui/section_table_model.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "rotorstudio/ui/variable_editor.hpp"
#include "write_file.hpp"

using rotorstudio::ui::MainWindow;
using rotorstudio::ui::RotorForm;

namespace {

QAction* editAction(MainWindow& window, const QKeySequence& shortcut) {
  for (QAction* a : window.findChildren<QAction*>()) {
    if (a->shortcut() == shortcut)
      return a;
  }
  return nullptr;
}

QDoubleSpinBox* realEditor(MainWindow& window, const QString& key) {
  return qobject_cast<QDoubleSpinBox*>(
      window.rotorPanel()->form()->editor(RotorForm::indexOf(key)));
}

}  // namespace

class TestRotorEditing : public QObject {
  Q_OBJECT

 private slots:
  void aFormEditIsWhatARunUsesAndIsUndoable() {
    MainWindow window;
    QDoubleSpinBox* lock = realEditor(window, QStringLiteral("lock_number"));
    QVERIFY(lock != nullptr);
    const double before = lock->value();
    QVERIFY(!window.isWindowModified());
    QVERIFY(window.windowTitle().endsWith(QStringLiteral("[*]")));
    lock->setValue(6.1);
    QCOMPARE(window.rotorDocument()->rotor().lock_number, 6.1);
    QCOMPARE(window.settingsPanel()->study()->rotor.lock_number, 6.1);  // what Run starts
    QVERIFY(window.isWindowModified());

    QAction* undo = editAction(window, QKeySequence(QKeySequence::Undo));
    QAction* redo = editAction(window, QKeySequence(QKeySequence::Redo));
    QVERIFY(undo != nullptr && redo != nullptr);
    QVERIFY(undo->isEnabled());
    undo->trigger();
    QCOMPARE(lock->value(), before);
    QCOMPARE(window.settingsPanel()->study()->rotor.lock_number, before);
    QVERIFY(!window.isWindowModified());
    redo->trigger();
    QCOMPARE(lock->value(), 6.1);

    QTemporaryDir dir;
    QVERIFY(window.rotorPanel()->exportRotor(dir.filePath(QStringLiteral("r.rotor.json"))));
    QVERIFY(!window.isWindowModified());
  }

  void aTableEditReachesTheRun() {
    MainWindow window;
    auto* model = window.rotorPanel()->model();
    QVERIFY(model->setData(model->index(0, 3), 0.0071));  // GJ at the root
    const auto study = window.settingsPanel()->study();
    QVERIFY(study.has_value());
    QCOMPARE(study->rotor.sections[0].GJ, 0.0071);
    window.rotorPanel()->table()->selectRow(0);
    window.rotorPanel()->addStation();
    QCOMPARE(window.settingsPanel()->study()->rotor.sections.size(), std::size_t{3});
  }

  void theFreeWakesStationCountsAreItsOwn() {
    MainWindow window;
    auto* form = window.rotorPanel()->form();
    auto* outer = qobject_cast<QSpinBox*>(
        form->editor(RotorForm::indexOf(QStringLiteral("analysis.free_wake.aero_stations"))));
    auto* root = qobject_cast<QSpinBox*>(
        form->editor(RotorForm::indexOf(QStringLiteral("analysis.free_wake.aero_root_stations"))));
    QVERIFY(outer != nullptr && root != nullptr);
    QCOMPARE(outer->value(), 30);
    QCOMPARE(root->value(), 8);
    outer->setValue(45);
    const auto study = window.settingsPanel()->study();
    QVERIFY(study.has_value());
    QCOMPARE(study->rotor.analysis.free_wake.aero_stations, 45);
    QCOMPARE(study->rotor.analysis.aero_stations, 15);  // the other inflow models' count stays
  }

  void aRefusedEditPutsTheWidgetBack() {
    MainWindow window;
    QDoubleSpinBox* spring = realEditor(window, QStringLiteral("root.flap_spring"));
    spring->setValue(0.2);  // a cantilever root has no flap hinge
    QCOMPARE(spring->value(), 0.0);
    QCOMPARE(window.rotorDocument()->rotor().root.flap_spring, 0.0);
    QVERIFY2(window.rotorPanel()->message().contains(QStringLiteral("flap_spring")),
             qPrintable(window.rotorPanel()->message()));
    QCOMPARE(window.rotorDocument()->undoStack()->count(), 0);
  }

  // A table cell typed to a refused value and committed with Enter says why (item 10:
  // EIy 0 and Enter did nothing), and the rotor keeps its value.
  void aRefusedCellSaysWhyOnEnter() {
    MainWindow window;
    window.show();
    QVERIFY(window.showTab(QStringLiteral("rotor")));
    QTableView* table = window.rotorPanel()->table();
    const double before = window.rotorDocument()->rotor().sections[0].EIy;
    const QModelIndex cell = table->model()->index(0, 1);  // EIy at the root
    table->setCurrentIndex(cell);
    table->edit(cell);
    auto* line = table->viewport()->findChild<QLineEdit*>();
    QVERIFY(line != nullptr);
    line->selectAll();
    QTest::keyClicks(line, QStringLiteral("0"));
    QTest::keyClick(line, Qt::Key_Return);  // the view commits the editor's data queued
    QTRY_VERIFY2(window.rotorPanel()->message().contains(QStringLiteral("sections[0].EIy")),
                 qPrintable(window.rotorPanel()->message()));
    QCOMPARE(window.rotorDocument()->rotor().sections[0].EIy, before);
  }

  void anImportSetsTheBoundsAboutItsBaseline() {
    MainWindow window;
    window.settingsPanel()->variable(3)->activeBox()->setChecked(false);
    auto rotor = window.rotorDocument()->rotor();
    for (auto& station : rotor.sections)
      station.EIy *= 2.0;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("stiff.rotor.json"));
    QVERIFY(rotorstudio::ui::testing::writeFile(
        path, QByteArray::fromStdString(rotorstudio::model::writeRotor(rotor))));
    QVERIFY(window.rotorPanel()->importRotor(path));
    QCOMPARE(window.rotorDocument()->rotor().sections[0].EIy, rotor.sections[0].EIy);
    const auto study = window.settingsPanel()->study();
    QVERIFY(study.has_value());
    QCOMPARE(study->variables[0].lower, 0.7 * rotor.sections[0].EIy);
    QCOMPARE(study->variables[0].upper, 1.3 * rotor.sections[0].EIy);
    QVERIFY(!study->variables[3].active);  // the active flags are kept
    QVERIFY(window.message().contains(QStringLiteral("bounds")));
    QVERIFY(!window.isWindowModified());  // an import is a load, not an edit
  }

  void aBrokenImportNamesTheFile() {
    MainWindow window;
    const std::string before = rotorstudio::model::writeRotor(window.rotorDocument()->rotor());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.rotor.json"));
    QVERIFY(rotorstudio::ui::testing::writeFile(
        path, R"({"format": "rotorstudio.rotor/1", "name": "x", "blades": 0})"));
    QVERIFY(!window.rotorPanel()->importRotor(path));
    const QString message = window.rotorPanel()->message();
    QVERIFY2(message.contains(path) && message.contains(QStringLiteral("blades")),
             qPrintable(message));
    QCOMPARE(rotorstudio::model::writeRotor(window.rotorDocument()->rotor()), before);
  }
};

QTEST_MAIN(TestRotorEditing)
#include "test_rotor_editing.moc"

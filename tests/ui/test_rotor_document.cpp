// RotorDocument and its undo commands: edits are validated and undoable, repeated edits of one
// value merge into one undo step (different values do not), loading records nothing (even edits
// made while it loads), a broken rotor file is refused with a message naming the file, the key
// and the problem and leaves the rotor and its history untouched, and export then import gives
// the same rotor back and marks the document clean.
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_form.hpp"
#include "short_study.hpp"
#include "write_file.hpp"

using rotorstudio::ui::RotorDocument;
using rotorstudio::ui::RotorForm;
using rotorstudio::ui::RotorValueKey;
using rotorstudio::ui::testing::writeFile;

namespace {

constexpr int kEIy = 1, kGJ = 3;

}  // namespace

class TestRotorDocument : public QObject {
  Q_OBJECT

 private slots:
  void editUndoRedo() {
    RotorDocument doc(rotorstudio::ui::testing::threeStationRotor());
    const double before = doc.rotor().sections[1].EIy;
    QCOMPARE(doc.setValue(RotorValueKey::section(1, kEIy), 0.02), QString());
    QCOMPARE(doc.rotor().sections[1].EIy, 0.02);
    QVERIFY(!doc.undoStack()->isClean());
    doc.undoStack()->undo();
    QCOMPARE(doc.rotor().sections[1].EIy, before);
    QVERIFY(doc.undoStack()->isClean());
    doc.undoStack()->redo();
    QCOMPARE(doc.rotor().sections[1].EIy, 0.02);
  }

  void repeatedEditsOfOneValueMerge() {
    RotorDocument doc(rotorstudio::ui::testing::threeStationRotor());
    const double before = doc.rotor().sections[1].EIy;
    const auto cell = RotorValueKey::section(1, kEIy);
    for (double v : {0.011, 0.012, 0.013})
      QCOMPARE(doc.setValue(cell, v), QString());
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.setValue(RotorValueKey::section(1, kGJ), 0.007), QString());  // another cell
    QCOMPARE(doc.setValue(cell, 0.014), QString());  // not merged across the other cell
    QCOMPARE(doc.undoStack()->count(), 3);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.rotor().sections[1].EIy, 0.013);
    doc.undoStack()->undo();
    QCOMPARE(doc.rotor().sections[1].EIy, before);  // one step for the three merged edits
  }

  void parameterEditsAreValidatedAsAWhole() {
    RotorDocument doc(rotorstudio::ui::testing::shortStudy(4, 1).rotor);
    const int spring = RotorForm::indexOf(QStringLiteral("root.flap_spring"));
    const int blades = RotorForm::indexOf(QStringLiteral("blades"));
    QVERIFY(spring >= 0 && blades >= 0);
    const QString refused = doc.setValue(RotorValueKey::parameter(spring), 0.1);  // cantilever
    QVERIFY2(refused.contains(QStringLiteral("flap_spring")), qPrintable(refused));
    QCOMPARE(doc.rotor().root.flap_spring, 0.0);
    QCOMPARE(doc.setValue(RotorValueKey::parameter(blades), 5), QString());
    QCOMPARE(doc.rotor().blades, 5);
    QVERIFY(!doc.setValue(RotorValueKey::parameter(blades), 13).isEmpty());
    const int precone = RotorForm::indexOf(QStringLiteral("precone_deg"));
    QCOMPARE(doc.setValue(RotorValueKey::parameter(precone), 3.5), QString());
    QCOMPARE(doc.rotor().precone, 3.5 * 3.14159265358979323846 / 180.0);
    QCOMPARE(doc.undoStack()->count(), 2);
  }

  void loadingRecordsNothing() {
    RotorDocument doc(rotorstudio::ui::testing::shortStudy(4, 1).rotor);
    QCOMPARE(doc.setValue(RotorValueKey::section(0, kEIy), 0.02), QString());
    // A widget that echoes the loaded rotor back as an edit while the load is going.
    connect(&doc, &RotorDocument::loaded, this,
            [&doc] { doc.setValue(RotorValueKey::section(0, kGJ), 0.008); });
    doc.load(rotorstudio::ui::testing::threeStationRotor());
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(doc.undoStack()->isClean());
    QCOMPARE(doc.stationCount(), 3);
    QCOMPARE(doc.rotor().sections[0].GJ, 0.008);
  }

  void aBrokenFileLeavesTheRotorUntouched() {
    RotorDocument doc(rotorstudio::ui::testing::threeStationRotor());
    QCOMPARE(doc.setValue(RotorValueKey::section(1, kEIy), 0.02), QString());
    const std::string before = rotorstudio::model::writeRotor(doc.rotor());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.rotor.json"));
    std::string text = rotorstudio::model::writeRotor(doc.rotor());
    text.replace(text.find("\"EIy\": "), 7, "\"EIy\": -");  // a negative stiffness
    QVERIFY(writeFile(path, QByteArray::fromStdString(text)));
    const QString error = doc.importFile(path);
    QVERIFY2(error.contains(path) && error.contains(QStringLiteral("sections[0].EIy")) &&
                 error.contains(QStringLiteral("positive")),
             qPrintable(error));
    QCOMPARE(rotorstudio::model::writeRotor(doc.rotor()), before);
    QCOMPARE(doc.undoStack()->count(), 1);  // the edit is still undoable
    QVERIFY(writeFile(path, "{ not json"));
    QVERIFY(doc.importFile(path).contains(QStringLiteral("not valid JSON")));
    QVERIFY(doc.importFile(dir.filePath(QStringLiteral("missing.json"))).contains("cannot open"));
    QCOMPARE(rotorstudio::model::writeRotor(doc.rotor()), before);
  }

  void exportThenImportGivesTheRotorBack() {
    RotorDocument doc(rotorstudio::ui::testing::threeStationRotor());
    QCOMPARE(doc.setValue(RotorValueKey::section(1, kGJ), 0.0071), QString());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.rotor.json"));
    QCOMPARE(doc.exportFile(path), QString());
    QVERIFY(doc.undoStack()->isClean());
    QVERIFY(doc.exportFile(QStringLiteral("/nonexistent-dir/r.json")).contains("/nonexistent-dir"));
    RotorDocument other(rotorstudio::ui::testing::shortStudy(4, 1).rotor);
    QCOMPARE(other.importFile(path), QString());
    QCOMPARE(rotorstudio::model::writeRotor(other.rotor()),
             rotorstudio::model::writeRotor(doc.rotor()));
    QCOMPARE(other.undoStack()->count(), 0);
  }
};

QTEST_MAIN(TestRotorDocument)
#include "test_rotor_document.moc"

// SectionTableModel and SectionDelegate: the blade property table over a RotorDocument passes
// QAbstractItemModelTester through edits, station insertions and removals, undo and loads; it
// refuses values the rotor file would refuse (with a message naming the key) and leaves the
// rotor untouched; the delegate's editor accepts C-locale numbers only.
#include <QAbstractItemModelTester>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStyleOptionViewItem>
#include <QUndoStack>
#include <QtTest>

#include <memory>

#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/section_delegate.hpp"
#include "rotorstudio/ui/section_table_model.hpp"
#include "short_study.hpp"

using rotorstudio::ui::RotorDocument;
using rotorstudio::ui::SectionDelegate;
using rotorstudio::ui::SectionTableModel;

namespace {

constexpr int kX = 0, kEIy = 1, kMass = 5;

}  // namespace

class TestSectionTableModel : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    document_ = std::make_unique<RotorDocument>(rotorstudio::ui::testing::threeStationRotor());
    model_ = std::make_unique<SectionTableModel>(document_.get());
    tester_ = std::make_unique<QAbstractItemModelTester>(
        model_.get(), QAbstractItemModelTester::FailureReportingMode::QtTest);
  }
  void cleanup() {
    tester_.reset();
    model_.reset();
    document_.reset();
  }

  void showsTheStations() {
    const auto& sections = document_->rotor().sections;
    QCOMPARE(model_->rowCount(), static_cast<int>(sections.size()));
    QCOMPARE(model_->columnCount(), 10);
    QCOMPARE(model_->headerData(kEIy, Qt::Horizontal).toString(), QStringLiteral("EIy"));
    QCOMPARE(model_->index(0, kEIy).data(Qt::EditRole).toDouble(), sections[0].EIy);
    QCOMPARE(model_->index(0, kX).data().toString(), QStringLiteral("0"));
    QVERIFY(!(model_->flags(model_->index(0, kX)) & Qt::ItemIsEditable));  // x = 0 stays
    QVERIFY(!(model_->flags(model_->index(model_->rowCount() - 1, kX)) & Qt::ItemIsEditable));
    QVERIFY(model_->flags(model_->index(0, kEIy)) & Qt::ItemIsEditable);
  }

  void anEditReachesTheRotorAndIsUndoable() {
    const double before = document_->rotor().sections[1].EIy;
    QSignalSpy changed(model_.get(), &QAbstractItemModel::dataChanged);
    QVERIFY(model_->setData(model_->index(1, kEIy), 0.0123));
    QCOMPARE(document_->rotor().sections[1].EIy, 0.0123);
    QCOMPARE(changed.count(), 1);
    QVERIFY(model_->setData(model_->index(1, kEIy), QStringLiteral("1.5e-2")));  // text, C locale
    QCOMPARE(document_->rotor().sections[1].EIy, 0.015);
    document_->undoStack()->undo();
    QCOMPARE(document_->rotor().sections[1].EIy, before);
    QCOMPARE(model_->index(1, kEIy).data(Qt::EditRole).toDouble(), before);
  }

  void refusedValuesLeaveTheRotorUntouched() {
    const auto before = document_->rotor().sections;
    QSignalSpy refused(model_.get(), &SectionTableModel::editRefused);
    QVERIFY(!model_->setData(model_->index(1, kMass), -1.0));
    QVERIFY(!model_->setData(model_->index(1, kEIy), 0.0));
    QVERIFY(!model_->setData(model_->index(1, kX), 1.0));  // not below the last station
    QVERIFY(!model_->setData(model_->index(1, kEIy), QStringLiteral("1,5")));  // not C locale
    QVERIFY(!model_->setData(model_->index(0, kX), 0.1));                      // not editable
    QCOMPARE(refused.count(), 4);
    QVERIFY2(refused.at(0).at(0).toString().contains(QStringLiteral("sections[1].mass")),
             qPrintable(refused.at(0).at(0).toString()));
    QVERIFY(refused.at(2).at(0).toString().contains(QStringLiteral("increase strictly")));
    QCOMPARE(document_->rotor().sections.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
      QCOMPARE(document_->rotor().sections[i].mass, before[i].mass);
      QCOMPARE(document_->rotor().sections[i].x, before[i].x);
    }
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void stationsAreAddedAndRemoved() {
    const int rows = model_->rowCount();
    const auto& s = document_->rotor().sections;
    const double midway = 0.5 * (s[0].x + s[1].x);
    QCOMPARE(document_->insertStation(1), QString());
    QCOMPARE(model_->rowCount(), rows + 1);
    QCOMPARE(model_->index(1, kX).data(Qt::EditRole).toDouble(), midway);
    QCOMPARE(document_->removeStation(1), QString());
    QCOMPARE(model_->rowCount(), rows);
    QVERIFY(!document_->removeStation(0).isEmpty());  // x = 0 stays
    QVERIFY(!document_->removeStation(rows - 1).isEmpty());
    QVERIFY(!document_->insertStation(0).isEmpty());
    document_->undoStack()->undo();  // the removal
    QCOMPARE(model_->rowCount(), rows + 1);
    document_->undoStack()->undo();  // the insertion
    QCOMPARE(model_->rowCount(), rows);
    document_->undoStack()->redo();
    QCOMPARE(model_->rowCount(), rows + 1);
  }

  void aLoadResetsTheTable() {
    QCOMPARE(document_->insertStation(1), QString());
    QSignalSpy reset(model_.get(), &QAbstractItemModel::modelReset);
    document_->load(rotorstudio::ui::testing::shortStudy(4, 1).rotor);
    QCOMPARE(reset.count(), 1);
    QCOMPARE(model_->rowCount(), document_->stationCount());
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void theDelegateRefusesTextThatIsNoNumber() {
    SectionDelegate delegate;
    QSignalSpy refused(&delegate, &SectionDelegate::refused);
    const QModelIndex cell = model_->index(1, kEIy);
    std::unique_ptr<QWidget> editor(delegate.createEditor(nullptr, QStyleOptionViewItem(), cell));
    auto* line = qobject_cast<QLineEdit*>(editor.get());
    QVERIFY(line != nullptr);
    delegate.setEditorData(line, cell);
    QCOMPARE(line->text().toDouble(), document_->rotor().sections[1].EIy);
    line->setText(QStringLiteral("-2"));  // below the column's range
    delegate.setModelData(line, model_.get(), cell);
    line->setText(QStringLiteral("abc"));
    delegate.setModelData(line, model_.get(), cell);
    QCOMPARE(refused.count(), 2);
    QVERIFY(refused.at(0).at(0).toString().contains(QStringLiteral("sections[1].EIy")));
    QCOMPARE(document_->undoStack()->count(), 0);
    line->setText(QStringLiteral("2.5e-2"));
    delegate.setModelData(line, model_.get(), cell);
    QCOMPARE(document_->rotor().sections[1].EIy, 0.025);
  }

 private:
  std::unique_ptr<RotorDocument> document_;
  std::unique_ptr<SectionTableModel> model_;
  std::unique_ptr<QAbstractItemModelTester> tester_;
};

QTEST_MAIN(TestSectionTableModel)
#include "test_section_table_model.moc"

#pragma once
// ComparisonTableModel: a Comparison (design_comparison.hpp) as a read-only table: one column
// per compared design (the baseline first), one row per 4/rev hub load (its normalised amplitude
// and, for the other designs, its change against the baseline in percent), then the study's
// objective and whether the design trimmed, then one row per constraint of the study (its value,
// and for every design its margin to the bound, negative when violated; what decides it as the
// tooltip; a violated one in red). A design that did not trim shows no loads, and its failure as
// the tooltip. A design worse than the baseline (worseThanBaseline) is flagged: its
// objective cell in red with the warning as tooltip, a warning sign in its header. setComparison
// replaces everything (a model reset).
#include <QAbstractTableModel>

#include "rotorstudio/ui/design_comparison.hpp"

namespace rotorstudio::ui {

class ComparisonTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  static constexpr int kObjectiveRow = 6, kTrimRow = 7, kFirstConstraintRow = 8;

  using QAbstractTableModel::QAbstractTableModel;

  void setComparison(const Comparison& comparison);
  const Comparison& comparison() const { return comparison_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  QString text(const ComparisonColumn& column, int row, bool reference) const;
  // The constraint value of `column` shown in constraint row `row`, if the design has it.
  const study::ConstraintValue* constraintAt(const ComparisonColumn& column, int row) const;

  Comparison comparison_;
};

}  // namespace rotorstudio::ui

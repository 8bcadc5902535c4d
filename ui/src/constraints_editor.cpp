#include "rotorstudio/ui/constraints_editor.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>

#include "rotorstudio/ui/design_spin_box.hpp"

namespace rotorstudio::ui {

namespace {

QDoubleSpinBox* boundBox(double low, double high, int decimals, double step, const QString& suffix,
                         QWidget* parent, const QString& name) {
  QDoubleSpinBox* box = settingSpinBox(low, high, decimals, step, parent);
  box->setSuffix(suffix);
  box->setObjectName(name);
  return box;
}

}  // namespace

ConstraintsEditor::ConstraintsEditor(QWidget* parent)
    : QGroupBox(tr("Design constraints (feasible designs first)"), parent) {
  setObjectName(QStringLiteral("constraintsEditor"));
  auto* grid = new QGridLayout(this);
  const std::array<QString, 5> tips = {
      tr("Every rotating natural frequency below the highest frequency at least the margin from "
         "each integer harmonic 1 to blades + 1, over the speed range (flap 1 left out)"),
      tr("The blade's rotational inertia (integral of m r^2 dr) at least this fraction of the "
         "baseline's: the energy for an autorotation entry"),
      tr("The blade's mass within these fractions of the baseline's (0: no upper bound)"),
      tr("The trimmed collective pitch theta0 within these bounds"),
      tr("Every steady hub load within this change of the baseline's, forces over the baseline's "
         "thrust and moments over thrust x R")};
  for (std::size_t k = 0; k < enabled_.size(); ++k) {
    const QString name = QString::fromLatin1(study::kConstraintInfo[k].name);
    enabled_[k] = new QCheckBox(tr(study::kConstraintInfo[k].label), this);
    enabled_[k]->setObjectName(name);
    enabled_[k]->setToolTip(tips[k]);
    grid->addWidget(enabled_[k], static_cast<int>(k), 0);
    connect(enabled_[k], &QCheckBox::toggled, this, [this] {
      enableRows();
      emit changed();
    });
  }
  const QString per_rev = tr(" /rev");
  values_[0] = std::array<QDoubleSpinBox*, 4>{
      boundBox(0.01, 0.49, 2, 0.05, per_rev, this, QStringLiteral("placementMargin")),
      boundBox(1.0, 50.0, 1, 1.0, per_rev, this, QStringLiteral("placementUpTo")),
      boundBox(50.0, 150.0, 0, 1.0, tr(" %"), this, QStringLiteral("placementSpeedMin")),
      boundBox(50.0, 150.0, 0, 1.0, tr(" %"), this, QStringLiteral("placementSpeedMax"))};
  values_[0][0]->setPrefix(tr("margin "));
  values_[0][1]->setPrefix(tr("below "));
  values_[0][2]->setPrefix(tr("speed "));
  values_[0][3]->setPrefix(tr("to "));
  values_[1][0] =
      boundBox(0.01, 2.0, 3, 0.01, tr(" of baseline"), this, QStringLiteral("inertiaMinimum"));
  values_[1][0]->setPrefix(tr(">= "));
  values_[2][0] = boundBox(0.0, 2.0, 3, 0.01, QString(), this, QStringLiteral("massMinimum"));
  values_[2][1] =
      boundBox(0.0, 2.0, 3, 0.01, tr(" of baseline"), this, QStringLiteral("massMaximum"));
  values_[2][1]->setSpecialValueText(tr("no upper bound"));
  values_[3][0] =
      boundBox(-20.0, 45.0, 1, 0.5, tr(" deg"), this, QStringLiteral("collectiveLower"));
  values_[3][1] =
      boundBox(-20.0, 45.0, 1, 0.5, tr(" deg"), this, QStringLiteral("collectiveUpper"));
  values_[4][0] =
      boundBox(0.001, 1.0, 3, 0.01, tr(" of thrust"), this, QStringLiteral("steadyLoadChange"));
  values_[4][0]->setPrefix(tr("change <= "));
  for (std::size_t k = 0; k < values_.size(); ++k) {
    for (std::size_t i = 0; i < values_[k].size(); ++i) {
      if (QDoubleSpinBox* box = values_[k][i]) {
        grid->addWidget(box, static_cast<int>(k), 1 + static_cast<int>(i));
        connect(box, &QDoubleSpinBox::valueChanged, this, &ConstraintsEditor::changed);
      }
    }
  }
  grid->setColumnStretch(5, 1);
  setConstraints({});
}

void ConstraintsEditor::setConstraints(const study::ConstraintsSpec& spec) {
  const QSignalBlocker block(this);
  placement_ = spec.frequency_placement.value_or(study::FrequencyPlacementSpec{});
  const study::FractionBoundsSpec inertia =
      spec.rotational_inertia.value_or(study::FractionBoundsSpec{0.95, 0.0});
  const study::FractionBoundsSpec mass =
      spec.blade_mass.value_or(study::FractionBoundsSpec{0.9, 1.1});
  const study::CollectiveBoundsSpec collective =
      spec.collective.value_or(study::CollectiveBoundsSpec{2.0, 14.0});
  const study::SteadyLoadsSpec steady = spec.steady_hub_loads.value_or(study::SteadyLoadsSpec{});
  const std::array<bool, 5> on = {spec.frequency_placement.has_value(),
                                  spec.rotational_inertia.has_value(), spec.blade_mass.has_value(),
                                  spec.collective.has_value(), spec.steady_hub_loads.has_value()};
  for (std::size_t k = 0; k < on.size(); ++k) {
    const QSignalBlocker b(enabled_[k]);
    enabled_[k]->setChecked(on[k]);
  }
  const std::array<std::array<double, 4>, 5> shown = {{
      {placement_.margin_per_rev, placement_.up_to_per_rev, 100.0 * placement_.speed_min,
       100.0 * placement_.speed_max},
      {inertia.min_fraction, 0, 0, 0},
      {mass.min_fraction, mass.max_fraction, 0, 0},
      {collective.lower_deg, collective.upper_deg, 0, 0},
      {steady.max_change, 0, 0, 0},
  }};
  for (std::size_t k = 0; k < values_.size(); ++k) {
    for (std::size_t i = 0; i < values_[k].size(); ++i) {
      if (QDoubleSpinBox* box = values_[k][i]) {
        const QSignalBlocker b(box);
        box->setValue(shown[k][i]);
      }
    }
  }
  enableRows();
}

study::ConstraintsSpec ConstraintsEditor::constraints() const {
  study::ConstraintsSpec spec;
  if (enabled_[0]->isChecked()) {
    study::FrequencyPlacementSpec p = placement_;
    p.margin_per_rev = values_[0][0]->value();
    p.up_to_per_rev = values_[0][1]->value();
    p.speed_min = values_[0][2]->value() / 100.0;
    p.speed_max = values_[0][3]->value() / 100.0;
    if (p.speed_min == p.speed_max)
      p.speeds = 1;
    else if (placement_.speeds < 2)
      p.speeds = 3;  // a range's ends and its middle
    spec.frequency_placement = p;
  }
  if (enabled_[1]->isChecked())
    spec.rotational_inertia = study::FractionBoundsSpec{values_[1][0]->value(), 0.0};
  if (enabled_[2]->isChecked())
    spec.blade_mass = study::FractionBoundsSpec{values_[2][0]->value(), values_[2][1]->value()};
  if (enabled_[3]->isChecked())
    spec.collective = study::CollectiveBoundsSpec{values_[3][0]->value(), values_[3][1]->value()};
  if (enabled_[4]->isChecked())
    spec.steady_hub_loads = study::SteadyLoadsSpec{values_[4][0]->value()};
  return spec;
}

void ConstraintsEditor::setEditable(bool editable) {
  editable_ = editable;
  for (QCheckBox* box : enabled_)
    box->setEnabled(editable);
  enableRows();
}

void ConstraintsEditor::enableRows() {
  for (std::size_t k = 0; k < values_.size(); ++k) {
    for (QDoubleSpinBox* box : values_[k]) {
      if (box)
        box->setEnabled(editable_ && enabled_[k]->isChecked());
    }
  }
}

}  // namespace rotorstudio::ui

#pragma once
// BladePropertiesPlot: the blade's spanwise properties that the design variables scale, against
// r/R: flap, lag and torsion stiffness EIy, EIz, GJ (left axis, over m0 Omega^2 R^4) and mass per
// length (right axis, over m0), linear between the stations as the model takes them. The rotor's
// own blade (the baseline) is dashed; a design, the blade scaled by model::applyDesign as a run
// evaluates it, is solid. A design the rotor's rules refuse is named in the footer instead.
#include <QString>

#include <array>
#include <optional>
#include <vector>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;

namespace rotorstudio::ui {

class BladePropertiesPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit BladePropertiesPlot(QWidget* parent = nullptr);

  // The blade of `rotor`, and `design`'s blade (none: the baseline only), the design named by
  // `label` ("best of run 3").
  void setBlade(const model::RotorSpec& rotor, const std::optional<model::DesignVector>& design,
                const QString& label);

  // Curve k (EIy, EIz, GJ, mass) of the baseline and of the design.
  const QwtPlotCurve* baselineCurve(std::size_t k) const { return baseline_.at(k); }
  const QwtPlotCurve* designCurve(std::size_t k) const { return design_.at(k); }

  // r_over_R, then each property's baseline and design (empty without one), with units.
  QString csv() const override;

 private:
  std::array<QwtPlotCurve*, 4> baseline_{}, design_{};
  std::vector<model::SectionProperties> baseline_sections_, design_sections_;
};

}  // namespace rotorstudio::ui

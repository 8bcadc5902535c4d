#include "rotorstudio/ui/section_columns.hpp"

#include <QObject>

namespace rotorstudio::ui {

namespace {

constexpr double kLargest = 1e12;

}  // namespace

double SectionColumn::lowest() const {
  return rule == Rule::Any ? -kLargest : 0.0;
}

double SectionColumn::highest() const {
  return rule == Rule::Station ? 1.0 : kLargest;
}

const std::array<SectionColumn, kSectionColumnCount>& sectionColumns() {
  using P = model::SectionProperties;
  using R = SectionColumn::Rule;
  static const std::array<SectionColumn, kSectionColumnCount> columns = {{
      {QStringLiteral("x"), QObject::tr("station r/R (first 0, last 1, increasing)"), &P::x,
       R::Station},
      {QStringLiteral("EIy"), QObject::tr("flap bending stiffness / (m0 Omega^2 R^4)"), &P::EIy,
       R::Positive},
      {QStringLiteral("EIz"), QObject::tr("lag bending stiffness / (m0 Omega^2 R^4)"), &P::EIz,
       R::Positive},
      {QStringLiteral("GJ"), QObject::tr("torsion stiffness / (m0 Omega^2 R^4)"), &P::GJ,
       R::Positive},
      {QStringLiteral("EA"), QObject::tr("axial stiffness / (m0 Omega^2 R^2)"), &P::EA,
       R::Positive},
      {QStringLiteral("mass"), QObject::tr("mass per length / m0"), &P::mass, R::Positive},
      {QStringLiteral("km1"), QObject::tr("mass radius of gyration normal to the chord / R"),
       &P::km1, R::NonNegative},
      {QStringLiteral("km2"), QObject::tr("mass radius of gyration along the chord / R"), &P::km2,
       R::NonNegative},
      {QStringLiteral("cg_offset"), QObject::tr("centre of mass ahead of the elastic axis / R"),
       &P::cg_offset, R::Any},
      {QStringLiteral("tension_offset"), QObject::tr("tension axis ahead of the elastic axis / R"),
       &P::tension_offset, R::Any},
  }};
  return columns;
}

}  // namespace rotorstudio::ui

#include "rotorstudio/ui/rotor_value_key.hpp"

#include "rotorstudio/ui/rotor_parameters.hpp"
#include "rotorstudio/ui/section_columns.hpp"

namespace rotorstudio::ui {

namespace {

std::size_t toIndex(int i) {
  return static_cast<std::size_t>(i);
}

}  // namespace

QString RotorValueKey::name() const {
  if (kind == Kind::Parameter)
    return rotorParameters().at(toIndex(index)).key;
  return QStringLiteral("sections[%1].%2").arg(row).arg(sectionColumns().at(toIndex(index)).key);
}

double RotorValueKey::read(const model::RotorSpec& rotor) const {
  if (kind == Kind::Parameter)
    return rotorParameters().at(toIndex(index)).get(rotor);
  return rotor.sections.at(toIndex(row)).*(sectionColumns().at(toIndex(index)).member);
}

void RotorValueKey::write(model::RotorSpec& rotor, double value) const {
  if (kind == Kind::Parameter)
    rotorParameters().at(toIndex(index)).set(rotor, value);
  else
    rotor.sections.at(toIndex(row)).*(sectionColumns().at(toIndex(index)).member) = value;
}

}  // namespace rotorstudio::ui

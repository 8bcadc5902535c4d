#pragma once
// RotorValueKey: where one scalar of a rotor lives, so an edit (and its undo command) can name
// it: a cell of the blade property table (station row, column of sectionColumns()) or a rotor
// parameter (index into rotorParameters()).
#include <QString>

#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::ui {

struct RotorValueKey {
  enum class Kind { Section, Parameter };

  Kind kind = Kind::Parameter;
  int row = 0;    // the station (sections only)
  int index = 0;  // the column (sections) or the parameter

  static RotorValueKey section(int row, int column) { return {Kind::Section, row, column}; }
  static RotorValueKey parameter(int index) { return {Kind::Parameter, 0, index}; }
  bool operator==(const RotorValueKey&) const = default;

  // The rotor-file key it stands for: "sections[2].EIy", "root.offset".
  QString name() const;
  // The value in `rotor` (as the form shows it: degrees, choice indices), and the rotor with it
  // replaced. The key must address an existing station and column or parameter.
  double read(const model::RotorSpec& rotor) const;
  void write(model::RotorSpec& rotor, double value) const;
};

}  // namespace rotorstudio::ui

#pragma once
// The rotor's scalar parameters as the rotor form edits them: every number of a RotorSpec but
// the blade sections (section_columns.hpp), the name and the free-wake settings. Each parameter
// names its rotor-file key, the widget range it may take and how to read and write it; angles
// are shown in degrees (as the rotor file gives them), enums and flags as choice indices.
//
// The ranges are those the rotor file reader enforces on one value alone; rules between values
// (root cut-out outboard of the root offset, springs only across hinges) are checked on the whole
// rotor by model::validateRotor when an edit is made (RotorDocument).
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::ui {

struct RotorParameter {
  enum class Kind { Real, Integer, Choice };

  QString key;    // the rotor-file key, with its parent object ("root.offset")
  QString label;  // the form's label, units included
  QString group;  // the form's group box
  Kind kind = Kind::Real;
  double lowest = 0.0, highest = 0.0;  // widget range (inclusive)
  int decimals = 3;                    // Real only
  QStringList choices;                 // Choice only: the spellings, in enum order
  std::function<double(const model::RotorSpec&)> get;
  std::function<void(model::RotorSpec&, double)> set;
};

// Every parameter, grouped in the order the form shows them.
const std::vector<RotorParameter>& rotorParameters();

}  // namespace rotorstudio::ui

#pragma once
// DesignVector: the paper's Eq. 14 design variables X = [EIy, EIz, GJ, m] in model units.
// For a non-uniform blade each variable scales the baseline distribution:
// property(x) = baseline(x) * X_i / X_b,i, where X_b,i is the span-average of the baseline
// property over the blade (its value, for a uniform blade).
#include <array>
#include <string>

#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::model {

struct DesignVector {
  double EIy = 0.0;
  double EIz = 0.0;
  double GJ = 0.0;
  double mass = 0.0;

  std::array<double, 4> asArray() const { return {EIy, EIz, GJ, mass}; }
  static DesignVector fromArray(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
  bool operator==(const DesignVector&) const = default;
};

// The design variable names in order, as study files and the CLI spell them.
inline constexpr std::array<const char*, 4> kDesignVariableNames = {"EIy", "EIz", "GJ", "mass"};

// X_b of a rotor: the span-averages of EIy, EIz, GJ and mass over [0, 1].
DesignVector baselineDesign(const RotorSpec& rotor);

// The rotor with its blade properties scaled to the design X (every value must be positive and
// finite; throws InputError with `source` and the variable's name otherwise). The scaled rotor
// is checked by the rotor file's rules (validateRotor): a section value beyond any rotor's range
// is refused with its key.
RotorSpec applyDesign(const RotorSpec& rotor, const DesignVector& x, const std::string& source);

// Parses "EIy,EIz,GJ,mass" (four comma-separated numbers); throws InputError naming `source`.
DesignVector parseDesign(const std::string& text, const std::string& source);

}  // namespace rotorstudio::model

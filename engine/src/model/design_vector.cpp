#include "rotorstudio/model/design_vector.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/number_list.hpp"
#include "rotorstudio/model/rotor_file.hpp"

namespace rotorstudio::model {

namespace {

// Exact integral over [0, 1] of a piecewise-linear station property (trapezoidal rule).
template <typename Get>
double spanAverage(const std::vector<SectionProperties>& sections, Get get) {
  double sum = 0.0;
  for (std::size_t i = 1; i < sections.size(); ++i) {
    sum += 0.5 * (get(sections[i - 1]) + get(sections[i])) * (sections[i].x - sections[i - 1].x);
  }
  return sum;
}

}  // namespace

DesignVector baselineDesign(const RotorSpec& rotor) {
  const auto& s = rotor.sections;
  return {spanAverage(s, [](const SectionProperties& p) { return p.EIy; }),
          spanAverage(s, [](const SectionProperties& p) { return p.EIz; }),
          spanAverage(s, [](const SectionProperties& p) { return p.GJ; }),
          spanAverage(s, [](const SectionProperties& p) { return p.mass; })};
}

RotorSpec applyDesign(const RotorSpec& rotor, const DesignVector& x, const std::string& source) {
  const auto wanted = x.asArray();
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (!std::isfinite(wanted[i]) || !(wanted[i] > 0.0)) {
      throw InputError(source, kDesignVariableNames[i], "must be a positive finite number");
    }
  }
  const auto base = baselineDesign(rotor).asArray();
  RotorSpec out = rotor;
  for (auto& s : out.sections) {
    s.EIy *= wanted[0] / base[0];
    s.EIz *= wanted[1] / base[1];
    s.GJ *= wanted[2] / base[2];
    s.mass *= wanted[3] / base[3];
  }
  validateRotor(out, source);  // a design beyond any rotor's range is refused like such a file
  return out;
}

DesignVector parseDesign(const std::string& text, const std::string& source) {
  const std::vector<std::string> names(kDesignVariableNames.begin(), kDesignVariableNames.end());
  const std::vector<double> list = parseNumberList(text, source, names);
  std::array<double, 4> values{};
  std::copy(list.begin(), list.end(), values.begin());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0))
      throw InputError(source, kDesignVariableNames[i], "must be a positive finite number");
  }
  return DesignVector::fromArray(values);
}

}  // namespace rotorstudio::model

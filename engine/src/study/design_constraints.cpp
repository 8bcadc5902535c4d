#include "rotorstudio/study/design_constraints.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/optim/genetic_operators.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "rotorstudio/study/design_result.hpp"

namespace rotorstudio::study {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// `value` with `decimals` digits after the point.
std::string fixed(double value, int decimals) {
  std::array<char, 48> text{};
  std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
  return text.data();
}

// The integral over [0, 1] of m(x) x^power for m linear between the sections (exact).
double massMoment(const model::RotorSpec& rotor, int power) {
  double sum = 0.0;
  const auto& s = rotor.sections;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = s[i - 1].x, b = s[i].x;
    if (!(b > a))
      continue;
    // m(x) = ma + (mb - ma) (x - a) / (b - a): integrate ma x^p and the slope term exactly.
    const double slope = (s[i].mass - s[i - 1].mass) / (b - a);
    const double p1 = power + 1, p2 = power + 2;
    const double xp1 = (std::pow(b, p1) - std::pow(a, p1)) / p1;
    const double xp2 = (std::pow(b, p2) - std::pow(a, p2)) / p2;
    sum += (s[i - 1].mass - slope * a) * xp1 + slope * xp2;
  }
  return sum;
}

// A constraint with its margin and violation from its bounds; `scale` turns the shortfall into
// the violation.
ConstraintValue bounded(std::size_t which, double value, std::optional<double> lower,
                        std::optional<double> upper, double scale, std::string detail) {
  ConstraintValue c{kConstraintInfo[which].name,
                    kConstraintInfo[which].unit,
                    value,
                    lower,
                    upper,
                    0.0,
                    0.0,
                    std::move(detail)};
  c.margin = std::numeric_limits<double>::infinity();
  if (lower)
    c.margin = std::min(c.margin, value - *lower);
  if (upper)
    c.margin = std::min(c.margin, *upper - value);
  c.violation = std::max(0.0, -c.margin) / scale;
  return c;
}

// The modes of the blade at rotor speed `speed` up to `up_to` per rev of that speed at least
// (more are computed until one lies above it or the DOFs run out).
std::vector<structure::Mode> modesUpTo(const structure::BladeModel& blade, int count, double speed,
                                       double up_to) {
  for (;;) {
    structure::ModalBasis basis = structure::computeModes(blade, count, speed);
    std::vector<double> frequencies;
    for (const structure::Mode& m : basis.modes)
      frequencies.push_back(m.frequency);
    structure::requirePhysical(frequencies, speed);
    const bool enough = !basis.modes.empty() && basis.modes.back().frequency / speed > up_to;
    if (enough || static_cast<int>(basis.modes.size()) < count)
      return std::move(basis.modes);
    count *= 2;
  }
}

ConstraintValue frequencyPlacement(const FrequencyPlacementSpec& spec,
                                   const model::RotorSpec& rotor) {
  const structure::BladeModel blade(rotor);
  const int harmonics = spec.highest_harmonic > 0 ? spec.highest_harmonic : rotor.blades + 1;
  double nearest = std::numeric_limits<double>::infinity();
  std::string detail = "no mode below " + fixed(spec.up_to_per_rev, 1) + " /rev";
  for (int k = 0; k < spec.speeds; ++k) {
    const double speed = spec.speeds == 1 ? spec.speed_min
                                          : spec.speed_min + (spec.speed_max - spec.speed_min) * k /
                                                                 (spec.speeds - 1);
    std::array<int, 4> seen{};  // modes of each kind so far, for their names
    for (const structure::Mode& m :
         modesUpTo(blade, std::max(rotor.analysis.modes, 8), speed, spec.up_to_per_rev)) {
      const std::string name = std::string(structure::toString(m.kind)) + " " +
                               std::to_string(++seen[static_cast<std::size_t>(m.kind)]);
      const double per_rev = m.frequency / speed;
      if (per_rev > spec.up_to_per_rev ||
          std::find(spec.exclude.begin(), spec.exclude.end(), name) != spec.exclude.end())
        continue;
      const double n = std::clamp(std::round(per_rev), 1.0, static_cast<double>(harmonics));
      const double distance = std::abs(per_rev - n);
      if (distance < nearest) {
        nearest = distance;
        detail = name + " at " + fixed(per_rev, 3) + " /rev, " + fixed(distance, 3) + " from " +
                 fixed(n, 0) + "/rev at " + fixed(100.0 * speed, 0) + " % speed";
      }
    }
  }
  if (!std::isfinite(nearest))  // nothing to place: met, at its bound
    nearest = spec.margin_per_rev;
  return bounded(0, nearest, spec.margin_per_rev, std::nullopt, spec.margin_per_rev, detail);
}

}  // namespace

std::vector<ConstraintInfo> activeConstraints(const ConstraintsSpec& spec) {
  const std::array<bool, 5> on = {spec.frequency_placement.has_value(),
                                  spec.rotational_inertia.has_value(), spec.blade_mass.has_value(),
                                  spec.collective.has_value(), spec.steady_hub_loads.has_value()};
  std::vector<ConstraintInfo> out;
  for (std::size_t i = 0; i < on.size(); ++i) {
    if (on[i])
      out.push_back(kConstraintInfo[i]);
  }
  return out;
}

double bladeMass(const model::RotorSpec& rotor) {
  return massMoment(rotor, 0);
}

double rotationalInertia(const model::RotorSpec& rotor) {
  return massMoment(rotor, 2);
}

ConstraintReference constraintReference(const model::RotorSpec& baseline_rotor,
                                        const DesignResult& baseline) {
  return {bladeMass(baseline_rotor), rotationalInertia(baseline_rotor), baseline.steady,
          baseline.steady[2]};
}

ConstraintReport evaluateConstraints(const ConstraintsSpec& spec, const model::RotorSpec& rotor,
                                     const DesignResult& result,
                                     const ConstraintReference& reference) {
  ConstraintReport report;
  if (spec.frequency_placement)
    report.values.push_back(frequencyPlacement(*spec.frequency_placement, rotor));
  if (spec.rotational_inertia) {
    const double inertia = rotationalInertia(rotor);
    const double kg_m2 = rotor.reference_mass_kg_per_m * std::pow(rotor.radius_m, 3);
    report.values.push_back(bounded(1, inertia / reference.rotational_inertia,
                                    spec.rotational_inertia->min_fraction, std::nullopt,
                                    spec.rotational_inertia->min_fraction,
                                    fixed(inertia * kg_m2, 1) + " kg m^2 (baseline " +
                                        fixed(reference.rotational_inertia * kg_m2, 1) + ")"));
  }
  if (spec.blade_mass) {
    const double mass = bladeMass(rotor);
    const double kg = rotor.reference_mass_kg_per_m * rotor.radius_m;
    const FractionBoundsSpec& b = *spec.blade_mass;
    const std::optional<double> upper =
        b.max_fraction > 0.0 ? std::optional<double>(b.max_fraction) : std::nullopt;
    report.values.push_back(bounded(
        2, mass / reference.blade_mass, b.min_fraction, upper, 1.0,
        fixed(mass * kg, 2) + " kg (baseline " + fixed(reference.blade_mass * kg, 2) + ")"));
  }
  if (result.converged && spec.collective) {
    const double theta0 = result.trim.controls.theta0 / kDegree;
    report.values.push_back(bounded(3, theta0, spec.collective->lower_deg,
                                    spec.collective->upper_deg, 1.0, "trimmed theta0"));
  }
  if (result.converged && spec.steady_hub_loads) {
    double change = 0.0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < result.steady.size(); ++i) {
      const double c = std::abs(result.steady[i] - reference.steady[i]) / reference.thrust;
      if (c > change) {
        change = c;
        worst = i;
      }
    }
    report.values.push_back(bounded(4, change, std::nullopt, spec.steady_hub_loads->max_change,
                                    spec.steady_hub_loads->max_change,
                                    change > 0.0
                                        ? std::string("largest change: ") + loads::kLoadNames[worst]
                                        : std::string("unchanged")));
  }
  for (const ConstraintValue& c : report.values)
    report.total_violation += c.violation;
  return report;
}

double constrainedFitness(double objective, const ConstraintReport& report) {
  if (report.feasible() || !(objective < std::numeric_limits<double>::infinity()))
    return objective;
  return optim::infeasibleFitness(report.total_violation);
}

void validateConstraints(const ConstraintsSpec& spec, const std::string& source) {
  const auto fail = [&source](const std::string& key, const std::string& problem) {
    throw InputError(source, "constraints." + key, problem);
  };
  const auto finite = [](double v) { return std::isfinite(v); };
  if (const auto& f = spec.frequency_placement) {
    const std::string k = std::string(kFrequencyPlacement) + ".";
    if (!finite(f->margin_per_rev) || !(f->margin_per_rev > 0.0 && f->margin_per_rev < 0.5))
      fail(k + "margin_per_rev", "must lie in (0, 0.5) /rev");
    if (!finite(f->up_to_per_rev) || !(f->up_to_per_rev >= 1.0 && f->up_to_per_rev <= 50.0))
      fail(k + "up_to_per_rev", "must lie in [1, 50] /rev");
    if (f->highest_harmonic < 0 || f->highest_harmonic > 50)
      fail(k + "highest_harmonic", "must be 0 (blades + 1) or 1 to 50");
    if (!finite(f->speed_min) || !finite(f->speed_max) || !(f->speed_min >= 0.5) ||
        !(f->speed_max <= 1.5) || !(f->speed_min <= f->speed_max))
      fail(k + "speed_range", "must be two rotor speeds over the nominal in [0.5, 1.5], ascending");
    if (f->speeds < 1 || f->speeds > 21 || (f->speeds == 1) != (f->speed_min == f->speed_max))
      fail(k + "speeds",
           "must be 1 for a single speed, 2 to 21 over a range (speed_range's ends included)");
    for (const std::string& name : f->exclude) {
      const auto space = name.find(' ');
      const std::string kind = name.substr(0, space);
      const bool known = kind == "flap" || kind == "lag" || kind == "torsion" || kind == "axial";
      if (!known || space == std::string::npos || name.size() == space + 1 ||
          name.find_first_not_of("0123456789", space + 1) != std::string::npos)
        fail(k + "exclude", "\"" + name + "\" is not a mode name such as \"flap 1\" or \"lag 2\"");
    }
  }
  if (const auto& i = spec.rotational_inertia) {
    if (!finite(i->min_fraction) || !(i->min_fraction > 0.0 && i->min_fraction <= 2.0))
      fail(std::string(kRotationalInertia) + ".min_fraction", "must lie in (0, 2]");
    if (i->max_fraction != 0.0)
      fail(std::string(kRotationalInertia) + ".max_fraction", "has no upper bound");
  }
  if (const auto& m = spec.blade_mass) {
    const std::string k = std::string(kBladeMass) + ".";
    if (!finite(m->min_fraction) || !(m->min_fraction >= 0.0 && m->min_fraction <= 2.0))
      fail(k + "min_fraction", "must lie in [0, 2]");
    if (!finite(m->max_fraction) || !(m->max_fraction == 0.0 || m->max_fraction >= m->min_fraction))
      fail(k + "max_fraction", "must be 0 (no upper bound) or at least min_fraction");
    if (m->min_fraction == 0.0 && m->max_fraction == 0.0)
      fail(k + "min_fraction", "give min_fraction, max_fraction or both");
  }
  if (const auto& c = spec.collective) {
    if (!finite(c->lower_deg) || !finite(c->upper_deg) || !(c->lower_deg < c->upper_deg) ||
        c->lower_deg < -20.0 || c->upper_deg > 45.0)
      fail(std::string(kCollective) + ".lower_deg",
           "lower_deg and upper_deg must be ascending within [-20, 45] deg");
  }
  if (const auto& s = spec.steady_hub_loads) {
    if (!finite(s->max_change) || !(s->max_change > 0.0 && s->max_change <= 1.0))
      fail(std::string(kSteadyHubLoads) + ".max_change", "must lie in (0, 1] of the thrust");
  }
}

}  // namespace rotorstudio::study

#pragma once
// Design constraints of a study (docs/model.md section 8, "Design constraints"): what a design
// must satisfy besides its variables' bounds, each switched on by its entry in the study file's
// "constraints" object.
//
//   frequency placement  every rotating natural frequency below up_to_per_rev at least
//                        margin_per_rev from each integer harmonic 1 .. highest_harmonic (0:
//                        Nb + 1), at each rotor speed of the speed range (per rev of that speed),
//                        except the modes named in `exclude` ("flap 1": a hingeless blade's
//                        first flap mode sits near 1/rev for any stiffness, by the centrifugal
//                        stiffening, and is damped by the air);
//   rotational inertia   the blade's I = integral of m r^2 dr at least min_fraction of the
//                        baseline's (the rotor's stored energy for an autorotation entry);
//   blade mass           integral of m dr within [min_fraction, max_fraction] of the baseline's;
//   collective           the trimmed theta0 within [lower_deg, upper_deg];
//   steady hub loads     every mean hub load within max_change of the baseline's, forces over
//                        the baseline's steady thrust and moments over thrust x R.
//
// Each constraint gives a value, its bounds and a margin (the distance to the nearest bound in
// the value's unit, negative when violated) and a violation (the shortfall over the constraint's
// scale, 0 when met). A design is feasible when every violation is 0; the optimizers rank
// feasible designs first and infeasible ones by their total violation (constrainedFitness).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::study {

struct DesignResult;

struct FrequencyPlacementSpec {
  double margin_per_rev = 0.2;
  double up_to_per_rev = 6.0;
  int highest_harmonic = 0;  // 0: the blade count + 1
  // Rotor speeds over the nominal, from speed_min to speed_max in `speeds` equal steps (one
  // speed, the nominal, by default).
  double speed_min = 1.0, speed_max = 1.0;
  int speeds = 1;
  std::vector<std::string> exclude{"flap 1"};  // modes by kind and number, as the fan plot names
  bool operator==(const FrequencyPlacementSpec&) const = default;
};

struct FractionBoundsSpec {
  double min_fraction = 0.0;
  double max_fraction = 0.0;  // 0: no upper bound
  bool operator==(const FractionBoundsSpec&) const = default;
};

struct CollectiveBoundsSpec {
  double lower_deg = 0.0, upper_deg = 0.0;
  bool operator==(const CollectiveBoundsSpec&) const = default;
};

struct SteadyLoadsSpec {
  double max_change = 0.05;
  bool operator==(const SteadyLoadsSpec&) const = default;
};

// The study file's "constraints" object: a constraint is on when its entry is present.
struct ConstraintsSpec {
  std::optional<FrequencyPlacementSpec> frequency_placement;
  std::optional<FractionBoundsSpec> rotational_inertia;  // min_fraction only
  std::optional<FractionBoundsSpec> blade_mass;
  std::optional<CollectiveBoundsSpec> collective;
  std::optional<SteadyLoadsSpec> steady_hub_loads;
  bool any() const {
    return frequency_placement || rotational_inertia || blade_mass || collective ||
           steady_hub_loads;
  }
  bool operator==(const ConstraintsSpec&) const = default;
};

// The constraint names, as the study file's keys spell them and sessions store them.
inline constexpr const char* kFrequencyPlacement = "frequency_placement";
inline constexpr const char* kRotationalInertia = "rotational_inertia";
inline constexpr const char* kBladeMass = "blade_mass";
inline constexpr const char* kCollective = "collective";
inline constexpr const char* kSteadyHubLoads = "steady_hub_loads";

// Each constraint's name, what a person reads and the unit of its value, in report order.
struct ConstraintInfo {
  const char* name;
  const char* label;
  const char* unit;
};
inline constexpr std::array<ConstraintInfo, 5> kConstraintInfo = {{
    {kFrequencyPlacement, "frequency placement", "/rev"},
    {kRotationalInertia, "rotational inertia", "of baseline"},
    {kBladeMass, "blade mass", "of baseline"},
    {kCollective, "collective", "deg"},
    {kSteadyHubLoads, "steady hub loads", "of thrust"},
}};
// The constraints `spec` switches on, in report order.
std::vector<ConstraintInfo> activeConstraints(const ConstraintsSpec& spec);

// One constraint at one design.
struct ConstraintValue {
  std::string name;  // one of the names above
  std::string unit;  // of value, bounds and margin
  double value = 0.0;
  std::optional<double> lower, upper;
  double margin = 0.0;     // to the nearest bound, negative when violated
  double violation = 0.0;  // max(0, -margin) over the constraint's scale
  std::string detail;      // what decides it (the mode and harmonic nearest, the load, kg ...)
  bool operator==(const ConstraintValue&) const = default;
};

struct ConstraintReport {
  std::vector<ConstraintValue> values;  // in the order of ConstraintsSpec's members
  double total_violation = 0.0;
  bool feasible() const { return total_violation == 0.0; }
};

// What the constraints measure a design against: the baseline design's mass, inertia, steady
// hub loads and thrust.
struct ConstraintReference {
  double blade_mass = 0.0;          // integral of m dr, model units (m0 R)
  double rotational_inertia = 0.0;  // integral of m r^2 dr, model units (m0 R^3)
  loads::LoadVector steady{};       // mean hub loads, model units
  double thrust = 0.0;              // steady Fz
};

// The blade's mass and rotational inertia about the shaft, exact for piecewise-linear m(x) over
// the rotor's sections (x = 0 at the axis), in model units.
double bladeMass(const model::RotorSpec& rotor);
double rotationalInertia(const model::RotorSpec& rotor);

// The reference of `baseline_rotor` (the design applied) and its converged result.
ConstraintReference constraintReference(const model::RotorSpec& baseline_rotor,
                                        const DesignResult& baseline);

// The constraints of `spec` at the rotor `rotor` (its design applied) whose evaluation gave
// `result`. The structural constraints are computed from the rotor alone; the collective and
// the steady hub loads need a converged result and are left out otherwise (a failed candidate's
// fitness is +infinity whatever its constraints). Throws std::runtime_error when the blade's
// modes cannot be computed or come out divergent (a design the model cannot resolve).
ConstraintReport evaluateConstraints(const ConstraintsSpec& spec, const model::RotorSpec& rotor,
                                     const DesignResult& result,
                                     const ConstraintReference& reference);

// The fitness the optimizers rank by: the objective of a feasible design, otherwise
// optim::infeasibleFitness of the total violation (every feasible design first, infeasible ones
// by their violation); +infinity stays +infinity.
double constrainedFitness(double objective, const ConstraintReport& report);

// Checks a spec built in code as the study file's reader does; throws InputError(source, key,
// problem) with keys such as "constraints.frequency_placement.margin_per_rev".
void validateConstraints(const ConstraintsSpec& spec, const std::string& source);

}  // namespace rotorstudio::study

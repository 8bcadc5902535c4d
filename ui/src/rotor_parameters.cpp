#include "rotorstudio/ui/rotor_parameters.hpp"

#include <QObject>

#include <cmath>
#include <numbers>
#include <type_traits>

namespace rotorstudio::ui {

namespace {

using Kind = RotorParameter::Kind;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLarge = 1e6;

// A member's value as the form shows it (enums by their index), and back: rounded for integers
// and enums, nonzero for flags.
template <class T>
double toShown(T v) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<double>(static_cast<int>(v));
  else
    return static_cast<double>(v);
}

template <class T>
T fromShown(double v) {
  if constexpr (std::is_same_v<T, bool>)
    return v != 0.0;
  else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>)
    return static_cast<T>(std::lround(v));
  else
    return static_cast<T>(v);
}

// A parameter read and written through `refOf`, a generic lambda returning a reference to the
// member in a (const or mutable) RotorSpec. The form shows member / scale.
template <class RefOf>
RotorParameter parameter(QString key, QString label, QString group, Kind kind, double lowest,
                         double highest, int decimals, RefOf refOf, double scale = 1.0) {
  RotorParameter p;
  p.key = std::move(key);
  p.label = std::move(label);
  p.group = std::move(group);
  p.kind = kind;
  p.lowest = lowest;
  p.highest = highest;
  p.decimals = decimals;
  p.get = [refOf, scale](const model::RotorSpec& r) { return toShown(refOf(r)) / scale; };
  p.set = [refOf, scale](model::RotorSpec& r, double v) {
    auto& member = refOf(r);
    member = fromShown<std::remove_cvref_t<decltype(member)>>(v * scale);
  };
  return p;
}

template <class RefOf>
RotorParameter real(QString key, QString label, QString group, double lowest, double highest,
                    int decimals, RefOf refOf, double scale = 1.0) {
  return parameter(std::move(key), std::move(label), std::move(group), Kind::Real, lowest, highest,
                   decimals, refOf, scale);
}

template <class RefOf>
RotorParameter integer(QString key, QString label, QString group, int lowest, int highest,
                       RefOf refOf) {
  return parameter(std::move(key), std::move(label), std::move(group), Kind::Integer, lowest,
                   highest, 0, refOf);
}

template <class RefOf>
RotorParameter choice(QString key, QString label, QString group, QStringList choices, RefOf refOf) {
  const auto last = static_cast<double>(choices.size() - 1);
  RotorParameter p = parameter(std::move(key), std::move(label), std::move(group), Kind::Choice,
                               0.0, last, 0, refOf);
  p.choices = std::move(choices);
  return p;
}

// Strictly positive values: the smallest step the widget shows.
double positive(int decimals) {
  return std::pow(10.0, -decimals);
}

std::vector<RotorParameter> makeParameters() {
  const QString rotor = QObject::tr("Rotor");
  const QString root = QObject::tr("Blade root");
  const QString airfoil = QObject::tr("Airfoil");
  const QString flight = QObject::tr("Flight condition and trim");
  const QString numerics = QObject::tr("Numerical model");
  const QString wake = QObject::tr("Free wake (inflow \"free wake\")");
  // clang-format off
  return {
    integer("blades", "Blades", rotor, 1, 12, [](auto& r) -> auto& { return r.blades; }),
    real("radius_m", "Radius R (m)", rotor, positive(3), kLarge, 3,
         [](auto& r) -> auto& { return r.radius_m; }),
    real("omega_rad_s", "Rotor speed (rad/s)", rotor, positive(3), kLarge, 3,
         [](auto& r) -> auto& { return r.omega_rad_s; }),
    real("reference_mass_kg_per_m", "Reference mass m0 (kg/m)", rotor, positive(3), kLarge, 3,
         [](auto& r) -> auto& { return r.reference_mass_kg_per_m; }),
    real("lock_number", "Lock number", rotor, positive(3), kLarge, 3,
         [](auto& r) -> auto& { return r.lock_number; }),
    real("solidity", "Solidity", rotor, positive(4), 1.0, 4,
         [](auto& r) -> auto& { return r.solidity; }),
    real("chord_over_radius", "Chord c/R", rotor, positive(4), 1.0, 4,
         [](auto& r) -> auto& { return r.chord_over_radius; }),
    real("precone_deg", "Precone (deg)", rotor, -15.0, 15.0, 2,
         [](auto& r) -> auto& { return r.precone; }, kDeg),
    real("pretwist_deg", "Linear twist, root to tip (deg)", rotor, -45.0, 45.0, 2,
         [](auto& r) -> auto& { return r.pretwist; }, kDeg),
    real("root_cutout", "Aerodynamic root cut-out r/R", rotor, 0.0, 0.999, 3,
         [](auto& r) -> auto& { return r.root_cutout; }),
    choice("root.type", "Root condition", root, {"cantilever", "flap_hinge", "flap_lag_hinge"},
           [](auto& r) -> auto& { return r.root.type; }),
    real("root.offset", "Hinge or clamp offset e", root, 0.0, 0.999, 3,
         [](auto& r) -> auto& { return r.root.offset; }),
    real("root.flap_spring", "Flap spring (hinged roots)", root, 0.0, kLarge, 4,
         [](auto& r) -> auto& { return r.root.flap_spring; }),
    real("root.lag_spring", "Lag spring (flap-lag hinge)", root, 0.0, kLarge, 4,
         [](auto& r) -> auto& { return r.root.lag_spring; }),
    real("root.torsion_spring", "Control stiffness (0: rigid)", root, 0.0, kLarge, 4,
         [](auto& r) -> auto& { return r.root.torsion_spring; }),
    real("airfoil.lift_slope", "Lift slope (1/rad)", airfoil, positive(3), 100.0, 3,
         [](auto& r) -> auto& { return r.airfoil.lift_slope; }),
    real("airfoil.cd0", "cd0", airfoil, 0.0, 1.0, 4, [](auto& r) -> auto& { return r.airfoil.cd0; }),
    real("airfoil.cd2", "cd2 (1/rad^2)", airfoil, 0.0, 100.0, 3,
         [](auto& r) -> auto& { return r.airfoil.cd2; }),
    real("airfoil.cm0", "cm0", airfoil, -1.0, 1.0, 4, [](auto& r) -> auto& { return r.airfoil.cm0; }),
    real("airfoil.alpha1_deg", "Kirchhoff break alpha1 (deg)", airfoil, 1.0, 40.0, 2,
         [](auto& r) -> auto& { return r.airfoil.alpha1; }, kDeg),
    real("airfoil.s1_deg", "Kirchhoff S1 (deg)", airfoil, positive(3), 90.0, 3,
         [](auto& r) -> auto& { return r.airfoil.s1; }, kDeg),
    real("airfoil.s2_deg", "Kirchhoff S2 (deg)", airfoil, positive(3), 90.0, 3,
         [](auto& r) -> auto& { return r.airfoil.s2; }, kDeg),
    real("flight.advance_ratio", "Advance ratio mu", flight, 0.0, 0.6, 3,
         [](auto& r) -> auto& { return r.flight.advance_ratio; }),
    real("flight.ct_over_sigma", "CT / sigma", flight, positive(4), 0.2, 4,
         [](auto& r) -> auto& { return r.flight.ct_over_sigma; }),
    choice("flight.trim", "Trim", flight, {"propulsive", "wind_tunnel", "none"},
           [](auto& r) -> auto& { return r.flight.trim; }),
    real("flight.shaft_tilt_deg", "Shaft tilt, wind tunnel or no trim (deg)", flight, -30.0,
         30.0, 2, [](auto& r) -> auto& { return r.flight.shaft_tilt; }, kDeg),
    real("flight.controls.theta0_deg", "Collective at the root, no trim (deg)", flight, -20.0,
         40.0, 3, [](auto& r) -> auto& { return r.flight.controls.theta0; }, kDeg),
    real("flight.controls.theta1c_deg", "Lateral cyclic theta1c, no trim (deg)", flight, -20.0,
         20.0, 3, [](auto& r) -> auto& { return r.flight.controls.theta1c; }, kDeg),
    real("flight.controls.theta1s_deg", "Longitudinal cyclic theta1s, no trim (deg)", flight,
         -20.0, 20.0, 3, [](auto& r) -> auto& { return r.flight.controls.theta1s; }, kDeg),
    real("flight.fuselage.flat_plate_area_ratio", "Flat-plate area f / (pi R^2)", flight, 0.0,
         1.0, 4, [](auto& r) -> auto& { return r.flight.fuselage.flat_plate_area_ratio; }),
    real("flight.fuselage.cg_below_hub", "Hub above the CG (/R)", flight, -10.0, 10.0, 3,
         [](auto& r) -> auto& { return r.flight.fuselage.cg_below_hub; }),
    real("flight.fuselage.cg_aft_of_hub", "CG aft of the shaft (/R)", flight, -10.0, 10.0, 3,
         [](auto& r) -> auto& { return r.flight.fuselage.cg_aft_of_hub; }),
    real("flight.tail_rotor_arm", "Tail-rotor arm (/R)", flight, positive(3), 100.0, 3,
         [](auto& r) -> auto& { return r.flight.tail_rotor_arm; }),
    integer("analysis.modes", "Modes", numerics, 1, 60,
            [](auto& r) -> auto& { return r.analysis.modes; }),
    integer("analysis.elements", "Beam elements", numerics, 1, 100,
            [](auto& r) -> auto& { return r.analysis.elements; }),
    integer("analysis.time_elements", "Time elements", numerics, 1, 64,
            [](auto& r) -> auto& { return r.analysis.time_elements; }),
    integer("analysis.time_order", "Time element order", numerics, 1, 10,
            [](auto& r) -> auto& { return r.analysis.time_order; }),
    integer("analysis.aero_stations", "Aerodynamic stations, outboard (uniform, linear)",
            numerics, 1, 100, [](auto& r) -> auto& { return r.analysis.aero_stations; }),
    integer("analysis.aero_root_stations", "Aerodynamic stations, root (uniform, linear)",
            numerics, 0, 100, [](auto& r) -> auto& { return r.analysis.aero_root_stations; }),
    real("analysis.aero_root_segment_end", "Root segment ends at r/R", numerics, 0.0, 0.999, 3,
         [](auto& r) -> auto& { return r.analysis.aero_root_segment_end; }),
    real("analysis.indicial_fade_start_deg", "Unsteady hand-over starts at |alpha| (deg)",
         numerics, 0.0, 90.0, 1,
         [](auto& r) -> auto& { return r.analysis.indicial_fade_start; }, kDeg),
    real("analysis.indicial_fade_end_deg", "Unsteady hand-over ends at |alpha| (deg)", numerics,
         0.0, 90.0, 1,
         [](auto& r) -> auto& { return r.analysis.indicial_fade_end; }, kDeg),
    integer("analysis.azimuth_steps", "Azimuth steps", numerics, 8, 3600,
            [](auto& r) -> auto& { return r.analysis.azimuth_steps; }),
    choice("analysis.tip_loss", "Tip loss", numerics, {"off", "on"},
           [](auto& r) -> auto& { return r.analysis.tip_loss; }),
    real("analysis.structural_damping", "Structural damping ratio", numerics, 0.0, 0.999, 3,
         [](auto& r) -> auto& { return r.analysis.structural_damping; }),
    real("analysis.free_wake.dpsi_deg", "Azimuth and age step (deg)", wake, 1.0, 30.0, 2,
         [](auto& r) -> auto& { return r.analysis.free_wake.dpsi; }, kDeg),
    real("analysis.free_wake.wake_turns", "Wake length (turns)", wake, positive(2), 20.0, 2,
         [](auto& r) -> auto& { return r.analysis.free_wake.wake_turns; }),
    real("analysis.free_wake.core_radius_chords", "Initial core radius (chords)", wake,
         positive(3), 10.0, 3,
         [](auto& r) -> auto& { return r.analysis.free_wake.core_radius_chords; }),
    real("analysis.free_wake.core_growth_delta", "Core growth factor delta", wake, 0.0, kLarge, 1,
         [](auto& r) -> auto& { return r.analysis.free_wake.core_growth_delta; }),
    real("analysis.free_wake.relaxation", "Relaxation factor", wake, positive(2), 1.0, 2,
         [](auto& r) -> auto& { return r.analysis.free_wake.relaxation; }),
    real("analysis.free_wake.tolerance", "RMS tolerance (R)", wake, positive(5), 1.0, 5,
         [](auto& r) -> auto& { return r.analysis.free_wake.tolerance; }),
    integer("analysis.free_wake.max_iterations", "Relaxation iterations at most", wake, 1, 10000,
            [](auto& r) -> auto& { return r.analysis.free_wake.max_iterations; }),
    integer("analysis.free_wake.aero_stations", "Aerodynamic stations, outboard", wake, 1, 100,
            [](auto& r) -> auto& { return r.analysis.free_wake.aero_stations; }),
    integer("analysis.free_wake.aero_root_stations", "Aerodynamic stations, root segment", wake,
            0, 100, [](auto& r) -> auto& { return r.analysis.free_wake.aero_root_stations; }),
    choice("analysis.free_wake.far_wake", "Beyond the last turn", wake, {"none", "cylinder"},
           [](auto& r) -> auto& { return r.analysis.free_wake.far_wake; }),
  };
  // clang-format on
}

}  // namespace

const std::vector<RotorParameter>& rotorParameters() {
  static const std::vector<RotorParameter> parameters = makeParameters();
  return parameters;
}

}  // namespace rotorstudio::ui

#pragma once
// AnalysisSettings: the numerical model (rotor file `analysis`). Free-wake parameters are
// validated and kept here for the free-wake issue; angles in radians.
#include <initializer_list>
#include <numbers>

namespace rotorstudio::model {

enum class Aerodynamics { QuasiSteady, Unsteady };
enum class InflowKind { Uniform, Linear, FreeWake };
// What stands for the free wake beyond its last turn (free_wake.hpp, FreeWakeConfig): nothing, or
// semi-infinite vortex cylinders continuing the tip vortex and the inboard sheet.
enum class FarWake { None, Cylinder };

// The spellings of the enumerators in rotor and study files, on the command line and in the GUI,
// indexed by the enumerator's value.
inline constexpr std::initializer_list<const char*> kAerodynamicsNames = {"quasi_steady",
                                                                          "unsteady"};
inline constexpr std::initializer_list<const char*> kInflowNames = {"uniform", "linear",
                                                                    "free_wake"};
inline constexpr std::initializer_list<const char*> kFarWakeNames = {"none", "cylinder"};

constexpr const char* nameOf(Aerodynamics value) {
  return kAerodynamicsNames.begin()[static_cast<int>(value)];
}
constexpr const char* nameOf(InflowKind value) {
  return kInflowNames.begin()[static_cast<int>(value)];
}
constexpr const char* nameOf(FarWake value) {
  return kFarWakeNames.begin()[static_cast<int>(value)];
}

struct FreeWakeSettings {
  double dpsi = 0.17453292519943295;  // azimuth and wake-age step (10 deg)
  double wake_turns = 3.0;            // wake length in revolutions
  double core_radius_chords = 0.1;    // initial Vatistas core radius, in chords
  double core_growth_delta = 100.0;   // turbulent viscosity factor delta
  double relaxation = 0.5;            // predictor-corrector relaxation factor
  double tolerance = 1e-3;            // RMS geometry change for convergence
  int max_iterations = 40;
  // The wake beyond its last turn: in hover it raises the mean inflow by about 5 % and the
  // induced power factor by 3 %; at mu = 0.3 it changes the baseline by less than 0.1 %
  // (docs/free_wake.md, "The far wake").
  FarWake far_wake = FarWake::Cylinder;
  // The airload stations with the free wake, in place of AnalysisSettings' aero_stations and
  // aero_root_stations (the root segment's end is shared). A vortex passing the blade within a
  // chord or two is seen through the 0.5-chord blade core, and the stations must resolve that
  // width: with 15 outer stations (the linear-inflow preset) the free-wake 4/rev Mz is 40 % below
  // its value at 30 to 90 (docs/free_wake.md, "The spanwise stations and the free wake").
  int aero_stations = 30;
  int aero_root_stations = 8;
};

struct AnalysisSettings {
  int modes = 8;          // normal modes kept for the response
  int elements = 10;      // beam finite elements in space
  int time_elements = 8;  // finite elements in time over one revolution
  int time_order = 5;     // Lagrange order of each time element
  // Airload stations along the span with uniform and linear inflow (the free wake has its own
  // counts, FreeWakeSettings; airloadStations): aero_root_stations Gauss points on [root_cutout,
  // aero_root_segment_end] and aero_stations on [aero_root_segment_end, 1] (docs/aerodynamics.md,
  // "Spanwise stations"); with aero_root_stations = 0, or a root cut-out at or outboard of
  // aero_root_segment_end, aero_stations on [root_cutout, 1]. The
  // inner segment resolves the reverse-flow region (x < mu on the retreating side), where the
  // airloads change steeply with x.
  int aero_stations = 15;
  int aero_root_stations = 8;
  double aero_root_segment_end = 0.4;
  // With unsteady aerodynamics the indicial model's dynamic coefficients (lift deficiency,
  // impulsive loads, lagged separation) hand over to its static ones (the Kirchhoff curve) as the
  // airfoil angle |alpha| goes from indicial_fade_start to indicial_fade_end (rad; a smooth step;
  // docs/aerodynamics.md, "Hand-over").
  double indicial_fade_start = 30.0 * std::numbers::pi / 180.0;
  double indicial_fade_end = 50.0 * std::numbers::pi / 180.0;
  int azimuth_steps = 72;  // output resolution over one revolution
  Aerodynamics aerodynamics = Aerodynamics::Unsteady;
  bool tip_loss = true;
  // Rotary inertia of the section in bending (m k_m^2 moved by the slopes); off by default, as
  // the Hodges-Dowell ordering (and UMARC) drop it.
  bool rotary_inertia = false;
  // Modal structural damping ratio zeta, the same for every mode (adds 2 zeta omega_k p_k' to the
  // modal equations); 0 by default, as in the paper.
  double structural_damping = 0.0;
  InflowKind inflow = InflowKind::Linear;
  FreeWakeSettings free_wake;
};

// The airload stations an evaluation with these settings uses: Gauss points on
// [root_cutout, aero_root_segment_end] and on the rest of the span (AnalysisSettings).
struct StationCounts {
  int root = 0;   // on the root segment
  int outer = 0;  // outboard of it
};
// The free wake's own counts (FreeWakeSettings) with the free-wake inflow, else the analysis'.
constexpr StationCounts airloadStations(const AnalysisSettings& a) {
  return a.inflow == InflowKind::FreeWake
             ? StationCounts{a.free_wake.aero_root_stations, a.free_wake.aero_stations}
             : StationCounts{a.aero_root_stations, a.aero_stations};
}

}  // namespace rotorstudio::model

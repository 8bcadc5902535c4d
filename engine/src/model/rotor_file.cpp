// Rotor file reading, writing and validation (docs/interfaces.md, `rotorstudio.rotor/1`).
#include "rotorstudio/model/rotor_file.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <numbers>
#include <sstream>

#include "json_reader.hpp"
#include "rotor_file_keys.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::model {

namespace {

using nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;

// The largest values any rotor has (the baseline's in brackets), beyond which an input is a
// mistake, not a design: the model would be asked for frequencies of 1e145 /rev or a tip speed
// of 1e308 m/s. Section values are nondimensional (stiffness over m0 Omega^2 R^4, EA over
// m0 Omega^2 R^2, mass over m0).
constexpr double kMaxBendingStiffness = 1e4;  // EIy, EIz, GJ (0.0108, 0.0268, 0.00615)
constexpr double kMaxAxialStiffness = 1e7;    // EA (400)
constexpr double kMaxMassRatio = 1e3;         // mass (1)
constexpr double kMaxRadiusM = 100.0;         // radius_m (4.94)
constexpr double kMaxOmegaRadS = 1e4;         // omega_rad_s (40.1)
constexpr double kMaxReferenceMass = 1e4;     // reference_mass_kg_per_m (6.46)

// Enum spellings, indexed by the enum's value; parse and write both use these tables.
constexpr std::initializer_list<const char*> kRootTypes = {"cantilever", "flap_hinge",
                                                           "flap_lag_hinge"};
constexpr std::initializer_list<const char*> kTrimKinds = {"propulsive", "wind_tunnel", "none"};

template <typename Enum>
const char* nameOf(std::initializer_list<const char*> names, Enum value) {
  return names.begin()[static_cast<int>(value)];
}

RootCondition readRoot(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kRoot);
  RootCondition root;
  root.type = static_cast<RootType>(r.choice("type", kRootTypes));
  root.offset = r.numberIn("offset", 0.0, 1.0, false, 0.0);
  root.flap_spring = r.number("flap_spring", Bound::NonNegative, 0.0);
  root.lag_spring = r.number("lag_spring", Bound::NonNegative, 0.0);
  root.torsion_spring = r.number("torsion_spring", Bound::NonNegative, 0.0);
  if (!root.flapHinged() && root.flap_spring != 0.0) {
    r.fail("flap_spring", "acts across a flap hinge; a cantilever root has none (set 0)");
  }
  if (!root.lagHinged() && root.lag_spring != 0.0) {
    r.fail("lag_spring", "acts across a lag hinge; this root type has none (set 0)");
  }
  return root;
}

aero::Airfoil readAirfoil(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kAirfoil);
  aero::Airfoil a;
  a.lift_slope = r.number("lift_slope", Bound::Positive);
  a.cd0 = r.number("cd0", Bound::NonNegative);
  a.cd2 = r.number("cd2", Bound::NonNegative);
  a.cm0 = r.number("cm0", Bound::Any, a.cm0);
  a.alpha1 = r.numberIn("alpha1_deg", 1.0, 40.0, true, a.alpha1 / kDeg) * kDeg;
  a.s1 = r.number("s1_deg", Bound::Positive, a.s1 / kDeg) * kDeg;
  a.s2 = r.number("s2_deg", Bound::Positive, a.s2 / kDeg) * kDeg;
  return a;
}

SectionProperties readSection(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kSection);
  SectionProperties s;
  s.x = r.number("x");
  s.EIy = r.positiveUpTo("EIy", kMaxBendingStiffness);
  s.EIz = r.positiveUpTo("EIz", kMaxBendingStiffness);
  s.GJ = r.positiveUpTo("GJ", kMaxBendingStiffness);
  s.EA = r.positiveUpTo("EA", kMaxAxialStiffness);
  s.mass = r.positiveUpTo("mass", kMaxMassRatio);
  s.km1 = r.number("km1", Bound::NonNegative);
  s.km2 = r.number("km2", Bound::NonNegative);
  if (s.km1 == 0.0 && s.km2 == 0.0)
    r.fail("km2", "km1 and km2 are both zero: no torsion inertia");
  s.cg_offset = r.number("cg_offset", Bound::Any, 0.0);
  s.tension_offset = r.number("tension_offset", Bound::Any, 0.0);
  return s;
}

std::vector<SectionProperties> readSections(const JsonReader& top) {
  const auto& array = top.array("sections");
  if (array.size() < 2)
    top.fail("sections", "needs at least two stations (x = 0 and x = 1)");
  std::vector<SectionProperties> sections;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const JsonReader r = top.element("sections", i);
    sections.push_back(readSection(r));
    const double x = sections.back().x;
    if (i == 0 && x != 0.0)
      r.fail("x", "the first station must be at x = 0");
    if (i > 0 && !(x > sections[i - 1].x))
      r.fail("x", "stations must increase strictly");
    if (i + 1 == array.size() && x != 1.0)
      r.fail("x", "the last station must be at x = 1");
  }
  return sections;
}

FlightCondition readFlight(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kFlight);
  FlightCondition f;
  f.advance_ratio = r.numberIn("advance_ratio", 0.0, 0.6, true, f.advance_ratio);
  if (!r.has("advance_ratio"))
    r.fail("advance_ratio", "missing key");
  f.ct_over_sigma = r.number("ct_over_sigma", Bound::Positive);
  if (f.ct_over_sigma > 0.2)
    r.fail("ct_over_sigma", "must be at most 0.2 (beyond stall)");
  f.trim = static_cast<TrimKind>(r.choice("trim", kTrimKinds));
  f.shaft_tilt = r.numberIn("shaft_tilt_deg", -30.0, 30.0, true, 0.0) * kDeg;
  if (r.has("controls")) {
    const JsonReader c = r.object("controls");
    c.refuseUnknownKeys(keys::kControls);
    f.controls.theta0 = c.numberIn("theta0_deg", -20.0, 40.0, true, 0.0) * kDeg;
    f.controls.theta1c = c.numberIn("theta1c_deg", -20.0, 20.0, true, 0.0) * kDeg;
    f.controls.theta1s = c.numberIn("theta1s_deg", -20.0, 20.0, true, 0.0) * kDeg;
  } else if (f.trim == TrimKind::None) {
    r.fail("controls",
           "missing: trim \"none\" flies the controls theta0_deg, theta1c_deg, "
           "theta1s_deg given here");
  }
  if (r.has("fuselage")) {
    const JsonReader fu = r.object("fuselage");
    fu.refuseUnknownKeys(keys::kFuselage);
    f.fuselage.flat_plate_area_ratio =
        fu.number("flat_plate_area_ratio", Bound::NonNegative, f.fuselage.flat_plate_area_ratio);
    f.fuselage.cg_below_hub = fu.number("cg_below_hub", Bound::Any, f.fuselage.cg_below_hub);
    f.fuselage.cg_aft_of_hub = fu.number("cg_aft_of_hub", Bound::Any, f.fuselage.cg_aft_of_hub);
  }
  f.tail_rotor_arm = r.number("tail_rotor_arm", Bound::Positive, f.tail_rotor_arm);
  return f;
}

FreeWakeSettings readFreeWake(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kFreeWake);
  FreeWakeSettings w;
  w.dpsi = r.numberIn("dpsi_deg", 1.0, 30.0, true, w.dpsi / kDeg) * kDeg;
  w.wake_turns = r.numberIn("wake_turns", 0.25, 20.0, true, w.wake_turns);
  w.core_radius_chords = r.number("core_radius_chords", Bound::Positive, w.core_radius_chords);
  w.core_growth_delta = r.number("core_growth_delta", Bound::NonNegative, w.core_growth_delta);
  w.relaxation = r.numberIn("relaxation", 0.01, 1.0, true, w.relaxation);
  w.tolerance = r.number("tolerance", Bound::Positive, w.tolerance);
  w.max_iterations = r.integer("max_iterations", 1, 10000, w.max_iterations);
  w.aero_stations = r.integer("aero_stations", 1, 100, w.aero_stations);
  w.aero_root_stations = r.integer("aero_root_stations", 0, 100, w.aero_root_stations);
  w.far_wake =
      static_cast<FarWake>(r.choice("far_wake", kFarWakeNames, static_cast<int>(w.far_wake)));
  return w;
}

AnalysisSettings readAnalysis(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kAnalysis);
  AnalysisSettings a;
  a.modes = r.integer("modes", 1, 60, a.modes);
  a.elements = r.integer("elements", 1, 100, a.elements);
  a.time_elements = r.integer("time_elements", 1, 64, a.time_elements);
  a.time_order = r.integer("time_order", 1, 10, a.time_order);
  a.aero_stations = r.integer("aero_stations", 1, 100, a.aero_stations);
  a.aero_root_stations = r.integer("aero_root_stations", 0, 100, a.aero_root_stations);
  a.aero_root_segment_end =
      r.numberIn("aero_root_segment_end", 0.0, 1.0, false, a.aero_root_segment_end);
  a.indicial_fade_start =
      r.numberIn("indicial_fade_start_deg", 0.0, 90.0, true, a.indicial_fade_start / kDeg) * kDeg;
  a.indicial_fade_end =
      r.numberIn("indicial_fade_end_deg", 0.0, 90.0, true, a.indicial_fade_end / kDeg) * kDeg;
  if (a.indicial_fade_end <= a.indicial_fade_start)
    r.fail("indicial_fade_end_deg", "must be above indicial_fade_start_deg");
  a.azimuth_steps = r.integer("azimuth_steps", 8, 3600, a.azimuth_steps);
  a.aerodynamics = static_cast<Aerodynamics>(
      r.choice("aerodynamics", kAerodynamicsNames, static_cast<int>(a.aerodynamics)));
  a.tip_loss = r.boolean("tip_loss", a.tip_loss);
  a.rotary_inertia = r.boolean("rotary_inertia", a.rotary_inertia);
  a.structural_damping = r.numberIn("structural_damping", 0.0, 1.0, false, a.structural_damping);
  a.inflow = static_cast<InflowKind>(r.choice("inflow", kInflowNames, static_cast<int>(a.inflow)));
  if (r.has("free_wake"))
    a.free_wake = readFreeWake(r.object("free_wake"));
  return a;
}

}  // namespace

RotorSpec parseRotor(std::string_view text, const std::string& source) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers out of double range
    throw InputError(source, "(file)", std::string("not valid JSON: ") + e.what());
  }
  const JsonReader top(document, source, "");
  if (top.text("format") != kRotorFormat) {
    top.fail("format",
             "unknown format \"" + top.text("format") + "\" (expected \"" + kRotorFormat + "\")");
  }
  top.refuseUnknownKeys(keys::kRotor);
  RotorSpec r;
  r.name = top.text("name");
  r.blades = top.integer("blades", 1, 12);
  r.radius_m = top.positiveUpTo("radius_m", kMaxRadiusM);
  r.omega_rad_s = top.positiveUpTo("omega_rad_s", kMaxOmegaRadS);
  r.reference_mass_kg_per_m = top.positiveUpTo("reference_mass_kg_per_m", kMaxReferenceMass);
  r.lock_number = top.number("lock_number", Bound::Positive);
  r.solidity = top.number("solidity", Bound::Positive);
  r.chord_over_radius = top.number("chord_over_radius", Bound::Positive);
  r.precone = top.number("precone_deg") * kDeg;
  if (std::abs(r.precone) > 15.0 * kDeg)
    top.fail("precone_deg", "must be within +-15 deg");
  r.pretwist = top.number("pretwist_deg") * kDeg;
  if (std::abs(r.pretwist) > 45.0 * kDeg)
    top.fail("pretwist_deg", "must be within +-45 deg");
  r.root_cutout = top.numberIn("root_cutout", 0.0, 1.0, false, 0.0);
  if (!top.has("root_cutout"))
    top.fail("root_cutout", "missing key");
  r.root = readRoot(top.object("root"));
  r.airfoil = readAirfoil(top.object("airfoil"));
  r.sections = readSections(top);
  r.flight = readFlight(top.object("flight"));
  if (top.has("analysis"))
    r.analysis = readAnalysis(top.object("analysis"));
  if (r.root_cutout < r.root.offset) {
    top.fail("root_cutout", "must not lie inboard of the root offset");
  }
  return r;
}

RotorSpec readRotorFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "(file)", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return parseRotor(text.str(), path.string());
}

std::string writeRotor(const RotorSpec& r) {
  json sections = json::array();
  for (const auto& s : r.sections) {
    sections.push_back({{"x", s.x},
                        {"EIy", s.EIy},
                        {"EIz", s.EIz},
                        {"GJ", s.GJ},
                        {"EA", s.EA},
                        {"mass", s.mass},
                        {"km1", s.km1},
                        {"km2", s.km2},
                        {"cg_offset", s.cg_offset},
                        {"tension_offset", s.tension_offset}});
  }
  const auto& a = r.analysis;
  const auto& w = a.free_wake;
  const json doc = {{"format", kRotorFormat},
                    {"name", r.name},
                    {"blades", r.blades},
                    {"radius_m", r.radius_m},
                    {"omega_rad_s", r.omega_rad_s},
                    {"reference_mass_kg_per_m", r.reference_mass_kg_per_m},
                    {"lock_number", r.lock_number},
                    {"solidity", r.solidity},
                    {"chord_over_radius", r.chord_over_radius},
                    {"precone_deg", r.precone / kDeg},
                    {"pretwist_deg", r.pretwist / kDeg},
                    {"root_cutout", r.root_cutout},
                    {"root",
                     {{"type", nameOf(kRootTypes, r.root.type)},
                      {"offset", r.root.offset},
                      {"flap_spring", r.root.flap_spring},
                      {"lag_spring", r.root.lag_spring},
                      {"torsion_spring", r.root.torsion_spring}}},
                    {"airfoil",
                     {{"lift_slope", r.airfoil.lift_slope},
                      {"cd0", r.airfoil.cd0},
                      {"cd2", r.airfoil.cd2},
                      {"cm0", r.airfoil.cm0},
                      {"alpha1_deg", r.airfoil.alpha1 / kDeg},
                      {"s1_deg", r.airfoil.s1 / kDeg},
                      {"s2_deg", r.airfoil.s2 / kDeg}}},
                    {"sections", sections},
                    {"flight",
                     {{"advance_ratio", r.flight.advance_ratio},
                      {"ct_over_sigma", r.flight.ct_over_sigma},
                      {"trim", nameOf(kTrimKinds, r.flight.trim)},
                      {"shaft_tilt_deg", r.flight.shaft_tilt / kDeg},
                      {"controls",
                       {{"theta0_deg", r.flight.controls.theta0 / kDeg},
                        {"theta1c_deg", r.flight.controls.theta1c / kDeg},
                        {"theta1s_deg", r.flight.controls.theta1s / kDeg}}},
                      {"fuselage",
                       {{"flat_plate_area_ratio", r.flight.fuselage.flat_plate_area_ratio},
                        {"cg_below_hub", r.flight.fuselage.cg_below_hub},
                        {"cg_aft_of_hub", r.flight.fuselage.cg_aft_of_hub}}},
                      {"tail_rotor_arm", r.flight.tail_rotor_arm}}},
                    {"analysis",
                     {{"modes", a.modes},
                      {"elements", a.elements},
                      {"time_elements", a.time_elements},
                      {"time_order", a.time_order},
                      {"aero_stations", a.aero_stations},
                      {"aero_root_stations", a.aero_root_stations},
                      {"aero_root_segment_end", a.aero_root_segment_end},
                      {"indicial_fade_start_deg", a.indicial_fade_start / kDeg},
                      {"indicial_fade_end_deg", a.indicial_fade_end / kDeg},
                      {"azimuth_steps", a.azimuth_steps},
                      {"aerodynamics", nameOf(a.aerodynamics)},
                      {"tip_loss", a.tip_loss},
                      {"rotary_inertia", a.rotary_inertia},
                      {"structural_damping", a.structural_damping},
                      {"inflow", nameOf(a.inflow)},
                      {"free_wake",
                       {{"dpsi_deg", w.dpsi / kDeg},
                        {"wake_turns", w.wake_turns},
                        {"core_radius_chords", w.core_radius_chords},
                        {"core_growth_delta", w.core_growth_delta},
                        {"relaxation", w.relaxation},
                        {"tolerance", w.tolerance},
                        {"max_iterations", w.max_iterations},
                        {"aero_stations", w.aero_stations},
                        {"aero_root_stations", w.aero_root_stations},
                        {"far_wake", nameOf(w.far_wake)}}}}}};
  return doc.dump(2) + "\n";
}

void validateRotor(const RotorSpec& rotor, const std::string& source) {
  // The file reader holds every rule; a rotor built in code is checked by the same rules.
  for (const auto& s : rotor.sections) {
    if (!std::isfinite(s.x))
      throw InputError(source, "sections", "a station x is not finite");
  }
  (void)parseRotor(writeRotor(rotor), source);
}

}  // namespace rotorstudio::model

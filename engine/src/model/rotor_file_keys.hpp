#pragma once
// The keys each object of a rotor file (`rotorstudio.rotor/1`) may hold, one list per object:
// the reader refuses any other key (JsonReader::refuseUnknownKeys) but those starting with "x-"
// and an "extensions" object, which hold a user's notes. A new key goes into its object's list
// here and into the reader and writer of rotor_file.cpp.
#include <initializer_list>

namespace rotorstudio::model::keys {

inline constexpr std::initializer_list<const char*> kRotor = {
    "format",      "name",         "blades",
    "radius_m",    "omega_rad_s",  "reference_mass_kg_per_m",
    "lock_number", "solidity",     "chord_over_radius",
    "precone_deg", "pretwist_deg", "root_cutout",
    "root",        "airfoil",      "sections",
    "flight",      "analysis",     "assumed"};  // assumed: the preset's notes

inline constexpr std::initializer_list<const char*> kRoot = {"type", "offset", "flap_spring",
                                                             "lag_spring", "torsion_spring"};

inline constexpr std::initializer_list<const char*> kAirfoil = {
    "lift_slope", "cd0", "cd2", "cm0", "alpha1_deg", "s1_deg", "s2_deg"};

inline constexpr std::initializer_list<const char*> kSection = {
    "x", "EIy", "EIz", "GJ", "EA", "mass", "km1", "km2", "cg_offset", "tension_offset"};

inline constexpr std::initializer_list<const char*> kFlight = {
    "advance_ratio", "ct_over_sigma",  "trim",    "shaft_tilt_deg",
    "fuselage",      "tail_rotor_arm", "controls"};

inline constexpr std::initializer_list<const char*> kControls = {"theta0_deg", "theta1c_deg",
                                                                 "theta1s_deg"};

inline constexpr std::initializer_list<const char*> kFuselage = {"flat_plate_area_ratio",
                                                                 "cg_below_hub", "cg_aft_of_hub"};

inline constexpr std::initializer_list<const char*> kAnalysis = {"modes",
                                                                 "elements",
                                                                 "time_elements",
                                                                 "time_order",
                                                                 "aero_stations",
                                                                 "aero_root_stations",
                                                                 "aero_root_segment_end",
                                                                 "indicial_fade_start_deg",
                                                                 "indicial_fade_end_deg",
                                                                 "azimuth_steps",
                                                                 "aerodynamics",
                                                                 "tip_loss",
                                                                 "rotary_inertia",
                                                                 "structural_damping",
                                                                 "inflow",
                                                                 "free_wake"};

inline constexpr std::initializer_list<const char*> kFreeWake = {
    "dpsi_deg",  "wake_turns",     "core_radius_chords", "core_growth_delta",  "relaxation",
    "tolerance", "max_iterations", "aero_stations",      "aero_root_stations", "far_wake"};

}  // namespace rotorstudio::model::keys

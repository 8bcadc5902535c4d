#pragma once
// The keys each object of a study file (`rotorstudio.study/1`) may hold, one list per object: the
// reader refuses any other key (JsonReader::refuseUnknownKeys) but those starting with "x-" and
// an "extensions" object, which hold a user's notes. An inline rotor is a rotor file's object
// (model/rotor_file_keys.hpp).
#include <initializer_list>

namespace rotorstudio::study::keys {

inline constexpr std::initializer_list<const char*> kStudy = {
    "format", "name",   "rotor",     "model",       "variables", "objective",
    "ga",     "budget", "optimizer", "constraints", "conditions"};

// "constraints" (design_constraints.hpp): one object per constraint that is on.
inline constexpr std::initializer_list<const char*> kConstraints = {
    "frequency_placement", "rotational_inertia", "blade_mass", "collective", "steady_hub_loads"};
inline constexpr std::initializer_list<const char*> kFrequencyPlacement = {
    "margin_per_rev", "up_to_per_rev", "highest_harmonic", "speed_range", "speeds", "exclude"};
inline constexpr std::initializer_list<const char*> kInertia = {"min_fraction"};
inline constexpr std::initializer_list<const char*> kMass = {"min_fraction", "max_fraction"};
inline constexpr std::initializer_list<const char*> kCollective = {"lower_deg", "upper_deg"};
inline constexpr std::initializer_list<const char*> kSteadyLoads = {"max_change"};

inline constexpr std::initializer_list<const char*> kBudget = {"response_iterations", "wall_s"};

inline constexpr std::initializer_list<const char*> kModel = {"inflow", "aerodynamics"};

inline constexpr std::initializer_list<const char*> kVariable = {"name", "active", "lower",
                                                                 "upper"};

inline constexpr std::initializer_list<const char*> kObjective = {"kind", "weights", "utopia",
                                                                  "objectives", "over_conditions"};

// One element of "conditions".
inline constexpr std::initializer_list<const char*> kCondition = {"advance_ratio", "ct_over_sigma",
                                                                  "weight"};

inline constexpr std::initializer_list<const char*> kGa = {
    "population", "generations", "crossover_rate",    "mutation_rate", "operators",
    "tournament", "elitism",     "stall_generations", "seed",          "threads"};

// "optimizer": its "kind", then per kind: paper_ga the keys of "ga"; cmaes, de and nsga2 the
// settings they share with the GA and their own.
inline constexpr std::initializer_list<const char*> kOptimizerPaperGa = {
    "kind",       "population", "generations",       "crossover_rate", "mutation_rate", "operators",
    "tournament", "elitism",    "stall_generations", "seed",           "threads"};
inline constexpr std::initializer_list<const char*> kOptimizerCmaes = {
    "kind",    "population", "generations",       "stall_generations", "seed",
    "threads", "sigma0",     "restart_tolerance", "restart_growth"};
inline constexpr std::initializer_list<const char*> kOptimizerDe = {
    "kind",    "population", "generations",       "stall_generations", "seed",
    "threads", "variant",    "restart_tolerance", "restart_growth"};

inline constexpr std::initializer_list<const char*> kOptimizerNsga2 = {
    "kind", "population", "generations", "seed", "threads", "cr", "eta_c", "m", "eta_m"};

}  // namespace rotorstudio::study::keys

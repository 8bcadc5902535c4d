#pragma once
// The keys each object of a study file (`rotorstudio.study/1`) may hold, one list per object: the
// reader refuses any other key (JsonReader::refuseUnknownKeys) but those starting with "x-" and
// an "extensions" object, which hold a user's notes. An inline rotor is a rotor file's object
// (model/rotor_file_keys.hpp).
#include <initializer_list>

namespace rotorstudio::study::keys {

inline constexpr std::initializer_list<const char*> kStudy = {
    "format", "name", "rotor", "model", "variables", "objective", "ga", "budget", "optimizer"};

inline constexpr std::initializer_list<const char*> kBudget = {"response_iterations", "wall_s"};

inline constexpr std::initializer_list<const char*> kModel = {"inflow", "aerodynamics"};

inline constexpr std::initializer_list<const char*> kVariable = {"name", "active", "lower",
                                                                 "upper"};

inline constexpr std::initializer_list<const char*> kObjective = {"kind", "weights", "utopia",
                                                                  "objectives"};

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

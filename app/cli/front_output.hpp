#pragma once
// A pareto run's front as the CLI shows it (report --run, optimize): a table with one column per
// objective (over the baseline's value) and the design variables in model units, and the JSON
// array of docs/interfaces.md ("front": [{"design": [EIy, EIz, GJ, mass], "objectives": [...]}],
// the objectives in the order of "front_objectives").
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::cli {

// The names of the objective's pareto objectives, in order.
nlohmann::json frontObjectiveNames(const study::ObjectiveSpec& objective);

nlohmann::json frontJson(const std::vector<study::FrontPoint>& front);

// The table of `front` on `out`, headed by the objectives' names.
void printFront(std::FILE* out, const study::ObjectiveSpec& objective,
                const std::vector<study::FrontPoint>& front);

}  // namespace rotorstudio::cli

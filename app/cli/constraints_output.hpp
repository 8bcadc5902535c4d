#pragma once
// A design's constraints as the CLI shows them (optimize, report --run): one line per constraint
// (value, bounds and margin in the value's unit, what decides it), and the JSON array of
// docs/interfaces.md ("constraints": [{"name", "unit", "value", "lower", "upper", "margin",
// "violation", "detail"}], an absent bound null).
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotorstudio/study/design_constraints.hpp"

namespace rotorstudio::cli {

nlohmann::json constraintsJson(const std::vector<study::ConstraintValue>& values);

// "constraints: feasible" or "... infeasible", then a line per value; nothing when none.
void printConstraints(std::FILE* out, const std::vector<study::ConstraintValue>& values);

}  // namespace rotorstudio::cli

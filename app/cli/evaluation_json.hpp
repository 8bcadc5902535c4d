#pragma once
// The JSON documents of the CLI that several commands print (docs/interfaces.md): one evaluation as
// `evaluate` prints it, and a load vector keyed by load name.
#include <nlohmann/json.hpp>

#include <optional>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::cli {

nlohmann::json loadsJson(const loads::LoadVector& v);
// The `evaluate` document of an evaluation; `minmax` is its min-max objective against the
// baseline evaluated with the same model, absent for an evaluation that failed: the document
// then has no "objectives" (a failed design has none).
nlohmann::json toJson(const aeroelastic::Evaluation& e, std::optional<double> minmax);

}  // namespace rotorstudio::cli

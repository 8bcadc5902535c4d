#pragma once
// Reading and writing study files (`"format": "rotorstudio.study/1"`, docs/interfaces.md):
//   { "format", "name", "rotor": { rotor file object } | "path/relative/to/the/study.rotor.json",
//     "model": { "inflow", "aerodynamics" }   (optional overrides of the rotor's analysis),
//     "variables": [ { "name": "EIy" | "EIz" | "GJ" | "mass", "active", "lower", "upper" } ],
//     "objective": { "kind": "euclidean" | "minmax" | "weighted",
//                    "weights": [W1, W2] (euclidean) or [6 values] (weighted),
//                    "utopia": [6 values] (euclidean) },
//     "ga": { "population", "generations", "crossover_rate", "mutation_rate",
//             "operators": ["averaging", "heuristic", "mutation"], "tournament", "elitism",
//             "stall_generations", "seed", "threads" } }
// Variables not listed keep the paper's bounds about the rotor's baseline (study_spec.hpp);
// missing GA keys take the defaults of GaSettings. Every problem is an InputError naming the
// file and the key.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::study {

inline constexpr const char* kStudyFormat = "rotorstudio.study/1";

// Where a rotor given by path comes from: the rotor file's text and the name errors should
// carry. Throws InputError when the path cannot be resolved.
struct RotorText {
  std::string text;
  std::string source;
};
using RotorResolver = std::function<RotorText(const std::string& path)>;

StudySpec parseStudy(std::string_view text, const std::string& source,
                     const RotorResolver& resolve);
// A study file on disk; a rotor path is relative to the study file's folder.
StudySpec readStudyFile(const std::filesystem::path& path);
// One of the shipped studies, resources/studies/case{1,2,3}.study.json, read through `find`
// (resources::find, passed in so the engine does not depend on the resources library).
// Throws InputError for an unknown case.
StudySpec presetStudy(int case_number,
                      const std::function<std::optional<std::string_view>(std::string_view)>& find);
// A shipped study by its name, resources/studies/NAME.study.json (case1, case2, case3,
// case2_constrained), read through `find`. Throws InputError (key --preset) for a name not
// shipped.
StudySpec presetStudy(std::string_view name,
                      const std::function<std::optional<std::string_view>(std::string_view)>& find);

// The study as a study file with the rotor inline (and the model settings in it): parsing it
// gives the same study, so writeStudy(parseStudy(writeStudy(s))) == writeStudy(s).
std::string writeStudy(const StudySpec& study);

}  // namespace rotorstudio::study

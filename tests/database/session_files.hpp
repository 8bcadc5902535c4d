#pragma once
// What the session tests start from: a path in a folder of the system's temporary directory with
// no file (nor -wal, -shm) left at it, and a small study of the shipped preset rotor.
#include <filesystem>
#include <string>

#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::test {

inline std::filesystem::path freshSessionPath(const std::string& folder, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(p.string() + suffix);
  return p;
}

// The preset rotor within the paper's bounds, population 3, one generation.
inline study::StudySpec presetStudy(const std::string& name) {
  study::StudySpec s;
  s.name = name;
  s.rotor = model::readRotorFile(std::string(ROTORSTUDIO_SOURCE_DIR) +
                                 "/resources/rotors/bo105-like.rotor.json");
  s.variables = study::paperBounds(s.baseline());
  s.ga.population = 3;
  s.ga.generations = 1;
  return s;
}

}  // namespace rotorstudio::test

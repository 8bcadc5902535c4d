#pragma once
// The rotor-selecting options shared by the analysis commands: --rotor FILE (default: the
// shipped BO-105-like preset) and --design EIy,EIz,GJ,mass (default: the rotor's own design).
#include <CLI/CLI.hpp>

#include <initializer_list>
#include <string>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::cli {

struct RotorOptions {
  std::string rotor_file;  // empty: the shipped preset
  std::string design;      // empty: the rotor's baseline design

  void addTo(CLI::App& command);
  // The rotor with the design applied; throws InputError naming the file or the flag.
  model::RotorSpec load() const;
  // The rotor file's own (baseline) design, ignoring --design.
  model::RotorSpec loadBaseline() const;
};

// Applies a --flag value that must be one of `names` to `target` (nothing when empty); throws
// InputError(flag, "", "unknown value ...") for another.
template <typename Enum>
void choose(const std::string& flag, const std::string& value,
            std::initializer_list<const char*> names, Enum& target) {
  if (value.empty())
    return;
  int i = 0;
  for (const char* n : names) {
    if (value == n) {
      target = static_cast<Enum>(i);
      return;
    }
    ++i;
  }
  throw InputError(flag, "", "unknown value \"" + value + "\"");
}

}  // namespace rotorstudio::cli

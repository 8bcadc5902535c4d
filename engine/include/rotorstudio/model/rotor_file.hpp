#pragma once
// Reading and writing rotor files (`"format": "rotorstudio.rotor/1"`, docs/interfaces.md).
// Every problem is reported as InputError(file, key, problem): missing key, wrong type, NaN,
// non-positive stiffness or mass, stations not increasing from 0 to 1, unknown enum value,
// unknown format. Optional keys take the defaults of the structs in rotor_spec.hpp.
#include <filesystem>
#include <string>
#include <string_view>

#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::model {

inline constexpr const char* kRotorFormat = "rotorstudio.rotor/1";

// Parses rotor JSON `text`; `source` names it in error messages (a path, or a preset name).
RotorSpec parseRotor(std::string_view text, const std::string& source);

// Reads and parses a rotor file; a missing or unreadable file is an InputError too.
RotorSpec readRotorFile(const std::filesystem::path& path);

// The rotor as rotor-file JSON (angles in degrees); parseRotor(writeRotor(r)) == r.
std::string writeRotor(const RotorSpec& rotor);

// Checks the invariants parseRotor enforces on a rotor built in code (for example after an edit
// in the GUI); throws InputError naming `source` and the key.
void validateRotor(const RotorSpec& rotor, const std::string& source);

}  // namespace rotorstudio::model

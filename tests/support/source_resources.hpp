#pragma once
// The shipped resources (rotor and study presets) read from the source tree, for tests that do
// not link the compiled-in resources: study::presetStudy's `find`. Not thread-safe: call it from
// the test's own thread.
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "support/test_rotors.hpp"

namespace rotorstudio::test {

inline std::optional<std::string_view> findSourceResource(std::string_view name) {
  static std::map<std::string, std::string, std::less<>> texts;
  const auto found = texts.find(name);
  if (found != texts.end())
    return std::string_view(found->second);
  std::ifstream in(sourcePath("resources/" + std::string(name)));
  if (!in)
    return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return std::string_view(texts.emplace(std::string(name), text.str()).first->second);
}

}  // namespace rotorstudio::test

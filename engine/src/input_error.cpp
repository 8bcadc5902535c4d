#include "rotorstudio/input_error.hpp"

#include "rotorstudio/printable_text.hpp"

namespace rotorstudio {

std::string InputError::compose(const std::string& source, const std::string& key,
                                const std::string& problem) {
  std::string out = source.empty() ? std::string("input") : source;
  if (!key.empty())
    out += ": " + key;
  return printableText(out + ": " + problem);
}

}  // namespace rotorstudio

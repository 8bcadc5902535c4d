#pragma once
// InputError: bad input from a user (a file, a key in it, a flag). Its message names the source
// (file or flag), the key and the problem, in one line: "FILE: KEY: PROBLEM", printable
// (printable_text.hpp: a quoted control or non-UTF-8 byte is escaped as \xHH).
#include <stdexcept>
#include <string>

namespace rotorstudio {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string key, std::string problem)
      : std::runtime_error(compose(source, key, problem)),
        source_(std::move(source)),
        key_(std::move(key)),
        problem_(std::move(problem)) {}

  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string compose(const std::string& source, const std::string& key,
                             const std::string& problem);
  std::string source_, key_, problem_;
};

}  // namespace rotorstudio

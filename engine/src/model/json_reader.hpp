#pragma once
// JsonReader: typed, validated access to one JSON object of an input file. Every failure throws
// InputError(source, "path.to.key", problem), so messages always name the file and the key.
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <span>
#include <string>
#include <utility>

namespace rotorstudio::model {

enum class Bound { Any, Positive, NonNegative };

// The name of `names` nearest to `value` (fewest single-character edits; the first on a tie),
// null when `names` is empty.
const char* nearestName(const std::string& value, std::span<const char* const> names);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string source, std::string path);

  bool has(const std::string& key) const { return object_.contains(key); }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  double number(const std::string& key, Bound bound = Bound::Any) const;
  double number(const std::string& key, Bound bound, double fallback) const;
  // A required positive number at most `max` (the largest any rotor has; beyond it the model
  // is asked what no blade is).
  double positiveUpTo(const std::string& key, double max) const;
  // A number in [lo, hi) (or [lo, hi] when `closed`).
  double numberIn(const std::string& key, double lo, double hi, bool closed, double fallback) const;
  int integer(const std::string& key, int lo, int hi) const;
  int integer(const std::string& key, int lo, int hi, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  // A string that must be one of `names`; returns the index of the match.
  int choice(const std::string& key, std::initializer_list<const char*> names) const;
  int choice(const std::string& key, std::initializer_list<const char*> names, int fallback) const;
  // Refuses (InputError) a key of the object that is not in `known`, naming the nearest known
  // key; keys starting with "x-" and an "extensions" object (a user's notes) are let through.
  void refuseUnknownKeys(std::initializer_list<const char*> known) const;
  JsonReader object(const std::string& key) const;
  const nlohmann::json& array(const std::string& key) const;
  // The reader of element i of an array value `key`.
  JsonReader element(const std::string& key, std::size_t i) const;

  const std::string& source() const { return source_; }

 private:
  std::string keyPath(const std::string& key) const;
  const nlohmann::json& required(const std::string& key) const;
  double checkNumber(const std::string& key, const nlohmann::json& v, Bound bound) const;

  const nlohmann::json& object_;
  std::string source_;
  std::string path_;
};

}  // namespace rotorstudio::model

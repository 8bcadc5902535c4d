#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "rotorstudio/input_error.hpp"

namespace rotorstudio::model {

namespace {
std::string typeName(const nlohmann::json& v) {
  return v.type_name();
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The number of single-character insertions, deletions and substitutions from a to b.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

const char* nearestName(const std::string& value, std::span<const char* const> names) {
  const char* nearest = nullptr;
  std::size_t best = 0;
  for (const char* name : names) {
    const std::size_t d = editDistance(value, name);
    if (!nearest || d < best) {
      nearest = name;
      best = d;
    }
  }
  return nearest;
}

JsonReader::JsonReader(const nlohmann::json& object, std::string source, std::string path)
    : object_(object), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw InputError(source_, path_.empty() ? "(top level)" : path_,
                     "expected an object, got " + typeName(object_));
  }
}

std::string JsonReader::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& problem) const {
  throw InputError(source_, keyPath(key), problem);
}

const nlohmann::json& JsonReader::required(const std::string& key) const {
  const auto it = object_.find(key);
  if (it == object_.end())
    fail(key, "missing key");
  return *it;
}

double JsonReader::checkNumber(const std::string& key, const nlohmann::json& v, Bound bound) const {
  if (!v.is_number())
    fail(key, "expected a number, got " + typeName(v));
  const double value = v.get<double>();
  if (!std::isfinite(value))
    fail(key, "must be a finite number");
  if (bound == Bound::Positive && !(value > 0.0)) {
    fail(key, "must be positive (got " + formatNumber(value) + ")");
  }
  if (bound == Bound::NonNegative && value < 0.0) {
    fail(key, "must not be negative (got " + formatNumber(value) + ")");
  }
  return value;
}

double JsonReader::number(const std::string& key, Bound bound) const {
  return checkNumber(key, required(key), bound);
}

double JsonReader::number(const std::string& key, Bound bound, double fallback) const {
  return has(key) ? checkNumber(key, object_.at(key), bound) : fallback;
}

double JsonReader::positiveUpTo(const std::string& key, double max) const {
  const double v = number(key, Bound::Positive);
  if (v > max) {
    fail(key, "must be at most " + formatNumber(max) + " (got " + formatNumber(v) +
                  "): beyond any rotor's range");
  }
  return v;
}

double JsonReader::numberIn(const std::string& key, double lo, double hi, bool closed,
                            double fallback) const {
  const double v = number(key, Bound::Any, fallback);
  if (v < lo || v > hi || (!closed && v == hi)) {
    fail(key, "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + (closed ? "]" : ")") +
                  " (got " + formatNumber(v) + ")");
  }
  return v;
}

int JsonReader::integer(const std::string& key, int lo, int hi) const {
  const auto& v = required(key);
  if (!v.is_number_integer())
    fail(key, "expected an integer, got " + typeName(v));
  const auto value = v.get<long long>();
  if (value < lo || value > hi) {
    fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "] (got " + std::to_string(value) + ")");
  }
  return static_cast<int>(value);
}

int JsonReader::integer(const std::string& key, int lo, int hi, int fallback) const {
  return has(key) ? integer(key, lo, hi) : fallback;
}

bool JsonReader::boolean(const std::string& key, bool fallback) const {
  if (!has(key))
    return fallback;
  const auto& v = object_.at(key);
  if (!v.is_boolean())
    fail(key, "expected true or false, got " + typeName(v));
  return v.get<bool>();
}

std::string JsonReader::text(const std::string& key) const {
  const auto& v = required(key);
  if (!v.is_string())
    fail(key, "expected a string, got " + typeName(v));
  return v.get<std::string>();
}

int JsonReader::choice(const std::string& key, std::initializer_list<const char*> names) const {
  const std::string value = text(key);
  int index = 0;
  std::string allowed;
  for (const char* name : names) {
    if (value == name)
      return index;
    allowed += (index ? ", " : "") + std::string("\"") + name + "\"";
    ++index;
  }
  fail(key, "unknown value \"" + value + "\" (expected one of " + allowed + ")");
}

int JsonReader::choice(const std::string& key, std::initializer_list<const char*> names,
                       int fallback) const {
  return has(key) ? choice(key, names) : fallback;
}

void JsonReader::refuseUnknownKeys(std::initializer_list<const char*> known) const {
  for (const auto& [key, value] : object_.items()) {
    if (key.starts_with("x-"))
      continue;
    if (key == "extensions") {
      if (!value.is_object())
        fail(key, "expected an object (of notes), got " + typeName(value));
      continue;
    }
    const bool listed =
        std::any_of(known.begin(), known.end(), [&key](const char* name) { return key == name; });
    const char* nearest =
        listed ? nullptr
               : nearestName(key, std::span<const char* const>(known.begin(), known.size()));
    if (nearest)
      fail(key, std::string("unknown key; did you mean '") + nearest +
                    "'? (notes go in keys starting with \"x-\" or in an \"extensions\" object)");
  }
}

JsonReader JsonReader::object(const std::string& key) const {
  const auto& v = required(key);
  if (!v.is_object())
    fail(key, "expected an object, got " + typeName(v));
  return JsonReader(v, source_, keyPath(key));
}

const nlohmann::json& JsonReader::array(const std::string& key) const {
  const auto& v = required(key);
  if (!v.is_array())
    fail(key, "expected an array, got " + typeName(v));
  return v;
}

JsonReader JsonReader::element(const std::string& key, std::size_t i) const {
  return JsonReader(array(key).at(i), source_, keyPath(key) + "[" + std::to_string(i) + "]");
}

}  // namespace rotorstudio::model

#include "rotorstudio/study/evaluation_cache.hpp"

#include <bit>
#include <cstdio>

#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/version.hpp"

namespace rotorstudio::study {

std::string modelKey(const model::RotorSpec& rotor) {
  const std::string text = model::writeRotor(rotor) + "\n" + kVersion;
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;  // FNV prime
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

EvaluationCache::Key EvaluationCache::key(const std::string& model_key,
                                          const model::DesignVector& x) {
  const auto a = x.asArray();
  return {model_key,
          {std::bit_cast<std::uint64_t>(a[0]), std::bit_cast<std::uint64_t>(a[1]),
           std::bit_cast<std::uint64_t>(a[2]), std::bit_cast<std::uint64_t>(a[3])}};
}

std::optional<DesignResult> EvaluationCache::find(const std::string& model_key,
                                                  const model::DesignVector& x) const {
  const std::lock_guard lock(mutex_);
  const auto it = entries_.find(key(model_key, x));
  if (it == entries_.end())
    return std::nullopt;
  ++hits_;
  return it->second;
}

bool EvaluationCache::contains(const std::string& model_key, const model::DesignVector& x) const {
  const std::lock_guard lock(mutex_);
  return entries_.contains(key(model_key, x));
}

void EvaluationCache::insert(const std::string& model_key, const DesignResult& result) {
  const std::lock_guard lock(mutex_);
  entries_.emplace(key(model_key, result.design), result);
}

std::size_t EvaluationCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

std::size_t EvaluationCache::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace rotorstudio::study

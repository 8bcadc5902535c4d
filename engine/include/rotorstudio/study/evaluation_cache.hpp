#pragma once
// EvaluationCache: results of evaluated designs keyed on the exact design (its four doubles, bit
// for bit) and the model they were computed with (modelKey), so that an optimizer evaluates an
// identical design once (docs/model.md section 9) and a resumed run can replay stored evaluations.
// Thread-safe: any number of threads may look up and insert concurrently.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/study/design_result.hpp"

namespace rotorstudio::study {

// A 16-hex-digit key of every setting that changes an evaluation: the rotor file text of the
// baseline rotor (blade, flight condition, analysis settings, inflow and aerodynamic models; a
// design is applied on top of it) and the engine version. FNV-1a, 64 bits.
std::string modelKey(const model::RotorSpec& rotor);

class EvaluationCache {
 public:
  std::optional<DesignResult> find(const std::string& model_key,
                                   const model::DesignVector& x) const;
  // Whether a result is stored for the design (not counted as a hit).
  bool contains(const std::string& model_key, const model::DesignVector& x) const;
  // Keeps the first result stored for a key.
  void insert(const std::string& model_key, const DesignResult& result);

  std::size_t size() const;
  std::size_t hits() const;  // successful finds so far

 private:
  using Key = std::pair<std::string, std::array<std::uint64_t, 4>>;
  static Key key(const std::string& model_key, const model::DesignVector& x);

  mutable std::mutex mutex_;
  std::map<Key, DesignResult> entries_;
  mutable std::size_t hits_ = 0;
};

}  // namespace rotorstudio::study

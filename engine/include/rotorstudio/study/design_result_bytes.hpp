#pragma once
// The bytes of designs and design results as one process sends them to another (an MPI worker's
// answer, distributed/): every double bit for bit, so a result read back equals the one written
// and a distributed run is bit-identical to one in a single process. Native byte order: the
// processes of a job run the same binary on machines of one architecture.
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/study/design_result.hpp"

namespace rotorstudio::study {

// A trivially copyable value appended as its bytes, and read back from the front of `in` (which
// moves past it; std::runtime_error if `in` is too short).
template <typename T>
void appendValue(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
T readValue(std::string_view& in) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (in.size() < sizeof(T))
    throw std::runtime_error("a message ends early");
  T value;
  std::memcpy(&value, in.data(), sizeof(T));
  in.remove_prefix(sizeof(T));
  return value;
}

// Appends `x` (four doubles) or `r` to `out`.
void appendBytes(std::string& out, const model::DesignVector& x);
void appendBytes(std::string& out, const DesignResult& r);

// Reads what appendBytes wrote from the front of `in`, which moves past it. Throws
// std::runtime_error if `in` is too short.
model::DesignVector readDesignVector(std::string_view& in);
DesignResult readDesignResult(std::string_view& in);

}  // namespace rotorstudio::study

#include "rotorstudio/study/design_result_bytes.hpp"

#include <cstdint>

namespace rotorstudio::study {

namespace {

template <typename Array>
void appendValues(std::string& out, const Array& values) {
  for (const double v : values)
    appendValue(out, v);
}

template <typename Array>
void readValues(std::string_view& in, Array& values) {
  for (double& v : values)
    v = readValue<double>(in);
}

}  // namespace

void appendBytes(std::string& out, const model::DesignVector& x) {
  appendValues(out, x.asArray());
}

model::DesignVector readDesignVector(std::string_view& in) {
  std::array<double, 4> a{};
  readValues(in, a);
  return model::DesignVector::fromArray(a);
}

void appendBytes(std::string& out, const DesignResult& r) {
  appendBytes(out, r.design);
  appendValue<std::uint8_t>(out, r.converged ? 1 : 0);
  appendValue<std::uint64_t>(out, r.failure.size());
  out += r.failure;
  appendValues(out, r.normalized);
  appendValues(out, r.steady);
  appendValues(out, trimValues(r.trim));
  appendValue<std::int32_t>(out, r.trim_iterations);
  appendValue<std::int32_t>(out, r.response_solves);
  appendValue(out, r.wall_ms);
}

DesignResult readDesignResult(std::string_view& in) {
  DesignResult r;
  r.design = readDesignVector(in);
  r.converged = readValue<std::uint8_t>(in) != 0;
  const auto length = readValue<std::uint64_t>(in);
  if (in.size() < length)
    throw std::runtime_error("a design result's bytes end early");
  r.failure.assign(in.substr(0, length));
  in.remove_prefix(length);
  readValues(in, r.normalized);
  readValues(in, r.steady);
  std::array<double, kTrimValues> trim{};
  readValues(in, trim);
  r.trim = trimFromValues(trim);
  r.trim_iterations = readValue<std::int32_t>(in);
  r.response_solves = readValue<std::int32_t>(in);
  r.wall_ms = readValue<double>(in);
  return r;
}

}  // namespace rotorstudio::study

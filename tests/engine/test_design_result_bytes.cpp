// The bytes a worker process sends a result back in (design_result_bytes.hpp): every field read
// back bit for bit, non-finite values and a failure text with any byte included; a message cut
// short is refused, not read past its end.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "rotorstudio/study/design_result_bytes.hpp"

using namespace rotorstudio;

namespace {

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

study::DesignResult sampleResult() {
  study::DesignResult r;
  r.design = {0.0115, 0.0268, 0.00615, 1.0000000000000002};
  r.converged = false;
  r.failure = std::string("trim did not converge\n\xff\x00 at theta0 18.2 deg", 41);
  r.normalized = {0.1,
                  -0.0,
                  std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::quiet_NaN(),
                  5e-324,
                  1.0 / 3.0};
  r.steady = {1, 2, 3, 4, 5, 6};
  r.trim.controls = {0.25, -0.01, -0.08, 0.09, 0.02};
  r.trim.tail_thrust = 0.0123;
  r.trim.ct = 0.0071;
  r.trim.beta0 = 0.04;
  r.trim.beta1c = 0.001;
  r.trim.beta1s = -0.002;
  r.trim.residual = {1e-9, -2e-9, 3e-9, -4e-9, 5e-9, -6e-9};
  r.trim_iterations = 7;
  r.response_solves = 19;
  r.wall_ms = 480.25;
  return r;
}

}  // namespace

TEST(DesignResultBytes, AResultReadBackEqualsTheOneWrittenBitForBit) {
  const study::DesignResult r = sampleResult();
  std::string bytes;
  study::appendBytes(bytes, r);
  study::appendBytes(bytes, model::DesignVector{1, 2, 3, 4});
  std::string_view in = bytes;
  const study::DesignResult back = study::readDesignResult(in);
  EXPECT_EQ(study::readDesignVector(in), (model::DesignVector{1, 2, 3, 4}));
  EXPECT_TRUE(in.empty());
  EXPECT_EQ(back.design, r.design);
  EXPECT_EQ(back.converged, r.converged);
  EXPECT_EQ(back.failure, r.failure);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(bits(back.normalized[i]), bits(r.normalized[i])) << i;
    EXPECT_EQ(bits(back.steady[i]), bits(r.steady[i])) << i;
  }
  const auto a = study::trimValues(back.trim), b = study::trimValues(r.trim);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(bits(a[i]), bits(b[i])) << i;
  EXPECT_EQ(back.trim_iterations, 7);
  EXPECT_EQ(back.response_solves, 19);
  EXPECT_EQ(bits(back.wall_ms), bits(r.wall_ms));
}

TEST(DesignResultBytes, AMessageCutShortIsRefused) {
  std::string bytes;
  study::appendBytes(bytes, sampleResult());
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() - 1}) {
    std::string_view in(bytes.data(), cut);
    EXPECT_THROW(study::readDesignResult(in), std::runtime_error) << cut;
  }
}

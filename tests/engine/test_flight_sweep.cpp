// The flight-sweep range (study/flight_sweep.hpp): NAME=FROM:TO:STEP, both ends included, values
// as a person writes them, and the root segment of the stations following mu.
#include <gtest/gtest.h>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/study/flight_sweep.hpp"

using namespace rotorstudio;

TEST(FlightSweep, TheRangeIncludesBothEndsWithValuesAsWritten) {
  const auto range = study::parseSweepRange("advance_ratio=0.05:0.4:0.05", "--param");
  EXPECT_EQ(range.parameter, study::SweepParameter::AdvanceRatio);
  ASSERT_EQ(range.values.size(), 8u);
  EXPECT_EQ(range.values[2], 0.15);  // not 0.15000000000000002
  EXPECT_EQ(range.values.back(), 0.4);
  EXPECT_EQ(study::parseSweepRange("ct_over_sigma=0.07:0.07:0.01", "f").values.size(), 1u);
}

TEST(FlightSweep, BadRangesNameTheParameter) {
  try {
    (void)study::parseSweepRange("ct_over_sigma=0.05:0.25:0.05", "--param");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--param");
    EXPECT_EQ(e.key(), "ct_over_sigma");
  }
  EXPECT_THROW((void)study::parseSweepRange("mu=0.1:0.2:0.1", "f"), InputError);
  EXPECT_THROW((void)study::parseSweepRange("advance_ratio=0.1:0.2", "f"), InputError);
  EXPECT_THROW((void)study::parseSweepRange("advance_ratio=0:0.6:0.001", "f"), InputError);
}

TEST(FlightSweep, TheRootSegmentFollowsTheAdvanceRatio) {
  model::RotorSpec rotor;
  rotor.analysis.aero_root_segment_end = 0.3;
  const auto fast = study::atSweepValue(rotor, study::SweepParameter::AdvanceRatio, 0.35);
  EXPECT_EQ(fast.flight.advance_ratio, 0.35);
  EXPECT_EQ(fast.analysis.aero_root_segment_end, 0.35);
  const auto heavy = study::atSweepValue(rotor, study::SweepParameter::CtOverSigma, 0.09);
  EXPECT_EQ(heavy.flight.ct_over_sigma, 0.09);
  EXPECT_EQ(heavy.analysis.aero_root_segment_end, 0.3);
}

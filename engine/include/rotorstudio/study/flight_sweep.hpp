#pragma once
// A flight-condition sweep: one rotor and design evaluated over a range of advance ratio or
// thrust (CT/sigma), the plot engineers draw first for vibration (4/rev hub loads against speed).
// Each point is warm-started from the last converged point before it (its trim, response and,
// with the free wake, wake geometry); a warm-started point that does not converge is evaluated
// again from rest, so that the warm start can only save time, never lose a point. A point that
// fails either way is kept as a failed point with its reason, and the sweep goes on.
#include <cstddef>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::study {

enum class SweepParameter { AdvanceRatio, CtOverSigma };
inline constexpr const char* kSweepParameterNames[] = {"advance_ratio", "ct_over_sigma"};

struct SweepRange {
  SweepParameter parameter = SweepParameter::AdvanceRatio;
  std::vector<double> values;  // from, from + step, ... up to `to` (inclusive within 1e-9 step)
};

// "advance_ratio=0.05:0.4:0.05" (NAME=FROM:TO:STEP). Throws InputError(source, NAME or "",
// problem) for an unknown name, a missing or non-finite number, step <= 0, to < from, more than
// kMaxSweepPoints points, or a value outside the rotor file's range of that field (advance_ratio
// in [0, 0.6], ct_over_sigma in (0, 0.2]).
inline constexpr std::size_t kMaxSweepPoints = 200;
SweepRange parseSweepRange(const std::string& text, const std::string& source);

// The rotor flying at `value` of `parameter`. With the advance ratio, the root segment of the
// airload stations ends at mu (the shipped rotor file's advice: the reverse-flow circle's edge).
model::RotorSpec atSweepValue(model::RotorSpec rotor, SweepParameter parameter, double value);

struct SweepPoint {
  double value = 0.0;
  bool warm_started = false;  // converged from the previous point's state (else from rest)
  aeroelastic::Evaluation evaluation;
};

// Called after each point (index from 0 of count).
using SweepObserver =
    std::function<void(const SweepPoint& point, std::size_t index, std::size_t count)>;

// Evaluates every value of `range` in order (options.warm_start is replaced per point). A stop
// request ends the sweep after the current point: the points done are returned.
std::vector<SweepPoint> runFlightSweep(const model::RotorSpec& rotor, const SweepRange& range,
                                       aeroelastic::EvaluationOptions options,
                                       const SweepObserver& observe = {},
                                       std::stop_token stop = {});

}  // namespace rotorstudio::study

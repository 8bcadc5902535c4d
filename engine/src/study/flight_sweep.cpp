#include "rotorstudio/study/flight_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "rotorstudio/aeroelastic/evaluation_budget.hpp"
#include "rotorstudio/aeroelastic/warm_started_evaluation.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/number_list.hpp"

namespace rotorstudio::study {

namespace {

// from + k step, to 12 significant digits (0.15, not 0.15000000000000002).
double rangeValue(double from, double step, std::size_t k) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", from + static_cast<double>(k) * step);
  return std::strtod(text, nullptr);
}

void checkValue(SweepParameter parameter, double value, const std::string& source,
                const std::string& name) {
  const bool ok = parameter == SweepParameter::AdvanceRatio ? value >= 0.0 && value <= 0.6
                                                            : value > 0.0 && value <= 0.2;
  if (!ok) {
    throw InputError(source, name,
                     parameter == SweepParameter::AdvanceRatio
                         ? "every value must lie in [0, 0.6]"
                         : "every value must lie in (0, 0.2]");
  }
}

// The point's evaluation, warm-started from the previous point's solution if there is one; an
// engine exception is a failed point with its reason (a cancellation is passed on).
SweepPoint evaluatePoint(const model::RotorSpec& rotor, double value,
                         const aeroelastic::EvaluationOptions& options,
                         std::shared_ptr<const aeroelastic::EvaluationWarmStart> previous) {
  SweepPoint point;
  point.value = value;
  try {
    aeroelastic::WarmStartedEvaluation e =
        aeroelastic::evaluateWarmStarted(rotor, options, std::move(previous));
    point.warm_started = e.warm_started && e.evaluation.converged;
    point.evaluation = std::move(e.evaluation);
  } catch (const aeroelastic::EvaluationCancelled&) {
    throw;
  } catch (const std::exception& e) {
    point.evaluation.failure = e.what();
  }
  return point;
}

}  // namespace

SweepRange parseSweepRange(const std::string& text, const std::string& source) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(source, "", "expected NAME=FROM:TO:STEP, e.g. advance_ratio=0.05:0.4:0.05");
  const std::string name = text.substr(0, eq);
  SweepRange range;
  const auto* found = std::find_if(std::begin(kSweepParameterNames), std::end(kSweepParameterNames),
                                   [&](const char* n) { return name == n; });
  if (found == std::end(kSweepParameterNames))
    throw InputError(source, name, "unknown parameter (advance_ratio or ct_over_sigma)");
  range.parameter = static_cast<SweepParameter>(found - std::begin(kSweepParameterNames));
  std::string numbers = text.substr(eq + 1);
  std::replace(numbers.begin(), numbers.end(), ':', ',');
  const std::vector<double> v =
      model::parseNumberList(numbers, source, {name + " from", name + " to", name + " step"});
  const double from = v[0], to = v[1], step = v[2];
  if (!(step > 0.0))
    throw InputError(source, name, "the step must be positive");
  if (to < from)
    throw InputError(source, name, "TO must not be below FROM");
  const double intervals = std::floor((to - from) / step + 1e-9);
  if (intervals + 1.0 > static_cast<double>(kMaxSweepPoints)) {
    throw InputError(source, name,
                     "more than " + std::to_string(kMaxSweepPoints) + " points: use a larger step");
  }
  for (std::size_t k = 0; k <= static_cast<std::size_t>(intervals); ++k) {
    range.values.push_back(rangeValue(from, step, k));
    checkValue(range.parameter, range.values.back(), source, name);
  }
  return range;
}

model::RotorSpec atSweepValue(model::RotorSpec rotor, SweepParameter parameter, double value) {
  if (parameter == SweepParameter::AdvanceRatio) {
    rotor.flight.advance_ratio = value;
    if (value > 0.0)
      rotor.analysis.aero_root_segment_end = value;
  } else {
    rotor.flight.ct_over_sigma = value;
  }
  return rotor;
}

std::vector<SweepPoint> runFlightSweep(const model::RotorSpec& rotor, const SweepRange& range,
                                       aeroelastic::EvaluationOptions options,
                                       const SweepObserver& observe, std::stop_token stop) {
  std::vector<SweepPoint> points;
  std::shared_ptr<const aeroelastic::EvaluationWarmStart> previous;
  for (std::size_t k = 0; k < range.values.size() && !stop.stop_requested(); ++k) {
    SweepPoint point = evaluatePoint(atSweepValue(rotor, range.parameter, range.values[k]),
                                     range.values[k], options, previous);
    if (point.evaluation.converged)
      previous = point.evaluation.warm_start;
    points.push_back(std::move(point));
    if (observe)
      observe(points.back(), k, range.values.size());
  }
  return points;
}

}  // namespace rotorstudio::study

#include "rotorstudio/aero/unsteady_section.hpp"

#include <algorithm>
#include <numbers>

#include "rotorstudio/aero/compressibility.hpp"
#include "rotorstudio/aero/quasi_steady.hpp"

namespace rotorstudio::aero {

double semiChordsTravelled(double speed, double dpsi, double chord) {
  return 2.0 * speed * dpsi / chord;
}

bool bypassesMemory(const SectionFlow& flow, const FlowAngles& angles) {
  return angles.reversed || flow.u_t <= 0.0;
}

MemoryStep advanceSectionMemory(const IndicialModel& model, const SectionScaling& scaling,
                                const SectionFlow& flow, const FlowAngles& angles,
                                double pitch_rate, double dpsi, IndicialState& state,
                                SeparationLag separation) {
  IndicialInput input;
  input.mach = localMach(scaling.tip_mach, angles.speed);
  input.pitch_rate = angles.speed > 0.0 ? pitch_rate * scaling.chord / (2.0 * angles.speed) : 0.0;
  if (bypassesMemory(flow, angles)) {
    constexpr double kHalfPi = 0.5 * std::numbers::pi;
    input.alpha = std::clamp(angles.alpha, -kHalfPi, kHalfPi);
    state = model.steadyState(input);
    MemoryStep reset;
    reset.reset = true;
    return reset;
  }
  input.alpha = angles.alpha;
  const double ds = semiChordsTravelled(angles.speed, dpsi, scaling.chord);
  return separation == SeparationLag::kAdvance ? model.advanceState(state, input, ds)
                                               : model.advanceLinear(state, input, ds);
}

SectionLoads unsteadySectionLoads(const IndicialModel& model, const SectionScaling& scaling,
                                  const SectionFlow& flow, double pitch_rate, double dpsi,
                                  IndicialState& state, MemoryStep* step) {
  const FlowAngles angles = flowAngles(flow);
  const MemoryStep m = advanceSectionMemory(model, scaling, flow, angles, pitch_rate, dpsi, state);
  if (step)
    *step = m;
  // Where u_t <= 0 but the wind meets the leading edge first, the reset state is the steady one
  // of the input: its coefficients meet the reverse-flow ones continuously at 90 deg.
  const SectionCoefficients c =
      angles.reversed ? quasiSteadyCoefficients(angles, state.input.mach, model.airfoil())
                      : model.coefficients(state).section;
  return resolveSectionLoads(flow, angles, c, scaling);
}

}  // namespace rotorstudio::aero

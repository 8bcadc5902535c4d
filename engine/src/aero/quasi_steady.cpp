#include "rotorstudio/aero/quasi_steady.hpp"

#include <cmath>
#include <numbers>

#include "rotorstudio/aero/compressibility.hpp"

namespace rotorstudio::aero {

double smoothFade(double a, double start, double end) {
  a = std::abs(a);
  if (a <= start)
    return 1.0;
  if (a >= end)
    return 0.0;
  const double t = (a - start) / (end - start);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

double attachedFlowFade(double airfoil_alpha) {
  return smoothFade(airfoil_alpha, std::numbers::pi / 3.0, std::numbers::pi / 2.0);
}

SectionCoefficients quasiSteadyCoefficients(const FlowAngles& angles, double mach,
                                            const Airfoil& airfoil) {
  const double alpha = angles.airfoil_alpha;
  SectionCoefficients c;
  const double fade = attachedFlowFade(alpha);
  c.cl = fade * airfoil.lift_slope * prandtlGlauertFactor(mach) * alpha;
  c.cd = airfoil.cd0 + airfoil.cd2 * alpha * alpha;
  c.cm = angles.reversed ? -fade * airfoil.cm0 + 0.5 * c.cl : fade * airfoil.cm0;
  return c;
}

SectionLoads quasiSteadyLoads(const SectionFlow& flow, const Airfoil& airfoil,
                              const SectionScaling& scaling) {
  const FlowAngles angles = flowAngles(flow);
  const double mach = localMach(scaling.tip_mach, angles.speed);
  return resolveSectionLoads(flow, angles, quasiSteadyCoefficients(angles, mach, airfoil), scaling);
}

}  // namespace rotorstudio::aero

#pragma once
// The sectional airloads of an evaluation as CSV, for comparison with rotor test data.
#include <iosfwd>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"

namespace rotorstudio::aeroelastic {

// Writes the header row `psi_deg,r,alpha_deg,mach,cl,cd,cm,lambda`, then one row per output
// azimuth (psi in degrees, azimuth-major) and airload station (r/R): the airfoil angle of attack
// in degrees, the local Mach number, the section coefficients (cm about the quarter chord, nose
// up) and the total inflow ratio lambda (positive down through the disk, shaft axes). Throws
// std::invalid_argument when the evaluation kept no airloads (EvaluationOptions::keep_airloads)
// or they do not match its azimuths.
void writeAirloadsCsv(std::ostream& out, const Evaluation& evaluation);

}  // namespace rotorstudio::aeroelastic

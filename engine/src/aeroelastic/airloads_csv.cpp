#include "rotorstudio/aeroelastic/airloads_csv.hpp"

#include <numbers>
#include <ostream>
#include <stdexcept>

namespace rotorstudio::aeroelastic {

void writeAirloadsCsv(std::ostream& out, const Evaluation& evaluation) {
  const SectionalAirloads& a = evaluation.airloads;
  const auto azimuths = static_cast<Eigen::Index>(evaluation.psi.size());
  const auto stations = static_cast<Eigen::Index>(a.r.size());
  if (a.empty() || a.cl.cols() != azimuths || a.cl.rows() != stations)
    throw std::invalid_argument("the evaluation kept no sectional airloads for its azimuths");
  const double deg = 180.0 / std::numbers::pi;
  const auto old_precision = out.precision(10);
  out << "psi_deg,r,alpha_deg,mach,cl,cd,cm,lambda\n";
  for (Eigen::Index k = 0; k < azimuths; ++k) {
    for (Eigen::Index j = 0; j < stations; ++j) {
      out << evaluation.psi[static_cast<std::size_t>(k)] * deg << ','
          << a.r[static_cast<std::size_t>(j)] << ',' << a.alpha(j, k) * deg << ',' << a.mach(j, k)
          << ',' << a.cl(j, k) << ',' << a.cd(j, k) << ',' << a.cm(j, k) << ',' << a.lambda(j, k)
          << '\n';
    }
  }
  out.precision(old_precision);
}

}  // namespace rotorstudio::aeroelastic

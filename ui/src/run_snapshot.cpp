#include "rotorstudio/ui/run_snapshot.hpp"

#include <numbers>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/ui/azimuth_degrees.hpp"

namespace rotorstudio::ui {

namespace {

// Evaluation and ResponseRecord hold the same series under the same names.
template <class Source>
AzimuthResponse fromSeries(const Source& s) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  AzimuthResponse r;
  r.flap = s.tip_flap;
  r.lag = s.tip_lag;
  for (const double psi : s.psi)
    r.psi_deg.push_back(azimuthDegrees(psi));
  for (const double phi : s.tip_torsion)
    r.torsion_deg.push_back(phi * kDeg);
  for (const loads::LoadVector& l : s.hub_loads) {
    r.Fz.push_back(l[loads::kFz]);
    r.Mx.push_back(l[loads::kMx]);
    r.My.push_back(l[loads::kMy]);
  }
  return r;
}

}  // namespace

AzimuthResponse azimuthResponse(const aeroelastic::Evaluation& evaluation) {
  return fromSeries(evaluation);
}

AzimuthResponse azimuthResponse(const database::ResponseRecord& record) {
  return fromSeries(record);
}

}  // namespace rotorstudio::ui

#include "rotorstudio/inflow/inflow_model.hpp"

namespace rotorstudio::inflow {

void InflowModel::lambdas(double psi, const std::vector<double>& x,
                          std::vector<double>& out) const {
  out.resize(x.size());
  for (std::size_t j = 0; j < x.size(); ++j)
    out[j] = lambda(x[j], psi);
}

}  // namespace rotorstudio::inflow

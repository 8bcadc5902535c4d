#include "rotorstudio/aeroelastic/modal_blade.hpp"

#include <cmath>

namespace rotorstudio::aeroelastic {

ModalBlade::ModalBlade(const structure::BladeModel& blade, const structure::ModalBasis& basis,
                       const std::vector<double>& stations)
    : q_static(basis.static_state) {
  const auto modes = static_cast<Eigen::Index>(basis.modes.size());
  phi.resize(blade.dofCount(), modes);
  for (Eigen::Index k = 0; k < modes; ++k)
    phi.col(k) = basis.modes[static_cast<std::size_t>(k)].shape;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(blade.dofCount());
  const auto f = blade.evaluate(q_static, zero, zero, structure::BladeKinematics{}, true);
  mass = phi.transpose() * f.mass * phi;
  mass_factor.compute(mass);
  structural_damping = Eigen::VectorXd::Zero(modes);
  for (Eigen::Index k = 0; k < modes; ++k) {
    structural_damping(k) = 2.0 * blade.rotor().analysis.structural_damping *
                            std::abs(basis.modes[static_cast<std::size_t>(k)].frequency);
  }
  damping = phi.transpose() * f.gyroscopic * phi;
  damping.diagonal() += structural_damping;
  stiffness = phi.transpose() * f.stiffness * phi;
  for (Eigen::Index i = 0; i < blade.dofCount(); ++i) {
    if (blade.dofKind(i) == structure::DofKind::Axial)
      axial.push_back(i);
  }
  const auto na = static_cast<Eigen::Index>(axial.size());
  const Eigen::MatrixXd kuu = f.stiffness(axial, axial);
  axial_compliance = -kuu.ldlt().solve(Eigen::MatrixXd::Identity(na, na));
  axial_force = blade.reducedAxialForce(q_static, phi);
  const auto count = static_cast<Eigen::Index>(stations.size());
  station_static.resize(6 * count);
  station_map.resize(6 * count, modes);
  for (Eigen::Index j = 0; j < count; ++j) {
    const auto map = blade.pointMap(stations[static_cast<std::size_t>(j)]);
    station_static.segment<6>(6 * j) = map * q_static;
    station_map.middleRows<6>(6 * j) = map * phi;
  }
}

}  // namespace rotorstudio::aeroelastic

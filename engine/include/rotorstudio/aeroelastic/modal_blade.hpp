#pragma once
// ModalBlade: the part of the blade's modal equations (blade_response_system.hpp) that is fixed
// for one design, whatever the trim state and the inflow: the modes Phi about the static state
// q_s, the constant modal matrices M = Phi^T M(q_s) Phi, C = Phi^T G(q_s) Phi + diag(2 zeta
// omega_k), K = Phi^T K(q_s) Phi, each aerodynamic station's point map, and the axial
// condensation's K_uu and reduced axial force. Built once per evaluation and shared by all its
// response systems (every trim iteration builds one).
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"

namespace rotorstudio::aeroelastic {

struct ModalBlade {
  // `stations`: the aerodynamic stations (BladeAirloads::stations()). The result refers to
  // `blade` (its reduced axial force), which must outlive it.
  ModalBlade(const structure::BladeModel& blade, const structure::ModalBasis& basis,
             const std::vector<double>& stations);

  Eigen::MatrixXd phi;       // FE DOFs x modes
  Eigen::VectorXd q_static;  // q_s
  Eigen::MatrixXd mass, damping, stiffness;
  Eigen::LDLT<Eigen::MatrixXd> mass_factor;  // of the modal mass
  Eigen::VectorXd structural_damping;        // 2 zeta omega_k per mode
  // The aerodynamic stations' point variables [u, v, w, v', w', phi], stacked six rows per
  // station (rows 6 j .. 6 j + 5 for station j): at q_s, and their map from p (6 S x modes), so
  // that all stations move with one product.
  Eigen::VectorXd station_static;
  Eigen::MatrixXd station_map;
  std::size_t stationCount() const { return static_cast<std::size_t>(station_static.size() / 6); }
  auto stationMap(std::size_t j) const {
    return station_map.middleRows<6>(6 * static_cast<Eigen::Index>(j));
  }
  std::vector<Eigen::Index> axial;  // the axial free DOFs
  // -K_uu^-1, K_uu the constant axial stiffness: the axial condensation u = -K_uu^-1 S_u as
  // matrix products (small and symmetric positive definite: the explicit inverse is accurate to
  // round-off, 4e-14 of the LU solves it replaced).
  Eigen::MatrixXd axial_compliance;
  structure::ReducedAxialForce axial_force;  // S_u on q_s + Phi p
};

}  // namespace rotorstudio::aeroelastic

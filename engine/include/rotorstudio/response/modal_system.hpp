#pragma once
// ModalSystem: a periodic second-order system in n generalised (modal) coordinates p(psi),
// psi in [0, 2 pi) the azimuth (docs/model.md section 3):
//     r(p, p', p'', psi) = M p'' + C p' + K p - f(p, p', p'', psi) = 0,
// with M, C, K constant (the linearised modal matrices) and f every nonlinear, aerodynamic and
// periodic term. The response solvers (finite element in time, time marching) see the blade only
// through this interface.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

#include "rotorstudio/response/memory_linearisation.hpp"

namespace rotorstudio::response {

// The state at one azimuth: p and its first and second derivatives with respect to psi.
struct ModalPoint {
  double psi = 0.0;
  Eigen::VectorXd p, pd, pdd;
};

// The residual at one point and, when requested, its local tangents.
struct ModalResidual {
  Eigen::VectorXd r;
  Eigen::MatrixXd dr_dp, dr_dpd, dr_dpdd;  // empty unless tangents were requested
};

class ModalSystem {
 public:
  virtual ~ModalSystem() = default;

  virtual Eigen::Index size() const = 0;
  // The constant linear part (used by solvers for a start and as a fallback tangent).
  virtual const Eigen::MatrixXd& mass() const = 0;
  virtual const Eigen::MatrixXd& damping() const = 0;
  virtual const Eigen::MatrixXd& stiffness() const = 0;

  // r at `point` and, if `tangents`, dr/dp, dr/dp', dr/dp'' there (n x n each). The tangents of
  // the nonlinear part may be approximate (a system with memory returns its local part), so a
  // solver must judge convergence on the residual and the change of p, not on the tangent.
  // Throws std::runtime_error if the state is unphysical (for example not finite).
  virtual ModalResidual residual(const ModalPoint& point, bool tangents) const = 0;

  // Called by a periodic solver before each iteration with the trajectory at every point where
  // it will then ask for residuals (psi ascending in [0, 2 pi)). A system with memory (unsteady
  // aerodynamic states) sets up its periodic internal states from it; the default does nothing.
  virtual void beginIteration(const std::vector<ModalPoint>& trajectory) { (void)trajectory; }

  // For the trajectory of the last beginIteration: how the residual depends, through the
  // system's memory, on the state at every point (beyond residual()'s local tangents, which hold
  // the memory fixed), as the linear recursion of memory_linearisation.hpp. A solver adds it to
  // its Jacobian to linearise the memory consistently. The default (no memory) is empty.
  virtual MemoryLinearisation memoryLinearisation(const std::vector<ModalPoint>& trajectory) const {
    (void)trajectory;
    return {};
  }
};

}  // namespace rotorstudio::response

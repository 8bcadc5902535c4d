#pragma once
// FetSolver: the periodic solution of a ModalSystem (modal_system.hpp) over one revolution by
// finite elements in time with Newton-Raphson (docs/model.md section 4; Borri 1986, Comput. Math.
// Appl. 12A; Panda & Chopra 1987, J. AHS 32(1); Bir, Chopra et al. 1992, UMARC theory manual).
//
// Weak form (Hamilton's principle, the constant mass term integrated by parts; periodicity
// removes the boundary terms): for every periodic C0 test function dp,
//   int_0^{2 pi} [ -dp'^T M p' + dp^T (r(p, p', p'', psi) - M p'') ] dpsi = 0,
// with r - M p'' = C p' + K p - f. The mesh and the interpolation are PeriodicSolution's; each
// element is integrated with FetOptions::quadraturePoints() Gauss-Legendre points, and p'' in f is
// the shape functions' second derivative. For test function N_a e_i the discrete residual is
//   R_a = sum_q w_q [ -N_a' M p'_q + N_a (r_q - M p''_q) ],
// and its exact derivative with respect to the nodal value p_b (the Jacobian) is
//   dR_a/dp_b = sum_q w_q [ -N_a' N_b' M + N_a (N_b dr/dp + N_b' dr/dp' + N_b'' (dr/dp'' - M)) ],
// built from the local tangents at the quadrature points only (sampled and interpolated in psi
// when FetOptions::tangent_stride > 1; M is removed from dr/dp'' because its contribution is the
// integrated-by-parts term), plus, for a system with memory, the blocks coupling quadrature point
// i to point k (ModalSystem::memoryLinearisation, MemoryLinearisation::block):
//   dR_a/dp_b += w_i N_a(psi_i) [N_b(psi_k) dr_i/dp_k + N_b'(psi_k) dr_i/dp'_k],
// summed over all k in one sweep of the memory's recursion around the revolution (twice: the
// first for its periodic state), O(points x m x unknowns) for m memory variables.
// It is stored dense (size n * elements * order) and LU-factored (JacobianFactor): as a sparse
// block band while it holds local tangents only, dense once memory blocks couple distant
// points. For a linear system the first correction is exact.
//
// Iteration: before each iteration the solver calls ModalSystem::beginIteration with p, p', p''
// at every quadrature point (psi ascending) and then asks residual() at those points, with
// tangents only when the Jacobian is rebuilt (FetOptions). The Newton correction dp = -J^-1 R is
// computed at every iterate; the iteration stops, keeping the current iterate, when
//   change   = max|dp| / max(max|p|, change_floor)                   < tolerance, and
//   residual = max|R| / max(max|R_lin|, max|R_f|)                    < residual_tolerance,
// where R_lin is the weak form of the linear terms (-N' M p' + N (C p' + K p)) and R_f that of f
// (R = R_lin - R_f; residual is 0 when both are 0). Iterations counts the corrections applied:
// a linear system converges in 1. With FetOptions::estimated_stop the iteration may also end on
// the estimated error of the corrected iterate (the correction then applied). Either way the
// system's last beginIteration is of the returned solution's trajectory, unless
// FetOptions::march_returned_solution is false: after an estimated stop it is then the last
// assembly's (the returned solution minus its last correction).
// Natural monotonicity test (Deuflhard, Newton Methods for Nonlinear Problems, Springer 2004,
// section 3.2): after a correction of a Jacobian that is not the best the solve builds (one
// reused from an earlier iterate or solve, or the first one from rest without the memory tangents
// or at first_jacobian_tangent_stride), the simplified correction at the new iterate (that
// Jacobian's) must be smaller than the correction; if it is not, or if the system fails there
// (std::runtime_error, a non-finite residual), the iterate is undone and the Jacobian rebuilt
// at the iterate before (each such pass counts as an iteration for max_iterations). Corrections
// of the best Jacobian are kept as they are. Measured in the unknowns, the test does not depend
// on how the equations of modes of very different stiffness are scaled.
//
// Failure is reported, not thrown: converged = false with a reason (iteration cap, residual()
// throwing std::runtime_error other than InputError, a non-finite residual, a singular Jacobian);
// the solution then holds the last finite iterate.
#include <Eigen/Core>

#include <vector>

#include "rotorstudio/response/fet_options.hpp"
#include "rotorstudio/response/jacobian_factor.hpp"
#include "rotorstudio/response/modal_system.hpp"
#include "rotorstudio/response/periodic_response.hpp"
#include "rotorstudio/response/periodic_solution.hpp"

namespace rotorstudio::response {

// A factorised FET Jacobian kept between solves of nearby systems (for example successive trim
// iterations): a solve given a valid cache starts with it instead of assembling tangents, and
// factorises every Jacobian it rebuilds in it, in place. Valid only for systems of the same size
// and mesh. A solve that finds its Jacobian singular leaves the cache invalid. Not copyable (the
// sparse factorisation is not).
struct FetJacobianCache {
  JacobianFactor lu;
  bool valid = false;
  // Whether lu includes the system's memory tangents; a solve does not reuse one that does not
  // (FetOptions::first_jacobian_memory_tangents) and builds its own at its first iteration.
  bool memory_tangents = true;
  // The contraction rate of the Newton iteration last measured with lu (1: none yet), a guide to
  // the first correction's error in the next solve (FetOptions::estimated_stop).
  double rate = 1.0;
};

class FetSolver {
 public:
  // Validates options (InputError) and tabulates the shape functions at the quadrature points.
  explicit FetSolver(const FetOptions& options = {});

  // The periodic solution of `system`. Warm start: p of `initial` at the nodes (any
  // PeriodicResponse, for example the previous trim iteration's solution, whatever its mesh);
  // without one the iteration starts from p = 0, so its first correction is the solution of the
  // system linearised about p = 0. Throws std::invalid_argument if initial->size() differs from
  // system.size(). `looseness` multiplies both convergence tolerances of the options for this
  // solve (a solve whose result only needs to be as accurate as an outer iteration's current
  // step); throws std::invalid_argument unless it is finite and at least 1.
  PeriodicSolution solve(ModalSystem& system, const PeriodicResponse* initial = nullptr,
                         FetJacobianCache* cache = nullptr, double looseness = 1.0) const;

  const FetOptions& options() const { return options_; }

 private:
  struct WeakForm;
  // p, p', p'' at every quadrature point, element by element (psi ascending).
  std::vector<ModalPoint> trajectory(const Eigen::MatrixXd& nodal) const;
  // residual() at the trajectory's points; with tangents, sampled at every stride-th point and
  // interpolated in between (FetOptions::tangent_stride).
  std::vector<ModalResidual> localResiduals(const ModalSystem& system,
                                            const std::vector<ModalPoint>& points, bool tangents,
                                            int stride) const;
  // The system's non-local memory tangents (ModalSystem::memoryLinearisation) added to the
  // Jacobian; false if the system has none (the Jacobian then keeps its band).
  bool addMemoryTangents(const ModalSystem& system, const std::vector<ModalPoint>& points,
                         Eigen::MatrixXd& jacobian) const;
  // What a call of assemble() computes besides the residuals.
  enum class Tangents { kNone, kLocal, kWithMemory };
  // R, R_lin and the Jacobian as `tangents` says (kLocal: without the memory tangents), from the
  // local residuals (their tangents at every stride-th point).
  WeakForm assemble(const ModalSystem& system, const std::vector<ModalPoint>& points,
                    Tangents tangents, int stride) const;

  FetOptions options_;
  PeriodicSolution mesh_;         // the node numbering and azimuths (no values)
  Eigen::VectorXd weights_;       // quadrature weights times the Jacobian h / 2
  Eigen::VectorXd offsets_;       // quadrature point azimuths from the element start
  Eigen::MatrixXd n_, dn_, ddn_;  // [point, node]: N, dN/dpsi, d2N/dpsi2
};

}  // namespace rotorstudio::response

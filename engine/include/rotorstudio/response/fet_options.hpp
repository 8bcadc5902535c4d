#pragma once
// Options of the finite-element-in-time solver (fet_solver.hpp; docs/model.md section 4).
#include <string>

namespace rotorstudio::response {

struct FetOptions {
  int elements = 8;  // Nt, equal time elements over one revolution
  int order = 5;     // r, Lagrange order of each element (r + 1 Gauss-Lobatto nodes)
  // Gauss-Legendre points per element; 0 selects order + 2. Order + 1 points already integrate
  // the constant-coefficient terms exactly; the extra point is for forcing and nonlinear terms.
  int quadrature_points = 0;

  // Converged when the Newton correction at the current iterate satisfies
  //   max|dp| / max(max|p|, change_floor) < tolerance   (max over all nodes and coordinates)
  // and the relative weak-form residual (fet_solver.hpp) is below residual_tolerance.
  double tolerance = 1e-8;
  double change_floor = 1e-10;
  double residual_tolerance = 1e-6;
  int max_iterations = 50;  // Newton corrections
  // Stopping on the estimated error (Hairer & Wanner, Solving ODEs II, 2nd ed., section IV.8,
  // eq. 8.10): a (modified) Newton iteration contracting at theta = change_k / change_(k-1)
  // leaves an error of about theta / (1 - theta) change_k after its correction k, and a residual
  // of about theta times residual_k. With estimated_stop, when both estimates are below the
  // tolerances (and theta < 1/2), correction k is applied and the solve ends without
  // evaluating the residual once more; the report then holds the two estimates. Off: the
  // solve ends only on a measured change and residual (the iterate kept without its last
  // correction).
  bool estimated_stop = false;
  // After an estimated stop, whether the system is given the returned solution's trajectory
  // once more (ModalSystem::beginIteration), so that a system with memory holds the memory of
  // the solution it returns (true). False saves that march: the system keeps the trajectory of
  // the last assembly, the returned solution minus its last correction, which the stop put
  // below (1 - theta) / theta times the tolerance.
  bool march_returned_solution = true;

  // Modified Newton: the Jacobian is rebuilt and refactored at the first iteration, at least
  // every jacobian_interval iterations, and whenever a correction was larger than
  // slow_convergence_ratio times the one before it. 1 (the default) rebuilds every iteration.
  int jacobian_interval = 1;
  double slow_convergence_ratio = 0.5;
  // Whether the Jacobian built at the first iteration of a solve without a cached one includes
  // the system's memory tangents (ModalSystem::memoryLinearisation). False leaves them out of that
  // build only: from rest the iterate is far from the solution, the next build (at the latest
  // after jacobian_interval iterations) has them, and they are the costliest part of a build.
  // A solve that converges before that next build leaves a Jacobian without them in the cache,
  // which the next solve then does not reuse (FetJacobianCache::memory_tangents).
  bool first_jacobian_memory_tangents = true;

  // Tangent sampling: a rebuilt Jacobian asks residual() for tangents at every
  // tangent_stride-th quadrature point only (psi ascending, the first point included) and
  // interpolates them linearly in psi, periodically, at the points in between. 1 (the default)
  // is the exact Newton Jacobian; a larger stride gives an approximate one, which changes the
  // convergence rate but not the converged solution (that is defined by the residual).
  int tangent_stride = 1;
  // The stride of the Jacobian built at the first iteration of a solve without a cached one
  // (FetJacobianCache); 0 (the default) takes tangent_stride. A solve from rest starts far from
  // its solution, where a coarser first Jacobian serves as well.
  int first_jacobian_tangent_stride = 0;

  // The number of Gauss-Legendre points actually used.
  int quadraturePoints() const { return quadrature_points > 0 ? quadrature_points : order + 2; }

  // Throws InputError(source, field, problem) unless elements, order, max_iterations,
  // jacobian_interval and tangent_stride are >= 1, quadrature_points is 0 or >= order + 1,
  // first_jacobian_tangent_stride is >= 0, and
  // the tolerances, the floor and the ratio are finite and positive.
  void validate(const std::string& source = "FET options") const;
};

}  // namespace rotorstudio::response

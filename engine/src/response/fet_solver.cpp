#include "rotorstudio/response/fet_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "response/gauss_quadrature.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::response {

struct FetSolver::WeakForm {
  Eigen::VectorXd residual;  // R, unknown g * n + i for coordinate i at node g
  Eigen::VectorXd linear;    // R_lin
  Eigen::MatrixXd jacobian;  // dR/dp, empty unless tangents were requested
  // Whether the Jacobian couples each node to its own elements' nodes only (no memory blocks).
  bool banded = true;
};

namespace {

// An estimated stop (FetOptions::estimated_stop) needs the iteration to contract at least this
// fast: slower, the rate of two corrections is too uncertain a guide to the error.
constexpr double kLargestEstimatedRate = 0.5;

const FetOptions& validated(const FetOptions& options) {
  options.validate();
  return options;
}

// max(|x|) of a vector or matrix, 0 when empty.
template <typename Derived>
double maxNorm(const Eigen::MatrixBase<Derived>& x) {
  return x.size() == 0 ? 0.0 : x.template lpNorm<Eigen::Infinity>();
}

void requireSize(const Eigen::Ref<const Eigen::MatrixXd>& m, Eigen::Index rows, Eigen::Index cols,
                 const char* what) {
  if (m.rows() != rows || m.cols() != cols)
    throw std::logic_error(std::string("ModalSystem::residual returned a wrongly sized ") + what);
}

}  // namespace

FetSolver::FetSolver(const FetOptions& options)
    : options_(validated(options)),
      mesh_(options.elements, options.order,
            Eigen::MatrixXd(0, static_cast<Eigen::Index>(options.elements) * options.order)) {
  const double h = 2.0 * std::numbers::pi / options_.elements;
  const detail::QuadratureRule rule = detail::gaussLegendre(options_.quadraturePoints());
  const Eigen::Index points = rule.points.size();
  const Eigen::Index nodes = options_.order + 1;
  weights_ = 0.5 * h * rule.weights;
  offsets_ = 0.5 * h * (rule.points.array() + 1.0).matrix();
  n_.resize(points, nodes);
  dn_.resize(points, nodes);
  ddn_.resize(points, nodes);
  for (Eigen::Index q = 0; q < points; ++q) {
    const ShapeValues s = mesh_.element().evaluate(rule.points(q));
    n_.row(q) = s.n.transpose();
    dn_.row(q) = (2.0 / h) * s.dn.transpose();
    ddn_.row(q) = (4.0 / (h * h)) * s.ddn.transpose();
  }
}

std::vector<ModalPoint> FetSolver::trajectory(const Eigen::MatrixXd& nodal) const {
  const double h = 2.0 * std::numbers::pi / options_.elements;
  const Eigen::Index n = nodal.rows();
  std::vector<ModalPoint> points;
  points.reserve(static_cast<std::size_t>(options_.elements * offsets_.size()));
  for (int e = 0; e < options_.elements; ++e) {
    for (Eigen::Index q = 0; q < offsets_.size(); ++q) {
      ModalPoint point{e * h + offsets_(q), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                       Eigen::VectorXd::Zero(n)};
      for (int j = 0; j <= options_.order; ++j) {
        const auto value = nodal.col(mesh_.node(e, j));
        point.p += n_(q, j) * value;
        point.pd += dn_(q, j) * value;
        point.pdd += ddn_(q, j) * value;
      }
      points.push_back(std::move(point));
    }
  }
  return points;
}

std::vector<ModalResidual> FetSolver::localResiduals(const ModalSystem& system,
                                                     const std::vector<ModalPoint>& points,
                                                     bool tangents, int tangent_stride) const {
  const Eigen::Index n = system.size();
  const std::size_t count = points.size();
  const auto stride = static_cast<std::size_t>(tangent_stride);
  std::vector<ModalResidual> local(count);
  for (std::size_t i = 0; i < count; ++i) {
    local[i] = system.residual(points[i], tangents && i % stride == 0);
    requireSize(local[i].r, n, 1, "residual");
    if (tangents && i % stride == 0) {
      requireSize(local[i].dr_dp, n, n, "dr_dp");
      requireSize(local[i].dr_dpd, n, n, "dr_dpd");
      requireSize(local[i].dr_dpdd, n, n, "dr_dpdd");
    }
  }
  if (!tangents || stride == 1)
    return local;
  // Linear interpolation in psi between the sampled neighbours, periodic over the revolution.
  const double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < count; ++i) {
    if (i % stride == 0)
      continue;
    const std::size_t a = i - i % stride, b = a + stride < count ? a + stride : 0;
    const double span = points[b].psi + (b == 0 ? two_pi : 0.0) - points[a].psi;
    const double t = (points[i].psi - points[a].psi) / span;
    const auto mix = [t](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) -> Eigen::MatrixXd {
      return (1.0 - t) * x + t * y;
    };
    local[i].dr_dp = mix(local[a].dr_dp, local[b].dr_dp);
    local[i].dr_dpd = mix(local[a].dr_dpd, local[b].dr_dpd);
    local[i].dr_dpdd = mix(local[a].dr_dpdd, local[b].dr_dpdd);
  }
  return local;
}

FetSolver::WeakForm FetSolver::assemble(const ModalSystem& system,
                                        const std::vector<ModalPoint>& points, Tangents wanted,
                                        int stride) const {
  const bool tangents = wanted != Tangents::kNone;
  const Eigen::Index n = system.size();
  const Eigen::Index unknowns = n * mesh_.nodeCount();
  const Eigen::MatrixXd& mass = system.mass();
  const Eigen::MatrixXd& damping = system.damping();
  const Eigen::MatrixXd& stiffness = system.stiffness();
  const int nodes = options_.order + 1;
  const std::vector<ModalResidual> locals = localResiduals(system, points, tangents, stride);
  WeakForm w{Eigen::VectorXd::Zero(unknowns), Eigen::VectorXd::Zero(unknowns),
             tangents ? Eigen::MatrixXd::Zero(unknowns, unknowns) : Eigen::MatrixXd()};
  std::vector<Eigen::MatrixXd> column_terms(static_cast<std::size_t>(nodes));
  std::size_t index = 0;
  for (int e = 0; e < options_.elements; ++e) {
    for (Eigen::Index q = 0; q < offsets_.size(); ++q, ++index) {
      const ModalPoint& point = points[index];
      const ModalResidual& local = locals[index];
      const double weight = weights_(q);
      const Eigen::VectorXd inertia = mass * point.pd;                          // M p'
      const Eigen::VectorXd rest = local.r - mass * point.pdd;                  // C p' + K p - f
      const Eigen::VectorXd linear = damping * point.pd + stiffness * point.p;  // C p' + K p
      for (int a = 0; a < nodes; ++a) {
        const Eigen::Index row = mesh_.node(e, a) * n;
        w.residual.segment(row, n) += weight * (n_(q, a) * rest - dn_(q, a) * inertia);
        w.linear.segment(row, n) += weight * (n_(q, a) * linear - dn_(q, a) * inertia);
      }
      if (!tangents)
        continue;
      const Eigen::MatrixXd beyond_mass = local.dr_dpdd - mass;
      for (int b = 0; b < nodes; ++b) {
        column_terms[static_cast<std::size_t>(b)] =
            n_(q, b) * local.dr_dp + dn_(q, b) * local.dr_dpd + ddn_(q, b) * beyond_mass;
      }
      for (int a = 0; a < nodes; ++a) {
        const Eigen::Index row = mesh_.node(e, a) * n;
        for (int b = 0; b < nodes; ++b) {
          const Eigen::Index col = mesh_.node(e, b) * n;
          w.jacobian.block(row, col, n, n) +=
              weight * (n_(q, a) * column_terms[static_cast<std::size_t>(b)] -
                        (dn_(q, a) * dn_(q, b)) * mass);
        }
      }
    }
  }
  if (wanted == Tangents::kWithMemory)
    w.banded = !addMemoryTangents(system, points, w.jacobian);
  return w;
}

bool FetSolver::addMemoryTangents(const ModalSystem& system, const std::vector<ModalPoint>& points,
                                  Eigen::MatrixXd& jacobian) const {
  const MemoryLinearisation memory = system.memoryLinearisation(points);
  if (memory.empty())
    return false;
  const Eigen::Index n = system.size();
  memory.validate(n);
  const std::size_t count = points.size();
  if (memory.count() != count)
    throw std::logic_error("ModalSystem::memoryLinearisation: not one entry per trajectory point");
  const auto per_element = static_cast<std::size_t>(offsets_.size());
  const int nodes = options_.order + 1;
  const Eigen::Index m = memory.decay.front().size(), element_columns = nodes * n;
  // The sweep of memory_linearisation.hpp with the state's change per unit change of each nodal
  // value: point k's change is x_k = sum_b [N_b(k); N_b'(k)] dP_b over the nodes b of its element.
  // The state is kept normalised, e_i = diag(P_i) E_i with P_i the decays' product since the last
  // renormalisation, so that a step scales P (m numbers) instead of the state (m x unknowns);
  // a decay of exactly 0 (a reset) is taken as kDecayFloor, which leaves 1e-20 of the memory
  // before the reset instead of none, and the products are renormalised between elements
  // (below kRenormaliseBelow, the row of E is scaled by P and P set to 1).
  constexpr double kDecayFloor = 1e-20, kRenormaliseBelow = 1e-50;
  Eigen::MatrixXd state = Eigen::MatrixXd::Zero(m, jacobian.cols());
  Eigen::ArrayXd product = Eigen::ArrayXd::Ones(m);
  const auto decayInto = [&](std::size_t i) {
    product *= memory.decay[i % count].array().max(kDecayFloor);
  };
  const auto renormalise = [&] {
    for (Eigen::Index v = 0; v < m; ++v) {
      if (product(v) < kRenormaliseBelow) {
        state.row(v) *= product(v);
        product(v) = 1.0;
      }
    }
  };
  // to.middleCols(column(b)) += by [N_b(k); N_b'(k)] for the nodes b of point k's element (`by`
  // m x 2n or n x 2n).
  const auto addNodal = [&](std::size_t k, const Eigen::MatrixXd& by, Eigen::MatrixXd& to,
                            const auto& column) {
    const auto q = static_cast<Eigen::Index>(k % per_element);
    for (int b = 0; b < nodes; ++b)
      to.middleCols(column(b), n) += n_(q, b) * by.leftCols(n) + dn_(q, b) * by.rightCols(n);
  };
  const auto global = [&](std::size_t k) {
    const int e = static_cast<int>(k / per_element);
    return [this, e, n](int b) { return mesh_.node(e, b) * n; };
  };
  const auto local = [n](int b) { return b * n; };
  // input_k normalised by the product at k + 1 (after decayInto(k + 1)).
  const auto normalisedInput = [&](std::size_t k) -> Eigen::MatrixXd {
    return product.inverse().matrix().asDiagonal() * memory.input[k];
  };
  // Once around from zero to the first point of the next revolution, then every earlier
  // revolution's share (the periodic factor): the periodic state at the first point.
  for (std::size_t i = 1; i <= count; ++i) {
    decayInto(i);
    addNodal(i - 1, normalisedInput(i - 1), state, global(i - 1));
    if (i % per_element == 0)
      renormalise();
  }
  state = (memory.periodicFactor().array() * product).matrix().asDiagonal() * state;
  product.setOnes();
  // Around again, element by element. With E the state at the element's first point, its point
  // i's change is diag(P_i) (E + L_i), L_i the normalised inputs of the element's own points
  // before i (element columns), and it enters the rows of the element's nodes a as
  //   J(a, :) += w_i N_a(i) (output_i e_i + direct_i x_i):
  // the E part for all the element's points at once (one product), the rest point by point.
  Eigen::MatrixXd weighted(element_columns, m), rows(element_columns, jacobian.cols());
  Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(m, element_columns), change(n, element_columns);
  for (int e = 0; e < options_.elements; ++e) {
    const std::size_t first = static_cast<std::size_t>(e) * per_element;
    if (first > 0) {
      decayInto(first);
      addNodal(first - 1, normalisedInput(first - 1), state, global(first - 1));
      renormalise();
    }
    weighted.setZero();
    inputs.setZero();
    for (std::size_t q = 0; q < per_element; ++q) {
      const std::size_t i = first + q;
      if (q > 0) {
        decayInto(i);
        addNodal(i - 1, normalisedInput(i - 1), inputs, local);
      }
      const Eigen::MatrixXd out = memory.output[i] * product.matrix().asDiagonal();
      change.noalias() = out * inputs;
      addNodal(i, memory.direct[i], change, local);
      for (int a = 0; a < nodes; ++a) {
        const double w =
            weights_(static_cast<Eigen::Index>(q)) * n_(static_cast<Eigen::Index>(q), a);
        weighted.middleRows(a * n, n) += w * out;
        for (int b = 0; b < nodes; ++b)
          jacobian.block(mesh_.node(e, a) * n, mesh_.node(e, b) * n, n, n) +=
              w * change.middleCols(b * n, n);
      }
    }
    rows.noalias() = weighted * state;
    for (int a = 0; a < nodes; ++a)
      jacobian.middleRows(mesh_.node(e, a) * n, n) += rows.middleRows(a * n, n);
    // The element's own inputs (but the last point's, which enters at the next element's first
    // point) join the state.
    for (int b = 0; b < nodes; ++b)
      state.middleCols(mesh_.node(e, b) * n, n) += inputs.middleCols(b * n, n);
  }
  return true;
}

PeriodicSolution FetSolver::solve(ModalSystem& system, const PeriodicResponse* initial,
                                  FetJacobianCache* cache, double looseness) const {
  if (!(std::isfinite(looseness) && looseness >= 1.0))
    throw std::invalid_argument("FetSolver::solve: the looseness must be finite and at least 1");
  const double tolerance = looseness * options_.tolerance;
  const double residual_tolerance = looseness * options_.residual_tolerance;
  const Eigen::Index n = system.size();
  Eigen::MatrixXd nodal = Eigen::MatrixXd::Zero(n, mesh_.nodeCount());
  if (initial != nullptr) {
    if (initial->size() != n)
      throw std::invalid_argument("FetSolver::solve: the initial solution has the wrong size");
    for (Eigen::Index g = 0; g < mesh_.nodeCount(); ++g)
      nodal.col(g) = initial->at(mesh_.nodeAzimuth(g)).p;
  }

  SolverReport report;
  const Eigen::Index unknowns = n * mesh_.nodeCount();
  const bool cached =
      cache != nullptr && cache->valid && cache->memory_tangents && cache->lu.rows() == unknowns;
  // The factorisation in use: the cache's own (reused, or rebuilt in place: no copy of a matrix
  // of the unknowns' size squared), or a local one without a cache.
  JacobianFactor uncached;
  JacobianFactor& lu = cache != nullptr ? cache->lu : uncached;
  // The contraction rate with the current Jacobian: measured from the second correction on;
  // for the first, the rate the cached Jacobian last had (FetJacobianCache::rate).
  double jacobian_rate = cached ? cache->rate : 1.0;
  int last_build = 0;
  double previous_change = 0.0, earlier_change = 0.0, previous_correction = 0.0;
  // The natural monotonicity test (fet_solver.hpp): the iterate the last correction was taken
  // from, that correction's size, and whether its Jacobian was the best this solve builds (built
  // at that iterate, with the memory tangents at tangent_stride). A correction of any other
  // Jacobian is undone, and the Jacobian rebuilt at that iterate, when it fails the test or the
  // system fails at the iterate it led to.
  Eigen::MatrixXd accepted;
  double last_correction_size = 0.0;
  bool best_jacobian_at_accepted = false, force_rebuild = false;
  const auto retreat = [&] {
    nodal = accepted;
    force_rebuild = true;
    last_correction_size = 0.0;  // no test until a correction of the rebuilt Jacobian
    earlier_change = previous_change = previous_correction = 0.0;
  };
  for (int k = 0;; ++k) {
    const bool first_build = k == 0 && !cached;
    const bool rebuild =
        first_build || force_rebuild || k - last_build >= options_.jacobian_interval ||
        (k >= 2 && previous_change > options_.slow_convergence_ratio * earlier_change);
    force_rebuild = false;
    const Tangents tangents = !rebuild ? Tangents::kNone
                              : first_build && !options_.first_jacobian_memory_tangents
                                  ? Tangents::kLocal
                                  : Tangents::kWithMemory;
    const int stride = first_build && options_.first_jacobian_tangent_stride > 0
                           ? options_.first_jacobian_tangent_stride
                           : options_.tangent_stride;
    const std::string at_iteration = " at iteration " + std::to_string(k);
    const bool testable =
        last_correction_size > 0.0 && !best_jacobian_at_accepted && k < options_.max_iterations;
    WeakForm w;
    try {
      const std::vector<ModalPoint> points = trajectory(nodal);
      system.beginIteration(points);
      w = assemble(system, points, tangents, stride);
    } catch (const InputError&) {
      throw;
    } catch (const std::runtime_error& error) {
      report.reason = "the modal system failed" + at_iteration + ": " + error.what();
      if (!testable)
        break;
      retreat();
      continue;
    }
    if (!w.residual.allFinite() || !w.linear.allFinite() || !w.jacobian.allFinite()) {
      report.reason = "non-finite residual or tangent" + at_iteration;
      if (!testable)
        break;
      retreat();
      continue;
    }
    const double scale = std::max(maxNorm(w.linear), maxNorm(w.linear - w.residual));
    report.residual = scale > 0.0 ? maxNorm(w.residual) / scale : 0.0;
    // The simplified correction: the last Jacobian's at the new iterate. The iterate is kept if
    // it is smaller than the correction that led there (Deuflhard, Newton Methods for Nonlinear
    // Problems, Springer 2004, section 3.2: theta = |J^-1 R(p_k+1)| / |J^-1 R(p_k)| < 1, in the
    // unknowns' own norm, whatever the scaling of the equations of modes of very different
    // stiffness).
    Eigen::VectorXd simplified;
    if (testable) {
      simplified = lu.solve(-w.residual);
      if (!(maxNorm(simplified) < last_correction_size)) {
        retreat();
        continue;
      }
    }
    report.reason.clear();
    if (rebuild) {
      // Invalid while the factorisation is overwritten in place (it may fail or throw).
      if (cache != nullptr)
        cache->valid = false;
      if (!lu.compute(w.jacobian, w.banded ? JacobianFactor::Structure::kBanded
                                           : JacobianFactor::Structure::kDense)) {
        report.reason = "singular Jacobian" + at_iteration;
        break;
      }
      last_build = k;
      jacobian_rate = 1.0;
      if (cache != nullptr) {
        cache->valid = true;
        cache->memory_tangents = tangents == Tangents::kWithMemory;
        cache->rate = 1.0;
      }
    }
    const Eigen::VectorXd correction =
        rebuild || !testable ? Eigen::VectorXd(lu.solve(-w.residual)) : simplified;
    if (!correction.allFinite()) {
      if (cache != nullptr)
        cache->valid = false;  // the next solve builds its own
      report.reason = "singular Jacobian" + at_iteration;
      break;
    }
    const double correction_size = maxNorm(correction);
    report.change = correction_size / std::max(maxNorm(nodal), options_.change_floor);
    if (report.change < tolerance && report.residual < residual_tolerance) {
      report.converged = true;
      break;
    }
    // The contraction rate (FetOptions::estimated_stop): of the last two corrections, in
    // absolute size (the change of the first one from rest is relative to the floor only); at
    // the first correction with a cached Jacobian, that Jacobian's last rate to the power 0.8,
    // a little slower (Hairer & Wanner, section IV.8, the first simplified Newton iteration).
    if (k > last_build && previous_correction > 0.0) {
      jacobian_rate = correction_size / previous_correction;
      if (cache != nullptr)
        cache->rate = jacobian_rate;
    }
    const double rate = k == 0 ? std::pow(jacobian_rate, 0.8) : jacobian_rate;
    const bool estimated = options_.estimated_stop && rate < kLargestEstimatedRate &&
                           rate / (1.0 - rate) * report.change < tolerance &&
                           rate * report.residual < residual_tolerance;
    if (k >= options_.max_iterations && !estimated) {
      report.reason = "no convergence in " + std::to_string(k) + " Newton iterations";
      break;
    }
    accepted = nodal;
    last_correction_size = correction_size;
    best_jacobian_at_accepted =
        rebuild && tangents == Tangents::kWithMemory && stride == options_.tangent_stride;
    nodal += Eigen::Map<const Eigen::MatrixXd>(correction.data(), n, mesh_.nodeCount());
    report.iterations = k + 1;
    if (estimated) {
      // The system sees the returned solution's trajectory last (a system with memory keeps the
      // memory of the trajectory it was last given, ModalSystem::beginIteration), unless the
      // options leave it at the last assembly's.
      try {
        if (options_.march_returned_solution)
          system.beginIteration(trajectory(nodal));
      } catch (const InputError&) {
        throw;
      } catch (const std::runtime_error& error) {
        report.reason =
            "the modal system failed after iteration " + std::to_string(k) + ": " + error.what();
        break;
      }
      report.converged = true;
      report.change *= rate / (1.0 - rate);
      report.residual *= rate;
      break;
    }
    earlier_change = previous_change;
    previous_change = report.change;
    previous_correction = correction_size;
  }
  return PeriodicSolution(options_.elements, options_.order, std::move(nodal), std::move(report));
}

}  // namespace rotorstudio::response

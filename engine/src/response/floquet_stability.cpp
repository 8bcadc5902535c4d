#include "rotorstudio/response/floquet_stability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "aero/check_input.hpp"
#include "response/check_count.hpp"

namespace rotorstudio::response {

void FloquetOptions::validate(const std::string& source) const {
  detail::requireAtLeast(source, "steps", steps, 8);
  aero::detail::requirePositive(source, "max_step_phase", max_step_phase);
}

namespace {

// A(psi) of the linearised state equation y' = A y at the periodic solution (see the header).
Eigen::MatrixXd stateMatrix(const ModalSystem& system, const PeriodicResponse& response,
                            double psi) {
  const ModalResidual r = system.residual(response.at(psi), true);
  const Eigen::Index n = system.size();
  if (!r.dr_dp.allFinite() || !r.dr_dpd.allFinite() || !r.dr_dpdd.allFinite())
    throw std::runtime_error("Floquet analysis: a tangent of the periodic solution is not finite");
  const Eigen::PartialPivLU<Eigen::MatrixXd> mass(r.dr_dpdd);
  if (!(std::abs(mass.determinant()) > 0.0))
    throw std::runtime_error("Floquet analysis: the mass tangent is singular");
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -mass.solve(r.dr_dp);
  a.bottomRightCorner(n, n) = -mass.solve(r.dr_dpd);
  return a;
}

// The monodromy matrix Phi(2 pi) by classical Runge-Kutta over `steps` steps.
Eigen::MatrixXd monodromy(const ModalSystem& system, const PeriodicResponse& response, int steps) {
  const Eigen::Index m = 2 * system.size();
  const double h = 2.0 * std::numbers::pi / steps;
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd a_start = stateMatrix(system, response, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double psi = k * h;
    const Eigen::MatrixXd a_mid = stateMatrix(system, response, psi + 0.5 * h);
    Eigen::MatrixXd a_end = stateMatrix(system, response, psi + h);
    const Eigen::MatrixXd k1 = a_start * phi;
    const Eigen::MatrixXd k2 = a_mid * (phi + 0.5 * h * k1);
    const Eigen::MatrixXd k3 = a_mid * (phi + 0.5 * h * k2);
    const Eigen::MatrixXd k4 = a_end * (phi + h * k3);
    phi += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    a_start = std::move(a_end);
  }
  return phi;
}

// Steps per revolution: options.steps, or more to keep the fastest mode's turn per step at most
// options.max_step_phase.
int stepsFor(const ModalSystem& system, const FloquetOptions& options) {
  const Eigen::MatrixXd k = system.mass().partialPivLu().solve(system.stiffness());
  const double w_max = std::sqrt(k.eigenvalues().cwiseAbs().maxCoeff());
  const double needed = std::ceil(2.0 * std::numbers::pi * w_max / options.max_step_phase);
  return std::max(options.steps, static_cast<int>(std::min(needed, 1e6)));
}

// The frequency known modulo 1 /rev, `fraction` in [0, 1/2], is k + fraction or k - fraction for
// a whole k. Among the modal coordinates holding at least kShare of the largest share of the
// eigenvector's energy, the one whose natural frequency sqrt(K_kk / M_kk) one of those values
// lies nearest is the dominant mode, and that value the frequency (two coupled modes of near
// frequencies, such as the baseline's second flap mode at 3.42 /rev and first torsion mode at
// 3.66 /rev, share an eigenvector; the frequency tells which one it is).
void placeFrequency(FloquetMode& mode, double fraction, const Eigen::VectorXd& energy,
                    const ModalSystem& system) {
  constexpr double kShare = 0.1;
  const double largest = energy.maxCoeff();
  double best_distance = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < energy.size(); ++k) {
    if (energy(k) < kShare * largest)
      continue;
    const double natural = std::sqrt(std::max(0.0, system.stiffness()(k, k) / system.mass()(k, k)));
    for (const double candidate :
         {std::round(natural - fraction) + fraction, std::round(natural + fraction) - fraction}) {
      if (std::abs(candidate - natural) < best_distance) {
        best_distance = std::abs(candidate - natural);
        mode.dominant_mode = static_cast<int>(k);
        mode.frequency = std::abs(candidate);
      }
    }
  }
}

}  // namespace

const char* toString(StabilityVerdict verdict) {
  switch (verdict) {
    case StabilityVerdict::Stable:
      return "stable";
    case StabilityVerdict::Neutral:
      return "neutral";
    case StabilityVerdict::Unstable:
      return "unstable";
  }
  return "unstable";
}

StabilityVerdict FloquetResult::verdict() const {
  if (modes.empty())
    return StabilityVerdict::Stable;
  if (modes.front().decay_rate > kNeutralDecayRate)
    return StabilityVerdict::Unstable;
  return modes.front().decay_rate >= -kNeutralDecayRate ? StabilityVerdict::Neutral
                                                        : StabilityVerdict::Stable;
}

FloquetResult floquetStability(const ModalSystem& system, const PeriodicResponse& response,
                               const FloquetOptions& options) {
  options.validate();
  const Eigen::Index n = system.size();
  if (response.size() != n)
    throw std::invalid_argument("floquetStability: the response has " +
                                std::to_string(response.size()) + " coordinates, the system " +
                                std::to_string(n));
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(
      monodromy(system, response, stepsFor(system, options)));
  if (eigen.info() != Eigen::Success)
    throw std::runtime_error(
        "Floquet analysis: the monodromy matrix's eigenvalues did not converge");

  const Eigen::MatrixXcd vectors = eigen.eigenvectors();  // computed on each call: once
  FloquetResult result;
  const double two_pi = 2.0 * std::numbers::pi;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const std::complex<double> z = eigen.eigenvalues()(i);
    result.largest_multiplier = std::max(result.largest_multiplier, std::abs(z));
    if (z.imag() < 0.0)
      continue;  // the conjugate of a pair already taken
    FloquetMode mode;
    mode.multiplier = z;
    mode.decay_rate = std::log(std::abs(z)) / two_pi;
    const auto vector = vectors.col(i);
    const Eigen::VectorXd energy =
        system.stiffness().diagonal().cwiseAbs().cwiseProduct(vector.head(n).cwiseAbs2()) +
        system.mass().diagonal().cwiseAbs().cwiseProduct(vector.tail(n).cwiseAbs2());
    placeFrequency(mode, std::arg(z) / two_pi, energy, system);
    mode.damping_ratio = -mode.decay_rate / std::hypot(mode.decay_rate, mode.frequency);
    result.modes.push_back(mode);
  }
  std::stable_sort(
      result.modes.begin(), result.modes.end(),
      [](const FloquetMode& a, const FloquetMode& b) { return a.decay_rate > b.decay_rate; });
  return result;
}

}  // namespace rotorstudio::response

#include "rotorstudio/structure/modes.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rotorstudio::structure {

const char* toString(ModeKind kind) {
  switch (kind) {
    case ModeKind::Flap:
      return "flap";
    case ModeKind::Lag:
      return "lag";
    case ModeKind::Torsion:
      return "torsion";
    case ModeKind::Axial:
      return "axial";
  }
  return "unknown";
}

namespace {

std::size_t kindSlot(DofKind kind) {
  switch (kind) {
    case DofKind::Flap:
      return 0;
    case DofKind::Lag:
      return 1;
    case DofKind::Torsion:
      return 2;
    case DofKind::Axial:
      return 3;
  }
  return 0;
}

// Shares of phi^T M phi from the diagonal blocks of each DOF kind.
std::array<double, 4> energyShares(const BladeModel& blade, const Eigen::MatrixXd& mass,
                                   const Eigen::VectorXd& phi) {
  std::array<double, 4> share{};
  const Eigen::Index n = blade.dofCount();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (blade.dofKind(i) == blade.dofKind(j)) {
        share[kindSlot(blade.dofKind(i))] += phi(i) * mass(i, j) * phi(j);
      }
    }
  }
  double total = 0.0;
  for (double& s : share)
    total += (s = std::max(s, 0.0));
  if (total > 0.0) {
    for (double& s : share)
      s /= total;
  }
  return share;
}

}  // namespace

ModalBasis computeModes(const BladeModel& blade, int count, double omega_ratio,
                        ModeSelection selection) {
  BladeKinematics kin;
  kin.omega_ratio = omega_ratio;
  ModalBasis basis;
  basis.static_state = blade.staticEquilibrium(kin);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(blade.dofCount());
  const StructuralForces f = blade.evaluate(basis.static_state, zero, zero, kin, true);
  // Both are symmetric in exact arithmetic; remove round-off asymmetry before the solver.
  basis.mass = 0.5 * (f.mass + f.mass.transpose());
  basis.stiffness = 0.5 * (f.stiffness + f.stiffness.transpose());

  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(basis.stiffness, basis.mass);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("the blade's eigenproblem failed (mass matrix not positive definite)");
  }
  const auto wanted = static_cast<std::size_t>(std::max(count, 0));
  for (Eigen::Index k = 0; k < blade.dofCount() && basis.modes.size() < wanted; ++k) {
    Mode mode;
    const double lambda = solver.eigenvalues()(k);
    mode.frequency = lambda >= 0.0 ? std::sqrt(lambda) : -std::sqrt(-lambda);
    mode.shape = solver.eigenvectors().col(k);  // already phi^T M phi = 1
    Eigen::Index largest = 0;
    mode.shape.cwiseAbs().maxCoeff(&largest);
    if (mode.shape(largest) < 0.0)
      mode.shape = -mode.shape;
    mode.energy_share = energyShares(blade, basis.mass, mode.shape);
    std::size_t best = 0;
    for (std::size_t s = 1; s < 4; ++s) {
      if (mode.energy_share[s] > mode.energy_share[best])
        best = s;
    }
    mode.kind = static_cast<ModeKind>(best);
    if (selection == ModeSelection::WithoutAxial && mode.kind == ModeKind::Axial)
      continue;
    basis.modes.push_back(std::move(mode));
  }
  return basis;
}

void requirePhysical(const std::vector<double>& frequencies, double omega_ratio) {
  // A rigid-body mode (a hinged blade at rest) is zero up to the eigensolver's round-off.
  constexpr double kRoundOff = 1e-6;
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const double f = frequencies[i];
    if (std::isfinite(f) && f >= -kRoundOff)
      continue;
    std::ostringstream text;
    text << "mode " << i + 1 << " at " << omega_ratio << " x the rotor speed has the frequency "
         << f << " /rev: "
         << (std::isfinite(f) ? "it diverges (omega^2 < 0)" : "the eigenproblem broke down")
         << "; no physical modes for this blade";
    throw std::runtime_error(text.str());
  }
}

std::vector<FanPoint> fanSweep(const BladeModel& blade, int count, double from, double to,
                               double step) {
  if (!(step > 0.0))
    throw std::invalid_argument("fanSweep: step must be positive");
  std::vector<FanPoint> points;
  const auto steps = static_cast<int>(std::floor((to - from) / step + 1e-9));
  for (int i = 0; i <= steps; ++i) {
    FanPoint p;
    p.omega_ratio = from + i * step;
    for (const Mode& m : computeModes(blade, count, p.omega_ratio).modes) {
      p.frequencies.push_back(m.frequency);
      p.kinds.push_back(m.kind);
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace rotorstudio::structure

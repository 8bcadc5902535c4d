#pragma once
// Normal modes of the rotating blade (docs/model.md section 3): the mass and stiffness matrices
// linearised about the static equilibrium under rotation (centrifugal terms included), the
// generalised symmetric eigenproblem K phi = omega^2 M phi, the first N modes, each classified
// by its dominant kinetic-energy share and mass-normalised (phi^T M phi = 1).
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "rotorstudio/structure/blade_model.hpp"

namespace rotorstudio::structure {

enum class ModeKind { Flap, Lag, Torsion, Axial };
const char* toString(ModeKind kind);

struct Mode {
  ModeKind kind = ModeKind::Flap;
  // Natural frequency over the nominal Omega (per rev); negative for a divergent mode
  // (omega^2 < 0), as -sqrt(-omega^2).
  double frequency = 0.0;
  // Kinetic-energy shares [flap, lag, torsion, axial], summing to 1.
  std::array<double, 4> energy_share{};
  // Mass-normalised shape over the model's free DOFs; its largest component is positive.
  Eigen::VectorXd shape;
};

struct ModalBasis {
  std::vector<Mode> modes;          // ascending frequency
  Eigen::VectorXd static_state;     // the equilibrium the modes are linearised about
  Eigen::MatrixXd mass, stiffness;  // the linearised matrices (free DOFs)
};

// Which modes a basis holds. All: the blade's first modes whatever their kind (the fan plot, the
// `modes` command). WithoutAxial: the first modes that are not axial (ModeKind::Axial), the basis
// of the periodic response, whose axial DOFs are condensed quasi-statically at every state
// (blade_response_system.hpp): the condensation solves the axial equations for u whatever an
// axial mode's coordinate says, so in that basis an axial mode moves only its small bending
// share, a nearly null direction of the modal equations (docs/evaluation.md, "Axial modes").
enum class ModeSelection { All, WithoutAxial };

// The first `count` modes at rotor speed omega_ratio * Omega of those `selection` keeps (fewer
// when the DOFs run out). Throws std::runtime_error if the eigenproblem fails.
ModalBasis computeModes(const BladeModel& blade, int count, double omega_ratio = 1.0,
                        ModeSelection selection = ModeSelection::All);

// Throws std::runtime_error naming the first of `frequencies` (per rev, mode 1 first, at rotor
// speed omega_ratio) that is not finite or is negative beyond round-off (a divergent mode, or a
// blade beyond what the model resolves): a result that must not be shown as a success.
void requirePhysical(const std::vector<double>& frequencies, double omega_ratio);

struct FanPoint {
  double omega_ratio = 1.0;
  std::vector<double> frequencies;  // per nominal rev
  std::vector<ModeKind> kinds;
};

// Modes over a rotor-speed sweep from `from` to `to` (inclusive) in steps of `step` > 0.
std::vector<FanPoint> fanSweep(const BladeModel& blade, int count, double from, double to,
                               double step);

}  // namespace rotorstudio::structure

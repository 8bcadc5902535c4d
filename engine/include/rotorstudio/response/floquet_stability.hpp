#pragma once
// Floquet stability of a periodic response (docs/model.md section 4, "Floquet stability"): whether
// a small disturbance of the blade's periodic motion dies out or grows, mode by mode.
//
// Linearised about the periodic solution p*(psi) of a ModalSystem (modal_system.hpp), a
// disturbance x(psi) obeys M(psi) x'' + C(psi) x' + K(psi) x = 0 with M, C, K the residual's local
// tangents dr/dp'', dr/dp', dr/dp at p*(psi), a system with 2 pi-periodic coefficients. In state
// form y = [x; x'], y' = A(psi) y, A = [0, I; -M^-1 K, -M^-1 C]. The transition matrix over one
// revolution, Phi(2 pi) with Phi' = A Phi, Phi(0) = I (the monodromy matrix), has eigenvalues z
// (the Floquet multipliers); the disturbance along each eigenvector is multiplied by z every
// revolution, so the response is stable when every |z| < 1 (Floquet 1883; for rotor blades Peters
// & Hohenemser 1971, J. AHS 16(2), and Friedmann, Hammond & Woo 1977, Int. J. Numer. Meth. Eng.
// 11, whose scheme of integrating the 2n unit disturbances over one period this is). Each
// multiplier gives a characteristic exponent eta = ln(z) / (2 pi), in units of Omega: its real
// part the decay rate (negative: stable), its imaginary part the frequency, known only modulo
// 1 /rev and in sign: it is placed at the whole-/rev shift (k + f or k - f) nearest the rotating
// natural frequency sqrt(K_kk / M_kk) (mass-normalised modes: /rev) of one of the modal
// coordinates holding a large share of the eigenvector's energy K_kk |x_k|^2 + M_kk |x_k'|^2 in
// the constant matrices, the one it lies nearest (floquet_stability.cpp, placeFrequency).
//
// The transition matrix is integrated by the classical fourth-order Runge-Kutta scheme in equal
// steps (FloquetOptions; the tangents at the step ends and midpoints: 2 steps + 1 evaluations;
// error O(h^4)). For a system with memory (unsteady aerodynamic states) the tangents are the
// local ones, the memory held at that of the periodic solution (the caller runs
// ModalSystem::beginIteration on the solution's trajectory first): a disturbance's own change of
// the memory is not followed (a quasi-steady linearisation of the indicial part).
#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

#include "rotorstudio/response/modal_system.hpp"
#include "rotorstudio/response/periodic_response.hpp"

namespace rotorstudio::response {

struct FloquetOptions {
  int steps = 360;  // Runge-Kutta steps per revolution, at least
  // More steps when the system's fastest mode would turn by more than this (rad) in one step:
  // steps >= 2 pi w_max / max_step_phase, w_max the largest natural frequency of the constant
  // part (sqrt of the largest |eigenvalue| of M^-1 K). Runge-Kutta's phase error is then about
  // (w h)^4 / 120 of the phase turned (8e-7 at 0.1) and its error in a decay rate about
  // w (w h)^5 / 144 (7e-8 w: 2.5e-6 at 36.7 /rev, 1/40 of kNeutralDecayRate; at 0.2 it was
  // 8e-5 there, and the stiff blade's undamped torsion mode read -1.2e-4 instead of -4e-5); the
  // default 360 steps keep w h below 0.1 up to 5.7 /rev.
  double max_step_phase = 0.1;
  // Throws InputError(source, field, ...) unless steps >= 8 and max_step_phase > 0.
  void validate(const std::string& source = "Floquet options") const;
};

// One characteristic exponent (of a conjugate pair, the one with non-negative frequency).
struct FloquetMode {
  std::complex<double> multiplier;  // z, the eigenvalue of the monodromy matrix
  double decay_rate = 0.0;          // Re eta = ln|z| / (2 pi), units of Omega (< 0: decays)
  double frequency = 0.0;           // Im eta + the chosen integer shift, /rev (>= 0)
  double damping_ratio = 0.0;       // -decay_rate / |eta|, with eta's frequency as chosen
  int dominant_mode = 0;            // the modal coordinate it is placed by (see above)
};

// Stable: every decay rate below -kNeutralDecayRate; Neutral: none above +kNeutralDecayRate but
// one within that band (a mode with no damping to speak of: its amplitude changes by less than
// 0.063 % per revolution, by e in 1600 revolutions); Unstable: one above it.
enum class StabilityVerdict { Stable, Neutral, Unstable };
inline constexpr double kNeutralDecayRate = 1e-4;
const char* toString(StabilityVerdict verdict);  // "stable", "neutral", "unstable"

struct FloquetResult {
  // Ordered from the least stable (largest decay rate) on; a complex pair appears once.
  std::vector<FloquetMode> modes;
  double largest_multiplier = 0.0;  // max |z|
  StabilityVerdict verdict() const;
};

// The Floquet analysis of `system` about `response` (validates options). Throws
// std::runtime_error when a tangent is not finite or M(psi) is singular, std::invalid_argument
// when the response's size differs from the system's.
FloquetResult floquetStability(const ModalSystem& system, const PeriodicResponse& response,
                               const FloquetOptions& options = {});

}  // namespace rotorstudio::response

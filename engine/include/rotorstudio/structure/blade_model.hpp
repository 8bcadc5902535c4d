#pragma once
// BladeModel: the elastic blade discretised into 15-DOF Hodges-Dowell beam elements
// (docs/model.md section 3), with its root condition applied.
//
// State: q, q', q'' over the free (unconstrained) degrees of freedom, derivatives with respect
// to azimuth psi = Omega t (model units: lengths by R, time by 1/Omega, mass by m0).
// The structural equation of the blade is
//     S(q, q', q''; pitch) = F_aero,
// where S is the elastic force plus the (virtual-work) inertial force in the rotating frame,
// nonlinear to second order. Its tangents are M = dS/dq'' (symmetric), C = dS/dq' (Coriolis;
// skew-symmetric at the undeformed state) and K = dS/dq (elastic plus centrifugal).
#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::structure {

namespace detail {
struct BladeQuadrature;  // per Gauss point: position, weight, shape maps, section data
}

// What each global degree of freedom describes.
enum class DofKind { Axial, Lag, Flap, Torsion };

// The rigid pitch motion of the blade about its feathering axis (uniform along the span) and
// the rotor speed; the pretwist of the rotor is added inside the model.
struct BladeKinematics {
  double omega_ratio = 1.0;  // rotor speed over the nominal Omega
  double pitch = 0.0;        // control pitch theta_c (rad)
  double pitch_rate = 0.0;   // d theta_c / d psi
  double pitch_accel = 0.0;  // d2 theta_c / d psi2
};

// Displacements of the elastic axis at one station: [u, v, w, v', w', phi].
struct SectionDisplacement {
  double u = 0, v = 0, w = 0, v_slope = 0, w_slope = 0, phi = 0;
};

// The axial components of S(q, 0, 0) along a trajectory q(psi) (with the pitch of the
// kinematics): the value and its first and second derivatives with respect to psi.
struct AxialForceRates {
  Eigen::VectorXd value, rate, second_rate;
};

// Their derivatives with respect to p and p' (axial DOFs x coordinates). With value = a(p),
// rate = a'(p)[p'] and second_rate = a'(p)[p''] + a''(p)[p', p']: d value/dp = a'(p), which is
// also d rate/dp' and d second_rate/dp'' (the chain rule), d rate/dp = a''(p)[p'],
// d second_rate/dp = a''(p)[p''] + a'''(p)[p', p'] and d second_rate/dp' = 2 a''(p)[p'].
struct AxialRateTangents {
  Eigen::MatrixXd value_dp, rate_dp, second_rate_dp, second_rate_dpd;
};

class BladeModel;

// The axial components of S(q, 0, 0) on the affine family q = q0 + B p (q0 a fixed state, B a
// fixed basis of free-DOF vectors, for example the modes) as a function of p, and their rates
// along a trajectory p(psi): what BladeModel::axialForceRates gives at (q0 + B p, B p', B p''),
// to round-off, without the Gauss-point loop. The membrane tension EA (u' + (v'^2 + w'^2)/2) and
// the radial centrifugal force are quadratic in p and precomputed (per axial DOF a constant, a
// row and a symmetric matrix); the tension-offset and centre-of-mass-offset terms, trigonometric
// in the section angle, are evaluated at the Gauss points that have them.
// Built by BladeModel::reducedAxialForce; valid while that model exists.
class ReducedAxialForce {
 public:
  AxialForceRates rates(const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                        const Eigen::VectorXd& pdd, const BladeKinematics& kin) const;
  // In closed form for the quadratic part; the offset points' terms (if any) by central
  // differences, second order in the step.
  AxialRateTangents rateTangents(const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                                 const Eigen::VectorXd& pdd, const BladeKinematics& kin) const;

 private:
  friend class BladeModel;
  // The m x (axial DOFs) matrix whose column a is Q_a v (quadratic_ below).
  Eigen::MatrixXd quadraticProducts(const Eigen::VectorXd& v) const;
  // Adds the tension-offset and centre-of-mass-offset terms to `out`.
  void addOffsetRates(const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                      const Eigen::VectorXd& pdd, const BladeKinematics& kin,
                      AxialForceRates& out) const;
  // A Gauss point with a tension offset or an offset centre of mass.
  struct OffsetPoint {
    std::array<int, 4> axial;      // its element's axial DOFs in the axial numbering, or -1
    std::array<double, 4> strain;  // weight x d(u')/d(axial DOF)
    std::array<double, 4> point;   // weight x d(u)/d(axial DOF)
    double ea_offset, m_eg, twist;
    // [v'', w'', v', w', phi] = constant + rows p.
    Eigen::Matrix<double, 5, 1> constant;
    Eigen::Matrix<double, 5, Eigen::Dynamic> rows;
  };
  const BladeModel* blade_ = nullptr;
  // value = constant + linear p + p^T Q_a p / 2 at omega_ratio 1; the centrifugal parts
  // (inertial) scale with omega_ratio^2. quadratic_ stacks the symmetric Q_a of the axial DOFs
  // a = 0, 1, ... (rows a m .. a m + m - 1, m the basis size).
  Eigen::VectorXd constant_, constant_inertial_;
  Eigen::MatrixXd linear_, linear_inertial_, quadratic_;
  std::vector<OffsetPoint> offsets_;
};

struct StructuralForces {
  Eigen::VectorXd force;       // S(q, q', q'')
  Eigen::MatrixXd stiffness;   // dS/dq   (empty unless requested)
  Eigen::MatrixXd gyroscopic;  // dS/dq'  (empty unless requested)
  Eigen::MatrixXd mass;        // dS/dq'' (empty unless requested)
};

class BladeModel {
 public:
  // Builds the mesh of `elements` equal elements from the root offset to the tip.
  // Throws InputError (source "rotor") when elements < 1.
  BladeModel(const model::RotorSpec& rotor, int elements);
  explicit BladeModel(const model::RotorSpec& rotor) : BladeModel(rotor, rotor.analysis.elements) {}

  Eigen::Index dofCount() const { return static_cast<Eigen::Index>(free_kind_.size()); }
  DofKind dofKind(Eigen::Index i) const { return free_kind_[static_cast<std::size_t>(i)]; }
  int elementCount() const { return elements_; }
  const model::RotorSpec& rotor() const { return rotor_; }
  // Element end positions x_0 = root offset, ..., x_Ne = 1.
  const std::vector<double>& nodes() const { return nodes_; }

  // S(q, q', q'') and, when `tangents` is set, K, C and M at that state.
  StructuralForces evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd, const BladeKinematics& kin,
                            bool tangents) const;

  // The axial components of S(q, 0, 0) (the axial free DOFs in DOF order), without the other
  // components' work: what a quasi-static axial condensation needs.
  Eigen::VectorXd axialForce(const Eigen::VectorXd& q, const BladeKinematics& kin) const;
  // axialForce along the trajectory through q with rates q', q'' (the pitch rates of `kin`
  // included), by second-order jets: what the rates of a quasi-static axial condensation need.
  AxialForceRates axialForceRates(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd, const BladeKinematics& kin) const;

  // axialForceRates on q = q0 + B p (ReducedAxialForce). Throws std::invalid_argument unless q0
  // and B have dofCount() rows.
  ReducedAxialForce reducedAxialForce(const Eigen::VectorXd& q0,
                                      const Eigen::MatrixXd& basis) const;

  // The static equilibrium S(q0, 0, 0) = 0 under rotation alone (axial stretch, and the
  // precone deflection); Newton-Raphson to a relative change of 1e-12. Throws std::runtime_error
  // when it does not converge.
  Eigen::VectorXd staticEquilibrium(const BladeKinematics& kin) const;

  // The displacements at station x (root offset <= x <= 1) for the state q.
  SectionDisplacement displacementAt(const Eigen::VectorXd& q, double x) const;

  // The linear map from the free DOFs to the point variables [u, v, w, v', w', phi] at x.
  Eigen::Matrix<double, 6, Eigen::Dynamic> pointMap(double x) const;

  // The inertial (d'Alembert) loads of the whole blade for force summation: the force
  // -int rho a dA dx and its moment about the hub centre (the origin of the blade frame),
  // in the preconed blade frame [x out, y lead, z up], model units. The torsional inertia of the
  // section enters the moment about x; bending rotary inertia follows analysis.rotary_inertia.
  loads::LoadVector inertialLoads(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd, const BladeKinematics& kin) const;

 private:
  // Global (constrained included) index of each element-local DOF.
  std::array<int, 15> elementDofs(int element) const;
  // The element holding station x and the local coordinate there.
  std::pair<int, double> locate(double x) const;
  // The element's DOF values gathered from a free-DOF vector (zero where constrained).
  Eigen::Matrix<double, 15, 1> gather(const Eigen::VectorXd& q, int element) const;
  Eigen::Vector3d omegaVector(const BladeKinematics& kin) const;
  // axialForce for any scalar of dual.hpp (double, Jet<double>), pitch as that scalar.
  template <typename S>
  std::vector<S> axialForceOf(const std::vector<S>& q, const S& pitch,
                              const BladeKinematics& kin) const;

  friend class ReducedAxialForce;

  model::RotorSpec rotor_;
  int elements_;
  std::vector<double> nodes_;
  std::vector<int> free_index_;     // global DOF -> free DOF, or -1 when constrained
  std::vector<DofKind> free_kind_;  // kind of each free DOF
  std::shared_ptr<const detail::BladeQuadrature> quadrature_;  // immutable, shared by copies
};

}  // namespace rotorstudio::structure

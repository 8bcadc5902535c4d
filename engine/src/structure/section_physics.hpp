#pragma once
// The beam's physics at one spanwise point, templated on the scalar so that the same code gives
// forces (double) and their exact tangents (Dual<N>).
//
// Kinematics (Hodges & Dowell 1974, NASA TN D-7818, moderate deflections): the elastic axis
// moves to r0 = (x + u, v, w) in the rotating blade frame (x out, y to the leading edge, z up);
// the deformed section's chordwise and normal unit vectors, to second order in the slopes, are
//   e_eta  = (-v' c - w' s,  c (1 - v'^2/2) - v' w' s,  s (1 - w'^2/2)),
//   e_zeta = ( v' s - w' c, -s (1 - v'^2/2) - v' w' c,  c (1 - w'^2/2)),
// with c, s = cos, sin(theta + phi) (the kinematic twist correction, an integral of v'' w', is
// neglected). A material point sits at r0 + eta e_eta + zeta e_zeta.
//
// Elastic energy per length (same reference):
//   E = EA eps^2/2 + EIz k_eta^2/2 + EIy k_zeta^2/2 + GJ phi'^2/2,
//   eps = u' + (v'^2 + w'^2)/2 - e_A k_eta,  k_eta = v'' c + w'' s,  k_zeta = -v'' s + w'' c.
// Inertia by virtual work: the generalised inertial force of point variable s_k is
//   f_k = int rho a . dr/ds_k dA,  a = r'' + 2 Omega x r' + Omega x (Omega x r)
// (rotating frame, constant Omega), integrated over the section with m, m e_g, m k_m2^2 and
// m k_m1^2 (products of inertia zero). This holds every second-order inertial term: centrifugal
// stiffening through the axial stretch, lag softening, the torsion propeller moment, Coriolis.
// The rotary inertia of the section in bending (the k_m^2 terms moved by the slopes v', w') is
// of higher order in the Hodges-Dowell ordering and is neglected unless `rotary_inertia` is set:
// the k_m^2 terms then see the section rotated by theta + phi about x only, which keeps the
// formulation variational (symmetric tangents) and leaves them in the torsion equation alone.
#include <array>

#include "dual.hpp"

namespace rotorstudio::structure::detail {

struct SectionStiffness {
  double EA, EIy, EIz, GJ, tension_offset;
};

struct SectionInertia {
  double m, m_eg, m_km1_sq, m_km2_sq;  // m, m e_g, m k_m1^2, m k_m2^2
};

template <typename S>
using Vec3 = std::array<S, 3>;

// dE/dg for the strain variables g = [u', v', w', v'', w'', phi, phi'], given the cosine c and
// sine s of the section angle theta + phi (theta the pretwist plus control pitch).
template <typename S>
std::array<S, 7> elasticGradient(const std::array<S, 7>& g, const S& c, const S& s,
                                 const SectionStiffness& k) {
  const S& u1 = g[0];
  const S& v1 = g[1];
  const S& w1 = g[2];
  const S& v2 = g[3];
  const S& w2 = g[4];
  const S k_eta = v2 * c + w2 * s;
  const S k_zeta = w2 * c - v2 * s;
  const S eps = u1 + 0.5 * (v1 * v1 + w1 * w1) - k.tension_offset * k_eta;
  const S N = k.EA * eps;
  const S M_eta = k.EIz * k_eta - k.tension_offset * N;
  const S M_zeta = k.EIy * k_zeta;
  return {N,
          N * v1,
          N * w1,
          M_eta * c - M_zeta * s,
          M_eta * s + M_zeta * c,
          M_eta * k_zeta - M_zeta * k_eta,
          k.GJ * g[6]};
}

// The same at section pitch theta (its angle's trigonometry taken here, with its derivatives for
// a Dual g).
template <typename S>
std::array<S, 7> elasticGradient(const std::array<S, 7>& g, double theta,
                                 const SectionStiffness& k) {
  const S angle = g[5] + theta;
  return elasticGradient(g, cos(angle), sin(angle), k);
}

template <typename S>
ROTORSTUDIO_ALWAYS_INLINE S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Vec3<S> cross(const std::array<double, 3>& w, const Vec3<S>& p) {
  return {w[1] * p[2] - w[2] * p[1], w[2] * p[0] - w[0] * p[2], w[0] * p[1] - w[1] * p[0]};
}

template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Vec3<S> cross3(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Acceleration in the rotating frame of a point (or unit vector) given as a vector of jets.
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Vec3<S> acceleration(const Vec3<Jet<S>>& p,
                                               const std::array<double, 3>& omega) {
  const Vec3<S> d1{p[0].d1, p[1].d1, p[2].d1};
  const Vec3<S> v{p[0].v, p[1].v, p[2].v};
  const Vec3<S> cor = cross(omega, d1);
  const Vec3<S> cen = cross(omega, cross(omega, v));
  return {p[0].d2 + 2.0 * cor[0] + cen[0], p[1].d2 + 2.0 * cor[1] + cen[1],
          p[2].d2 + 2.0 * cor[2] + cen[2]};
}

// The section's unit vectors e_eta, e_zeta (see the header comment) for the slopes v', w' and
// the cosine and sine of theta + phi; templated so values, jets and duals pass through.
template <typename T>
struct SectionVectors {
  Vec3<T> eta, zeta;
};

template <typename T>
ROTORSTUDIO_ALWAYS_INLINE SectionVectors<T> sectionVectors(const T& v1, const T& w1, const T& c,
                                                           const T& s) {
  const T cv = 1.0 - 0.5 * (v1 * v1), cw = 1.0 - 0.5 * (w1 * w1), vw = v1 * w1;
  return {{-(v1 * c) - w1 * s, c * cv - vw * s, s * cw},
          {v1 * s - w1 * c, -(s * cv) - vw * c, c * cw}};
}

// The section vectors' values and their virtual displacements for [v', w', phi]: the
// derivatives with respect to the slopes, and d/dangle (eta -> zeta, zeta -> -eta).
template <typename S>
struct TriadVariations {
  Vec3<S> eta, zeta;
  std::array<Vec3<S>, 3> d_eta, d_zeta;
};

template <typename S>
ROTORSTUDIO_ALWAYS_INLINE TriadVariations<S> variations(const S& v1, const S& w1, const S& c,
                                                        const S& s, const SectionVectors<S>& e) {
  TriadVariations<S> out;
  out.eta = e.eta;
  out.zeta = e.zeta;
  const Vec3<S> minus_eta{-e.eta[0], -e.eta[1], -e.eta[2]};
  out.d_eta = {Vec3<S>{-c, -(c * v1) - w1 * s, S{}}, Vec3<S>{-s, -(v1 * s), -(s * w1)}, e.zeta};
  out.d_zeta = {Vec3<S>{s, s * v1 - w1 * c, S{}}, Vec3<S>{-c, -(v1 * c), -(c * w1)}, minus_eta};
  return out;
}

// The section's moving frame and the accelerations of its points, shared by the virtual-work
// forces and the force-summation loads: r0, the two triads' values and virtual displacements
// (the k_m^2 one without slopes unless rotary inertia is on), with a0, a_eta and the gyration
// triad's accelerations. Only e_eta and the gyration vectors are needed as jets. With them the
// cosine and sine of the section angle theta + phi (what the elastic gradient needs too).
template <typename S>
struct SectionMotion {
  Vec3<Jet<S>> r0;
  TriadVariations<S> triad, gyration;
  Vec3<S> a0, a_eta, g_eta, g_zeta;
  S cosine, sine;
};

template <typename S>
SectionMotion<S> sectionMotion(const std::array<Jet<S>, 6>& s, const Jet<double>& theta, double x,
                               const std::array<double, 3>& omega, bool rotary_inertia) {
  const Jet<S> angle{s[5].v + theta.v, s[5].d1 + theta.d1, s[5].d2 + theta.d2};
  const auto [sine, cosine] = sinCos(angle);
  const auto value = [](const Vec3<Jet<S>>& p) { return Vec3<S>{p[0].v, p[1].v, p[2].v}; };
  SectionMotion<S> m;
  m.cosine = cosine.v;
  m.sine = sine.v;
  m.r0 = {s[0] + x, s[1], s[2]};
  m.a0 = acceleration(m.r0, omega);
  const SectionVectors<Jet<S>> e = sectionVectors(s[3], s[4], cosine, sine);
  m.triad = variations(s[3].v, s[4].v, cosine.v, sine.v, {value(e.eta), value(e.zeta)});
  m.a_eta = acceleration(e.eta, omega);
  if (rotary_inertia) {
    m.gyration = m.triad;
    m.g_eta = m.a_eta;
    m.g_zeta = acceleration(e.zeta, omega);
  } else {
    const SectionVectors<Jet<S>> g{{Jet<S>{}, cosine, sine}, {Jet<S>{}, -sine, cosine}};
    m.gyration = variations(S{}, S{}, cosine.v, sine.v, {value(g.eta), value(g.zeta)});
    m.g_eta = acceleration(g.eta, omega);
    m.g_zeta = acceleration(g.zeta, omega);
  }
  return m;
}

// The generalised inertial forces f_k of the point variables s = [u, v, w, v', w', phi] in the
// section's frame `m` (sectionMotion).
template <typename S>
std::array<S, 6> inertialForce(const SectionMotion<S>& m, const SectionInertia& in,
                               bool rotary_inertia) {
  const TriadVariations<S>& dt = m.triad;
  const TriadVariations<S>& dg = m.gyration;
  // Without rotary inertia the k_m^2 triad does not move with the slopes.
  const std::size_t first_gyration = rotary_inertia ? 0 : 2;

  std::array<S, 6> f;
  for (std::size_t k = 0; k < 3; ++k) {  // u, v, w: dr/ds_k is the unit vector k
    f[k] = in.m * m.a0[k] + in.m_eg * m.a_eta[k];
  }
  for (std::size_t k = 0; k < 3; ++k) {  // v', w', phi: only the section vectors move
    f[3 + k] = in.m_eg * dot(m.a0, dt.d_eta[k]);
    if (k >= first_gyration) {
      f[3 + k] = f[3 + k] + in.m_km2_sq * dot(m.g_eta, dg.d_eta[k]) +
                 in.m_km1_sq * dot(m.g_zeta, dg.d_zeta[k]);
    }
  }
  return f;
}

// d f / d s'' of inertialForce (6 x 6, row k the force of variable k): the inertial force is
// affine in the accelerations, the coefficient the section's generalised mass
// M_kl = int rho dr/ds_k . dr/ds_l dA. In terms of the frame `m` (sectionMotion at the state,
// its values taken when it carries derivative lanes):
// a0 moves with u'', v'', w'' by the unit vectors, a_eta with the slopes' and the twist's
// accelerations by the triad's variations, the gyration triad's accelerations by its own (all
// three with rotary inertia, the twist's alone without), so
//   M_kl = m delta_kl,  M_k,3+j = M_3+j,k = m e_g d_eta[j][k]             (k < 3),
//   M_3+i,3+j = m k_m2^2 dg_eta[i] . dg_eta[j] + m k_m1^2 dg_zeta[i] . dg_zeta[j]
//                                                (both i, j moving the gyration triad, else 0).
template <typename S>
std::array<std::array<double, 6>, 6> sectionMass(const SectionMotion<S>& m,
                                                 const SectionInertia& in, bool rotary_inertia) {
  const std::size_t first_gyration = rotary_inertia ? 0 : 2;
  const auto value = [](const Vec3<S>& a) {
    return Vec3<double>{valueOf(a[0]), valueOf(a[1]), valueOf(a[2])};
  };
  std::array<std::array<double, 6>, 6> mass{};
  for (std::size_t k = 0; k < 3; ++k) {
    mass[k][k] = in.m;
    for (std::size_t j = 0; j < 3; ++j)
      mass[k][3 + j] = mass[3 + j][k] = in.m_eg * valueOf(m.triad.d_eta[j][k]);
  }
  for (std::size_t i = first_gyration; i < 3; ++i) {
    for (std::size_t j = first_gyration; j < 3; ++j)
      mass[3 + i][3 + j] =
          in.m_km2_sq * dot(value(m.gyration.d_eta[i]), value(m.gyration.d_eta[j])) +
          in.m_km1_sq * dot(value(m.gyration.d_zeta[i]), value(m.gyration.d_zeta[j]));
  }
  return mass;
}

// d f / ds_l and d f / ds'_l of inertialForce for the translations l = u, v, w (6 x 3 each, row
// k the force of variable k): they move only a0, by Omega x (Omega x e_l) and 2 Omega x e_l (the
// section's triads do not depend on them), so
//   d f_k / ds_l = m [Omega x (Omega x e_l)]_k,  d f_3+j / ds_l = m e_g Omega x (Omega x e_l) .
//   d_eta[j]
// and the same with 2 Omega x e_l for ds'_l.
struct TranslationTangents {
  std::array<std::array<double, 3>, 6> ds, dsd;
};

template <typename S>
TranslationTangents translationTangents(const SectionMotion<S>& m, const SectionInertia& in,
                                        const std::array<double, 3>& omega) {
  TranslationTangents out{};
  for (std::size_t l = 0; l < 3; ++l) {
    Vec3<double> e{};
    e[l] = 1.0;
    const Vec3<double> position = cross(omega, cross(omega, e)), rate = cross(omega, e);
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3<S>& d = m.triad.d_eta[k];
      const Vec3<double> d_eta{valueOf(d[0]), valueOf(d[1]), valueOf(d[2])};
      out.ds[k][l] = in.m * position[k];
      out.dsd[k][l] = 2.0 * in.m * rate[k];
      out.ds[3 + k][l] = in.m_eg * dot(position, d_eta);
      out.dsd[3 + k][l] = 2.0 * in.m_eg * dot(rate, d_eta);
    }
  }
  return out;
}

// The inertial force and moment per length of the section for force summation (the quantities
// whose negatives are the d'Alembert loads): force = m a_0 + m e_g a_eta acting at `point`
// (the elastic axis), and the moment about the elastic axis of the offset centre of mass and of
// the section's gyration (k_m^2 terms), in the blade frame.
struct SectionAcceleration {
  std::array<double, 3> force, point, moment;
};

inline SectionAcceleration sectionAcceleration(const std::array<Jet<double>, 6>& s,
                                               const Jet<double>& theta, double x,
                                               const SectionInertia& in,
                                               const std::array<double, 3>& omega,
                                               bool rotary_inertia) {
  const SectionMotion<double> m = sectionMotion(s, theta, x, omega, rotary_inertia);
  const Vec3<double>& eta = m.triad.eta;
  const Vec3<double>& ge = m.gyration.eta;
  const Vec3<double>& gz = m.gyration.zeta;
  const Vec3<double>& a0 = m.a0;
  const Vec3<double>& g_eta = m.g_eta;
  const Vec3<double>& g_zeta = m.g_zeta;
  SectionAcceleration out;
  for (std::size_t k = 0; k < 3; ++k) {
    out.force[k] = in.m * a0[k] + in.m_eg * m.a_eta[k];
  }
  out.point = {m.r0[0].v, m.r0[1].v, m.r0[2].v};
  // Moment about the elastic axis: e_g e_eta x m a_0, plus the gyration terms
  // int rho (eta e_eta + zeta e_zeta) x a over the section.
  const Vec3<double> offset = cross3(eta, a0);
  const Vec3<double> spin_eta = cross3(ge, g_eta), spin_zeta = cross3(gz, g_zeta);
  for (std::size_t k = 0; k < 3; ++k) {
    out.moment[k] = in.m_eg * offset[k] + in.m_km2_sq * spin_eta[k] + in.m_km1_sq * spin_zeta[k];
  }
  return out;
}

}  // namespace rotorstudio::structure::detail

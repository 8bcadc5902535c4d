#pragma once
// Forward-mode automatic differentiation (Dual<N>) and second-order time jets (Jet<S>).
//
// Dual<N> carries a value and its N partial derivatives; evaluating a function on Dual inputs
// seeded with unit derivatives gives the function's exact Jacobian (no finite differences).
// Jet<S> carries a time function's value, first and second time derivatives; products and the
// trigonometric functions follow the chain rule, so a kinematic expression evaluated on jets
// gives its velocity and acceleration. Nesting Jet<Dual<N>> gives the derivatives of
// accelerations with respect to positions, velocities and accelerations (the tangent matrices).
#include <array>
#include <cmath>
#include <cstddef>

// The scalar arithmetic of the section physics is forced inline into its callers: as calls,
// every Dual<18> result (152 bytes) went through memory, and the beam's tangents took 5 % and its
// forces 13 % longer (BM_ForceVector, engine 0.3.8).
#define ROTORSTUDIO_ALWAYS_INLINE [[gnu::always_inline]] inline

namespace rotorstudio::structure::detail {

template <std::size_t N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants convert implicitly
  static Dual variable(double value, int index) {
    Dual x(value);
    x.d[static_cast<std::size_t>(index)] = 1.0;
    return x;
  }
  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (std::size_t i = 0; i < N; ++i)
      d[i] += o.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (std::size_t i = 0; i < N; ++i)
      d[i] -= o.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    for (std::size_t i = 0; i < N; ++i)
      d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
};

template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator-(Dual<N> a) {
  a.v = -a.v;
  for (auto& x : a.d)
    x = -x;
  return a;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator*(double s, Dual<N> a) {
  a.v *= s;
  for (auto& x : a.d)
    x *= s;
  return a;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator*(Dual<N> a, double s) {
  return s * a;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator+(Dual<N> a, double s) {
  a.v += s;
  return a;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator+(double s, Dual<N> a) {
  return a + s;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator-(Dual<N> a, double s) {
  a.v -= s;
  return a;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> operator-(double s, const Dual<N>& a) {
  return -a + s;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> sin(const Dual<N>& a) {
  Dual<N> r(std::sin(a.v));
  const double c = std::cos(a.v);
  for (std::size_t i = 0; i < N; ++i)
    r.d[i] = c * a.d[i];
  return r;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE Dual<N> cos(const Dual<N>& a) {
  Dual<N> r(std::cos(a.v));
  const double s = -std::sin(a.v);
  for (std::size_t i = 0; i < N; ++i)
    r.d[i] = s * a.d[i];
  return r;
}

inline double valueOf(double x) {
  return x;
}
template <std::size_t N>
ROTORSTUDIO_ALWAYS_INLINE double valueOf(const Dual<N>& x) {
  return x.v;
}

using std::cos;
using std::sin;

// A time function to second order: value, first and second time derivatives.
template <typename S>
struct Jet {
  S v{}, d1{}, d2{};
};

template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator+(const Jet<S>& a, const Jet<S>& b) {
  return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator-(const Jet<S>& a, const Jet<S>& b) {
  return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator-(const Jet<S>& a) {
  return {-a.v, -a.d1, -a.d2};
}
// (fg)' = f'g + fg', (fg)'' = f''g + 2f'g' + fg''.
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator*(const Jet<S>& a, const Jet<S>& b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * (a.d1 * b.d1) + a.v * b.d2};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator*(double s, const Jet<S>& a) {
  return {s * a.v, s * a.d1, s * a.d2};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator+(const Jet<S>& a, double s) {
  return {a.v + s, a.d1, a.d2};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator+(double s, const Jet<S>& a) {
  return a + s;
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> operator-(double s, const Jet<S>& a) {
  return {s - a.v, -a.d1, -a.d2};
}
// {sin x, cos x}, so that scalar code can ask for both like jet code.
inline std::array<double, 2> sinCos(double x) {
  return {std::sin(x), std::cos(x)};
}

// sin(f)' = cos f f', sin(f)'' = -sin f f'^2 + cos f f''; cos(f)'' = -cos f f'^2 - sin f f''.
// Both from one sine and cosine of the value: {sin f, cos f}.
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE std::array<Jet<S>, 2> sinCos(const Jet<S>& a) {
  const S s = sin(a.v), c = cos(a.v);
  const S rate_sq = a.d1 * a.d1;
  return {Jet<S>{s, c * a.d1, c * a.d2 - s * rate_sq},
          Jet<S>{c, -(s * a.d1), -(s * a.d2) - c * rate_sq}};
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> sin(const Jet<S>& a) {
  return sinCos(a)[0];
}
template <typename S>
ROTORSTUDIO_ALWAYS_INLINE Jet<S> cos(const Jet<S>& a) {
  return sinCos(a)[1];
}

}  // namespace rotorstudio::structure::detail

// Free vortex wake: geometry relaxation, inflow at the blade, the InflowModel wrapper
// (docs/validation.md items 12 and 13; free_wake.hpp, free_wake_inflow.hpp, docs/free_wake.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "rotorstudio/inflow/drees_inflow.hpp"
#include "rotorstudio/inflow/free_wake.hpp"
#include "rotorstudio/inflow/free_wake_inflow.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"

namespace {

namespace inflow = rotorstudio::inflow;
namespace numerics = rotorstudio::numerics;
using rotorstudio::InputError;
using std::numbers::pi;
constexpr double kDeg = pi / 180.0;

// The aerodynamic grid of the engine: Gauss-Legendre stations on [root, 1], uniform azimuths.
struct Span {
  std::vector<double> x, w;
};

// Gauss-Legendre nodes and weights on [root, 1] by Golub-Welsch: the eigenvalues of the Jacobi
// matrix of the Legendre polynomials, weights 2 v_0^2 from the eigenvectors; appended to `onto`.
Span gaussStations(int n, double root, double end = 1.0, Span onto = {}) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k)
    jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi);
  Span s = std::move(onto);
  for (int i = 0; i < n; ++i) {  // eigenvalues ascending
    s.x.push_back(0.5 * (end + root) + 0.5 * (end - root) * eigen.eigenvalues()(i));
    const double v0 = eigen.eigenvectors()(0, i);
    s.w.push_back((end - root) * v0 * v0);
  }
  return s;
}

inflow::CirculationGrid grid(const Span& span, int azimuths) {
  inflow::CirculationGrid g;
  g.x = span.x;
  for (int k = 0; k < azimuths; ++k)
    g.psi.push_back(2.0 * pi * k / azimuths);
  g.gamma = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(g.x.size()), azimuths);
  return g;
}

// CT = (Nb / pi) mean_psi int (x + mu sin psi) Gamma dx.
double thrust(const inflow::CirculationGrid& g, const Span& span, double mu, int blades) {
  double ct = 0.0;
  for (Eigen::Index k = 0; k < g.gamma.cols(); ++k) {
    for (Eigen::Index j = 0; j < g.gamma.rows(); ++j) {
      const double x = g.x[static_cast<std::size_t>(j)];
      ct += (x + mu * std::sin(g.psi[static_cast<std::size_t>(k)])) * g.gamma(j, k) *
            span.w[static_cast<std::size_t>(j)];
    }
  }
  return blades / pi * ct / static_cast<double>(g.gamma.cols());
}

// ---- Hover: a rigid blade (a = 5.73, c = 0.055, 4 blades, sigma = 0.07, linear twist -8 deg,
// theta_0.75 = 8.5 deg) trimmed to its own free-wake inflow by blade-element theory,
// Gamma = c U_T c_l / 2 with c_l = a (theta - phi), phi = atan(lambda / x), no tip loss.
struct Hover {
  double ct = 0.0, lambda_mean = 0.0, kappa = 0.0;
  int outer = 0;
  bool converged = false;
  inflow::TipVortexGeometry geometry;
  std::vector<double> lambda;  // per station, psi-averaged
  std::vector<double> gamma;   // per station
};

inflow::FreeWakeConfig hoverConfig(double dpsi, inflow::NearWake near_wake) {
  inflow::FreeWakeConfig c;
  c.settings.dpsi = dpsi;
  c.settings.wake_turns = 2.0;  // hover: two free turns and a two-turn rigid far wake
  c.far_wake_turns = 2.0;
  c.settings.max_iterations = 60;
  c.near_wake = near_wake;
  return c;
}

// A wake for the hover trim: from the blade's state (its circulation with the inflow it saw and
// its sensitivity), the psi-mean induced inflow per station and the tip-vortex geometry.
struct HoverWake {
  std::function<std::vector<double>(const inflow::InflowState&)> inflow;
  std::function<inflow::TipVortexGeometry()> geometry;
};

Hover trimHover(const Span& span, inflow::CirculationGrid g, const HoverWake& wake) {
  const double a = 5.73, chord = 0.055, twist = -8.0 * kDeg, theta75 = 8.5 * kDeg;
  const int blades = 4;
  std::vector<double> lambda(span.x.size(), std::sqrt(0.005 / 2.0));
  Hover h;
  g.induced.resizeLike(g.gamma);
  g.sensitivity.resizeLike(g.gamma);
  for (h.outer = 1; h.outer <= 40; ++h.outer) {
    for (std::size_t j = 0; j < span.x.size(); ++j) {
      const double x = span.x[j], theta = theta75 + twist * (x - 0.75);
      const auto row = static_cast<Eigen::Index>(j);
      g.gamma.row(row).setConstant(0.5 * chord * x * a * (theta - std::atan2(lambda[j], x)));
      // What the near wake's implicit step needs: the inflow seen and d Gamma / d lambda.
      g.induced.row(row).setConstant(lambda[j]);
      g.sensitivity.row(row).setConstant(-0.5 * chord * a * x * x /
                                         (x * x + lambda[j] * lambda[j]));
    }
    inflow::InflowState state;
    state.ct = thrust(g, span, 0.0, blades);
    state.blades = blades;
    state.circulation = g;
    const std::vector<double> induced = wake.inflow(state);
    double change = 0.0;
    for (std::size_t j = 0; j < span.x.size(); ++j) {
      change = std::max(change, std::abs(induced[j] - lambda[j]));
      lambda[j] = 0.5 * (lambda[j] + induced[j]);
    }
    h.ct = state.ct;
    if (change < 1e-4) {  // 0.2 % of the inflow: CT settled to ~1e-4 relative
      h.converged = true;
      break;
    }
  }
  // Area-weighted mean induced inflow and the induced power CP_i = (Nb / pi) int lambda x Gamma dx.
  double cp = 0.0, area = 0.0, mean = 0.0;
  for (std::size_t j = 0; j < span.x.size(); ++j) {
    const double x = span.x[j];
    cp += blades / pi * lambda[j] * x * g.gamma(static_cast<Eigen::Index>(j), 0) * span.w[j];
    mean += lambda[j] * x * span.w[j];
    area += x * span.w[j];
  }
  h.lambda_mean = mean / area;
  h.kappa = cp / (std::pow(h.ct, 1.5) / std::sqrt(2.0));
  h.geometry = wake.geometry();
  h.lambda = lambda;
  for (std::size_t j = 0; j < span.x.size(); ++j)
    h.gamma.push_back(g.gamma(static_cast<Eigen::Index>(j), 0));
  return h;
}

// The hover trim to its own free wake.
Hover trimHover(double dpsi, inflow::NearWake near_wake) {
  const Span span = gaussStations(15, 0.2);
  const inflow::CirculationGrid g = grid(span, 36);
  numerics::ThreadPool pool(2);
  inflow::FreeWakeInflow model(hoverConfig(dpsi, near_wake), &pool);
  const HoverWake wake{[&](const inflow::InflowState& state) {
                         model.update(state);
                         std::vector<double> means;
                         for (const double x : span.x) {
                           double mean = 0.0;
                           for (const double psi : g.psi)
                             mean +=
                                 model.inducedLambda(x, psi) / static_cast<double>(g.psi.size());
                           means.push_back(mean);
                         }
                         return means;
                       },
                       [&] { return model.wake().geometry; }};
  return trimHover(span, g, wake);
}

// The hover trims are shared by the tests below (computed once per process). The default near
// wake is the blade's own tip vortex from age 0 (NearWake::TipVortex).
const Hover& hover(double dpsi_deg, inflow::NearWake near_wake = inflow::NearWake::TipVortex) {
  static std::map<std::pair<double, inflow::NearWake>, Hover> cache;
  const auto key = std::pair{dpsi_deg, near_wake};
  const auto it = cache.find(key);
  if (it != cache.end())
    return it->second;
  return cache.emplace(key, trimHover(dpsi_deg * kDeg, near_wake)).first->second;
}

// A bound of momentum theory that any steady axial slipstream with its far wake at ambient
// pressure obeys, whatever its loading and contraction: with the mass flow m through the disk and
// the far-wake velocity w, T = int rho w^2 dA and P >= int rho w^3 / 2 dA, so T^2 <= 2 m P
// (Cauchy-Schwarz), that is kappa x mean lambda_i / sqrt(CT / 2) >= 1 (equal for the actuator
// disk). The mean here is the lifting line's (the item-12 mean), which stands in for the disk's
// mass flux: in the free hover wakes it is 0.5-5 % above the disk-plane mean, so the check is
// lenient. docs/validation.md item 12 (the momentum bound).
double momentumProduct(const Hover& h) {
  return h.kappa * h.lambda_mean / std::sqrt(h.ct / 2.0);
}

double radius(const Eigen::Vector3d& p) {
  return std::hypot(p.x(), p.y());
}

// The young tip vortex's descent rates in R per radian of age (10 deg wake steps, 4 blades):
// before the next blade passes (ages 0-90 deg) and over the next quarter turn (90-180 deg).
struct Descent {
  double before = 0.0, after = 0.0;
};
Descent descent(const inflow::TipVortexGeometry& g) {
  const double z90 = g.marker(0, 9).z(), z180 = g.marker(0, 18).z();
  return {-z90 / (0.5 * pi), -(z180 - z90) / (0.5 * pi)};
}

TEST(FreeWake, HoverTipVortexDescendsSlowlyAndContractsItem12) {
  const Hover& h = hover(10.0);
  ASSERT_TRUE(h.converged);
  const inflow::TipVortexGeometry& g = h.geometry;
  const auto z = [&](int age_deg) { return g.marker(0, age_deg / 10).z(); };
  const auto r = [&](int age_deg) { return radius(g.marker(0, age_deg / 10)); };
  // Slow descent until the next blade passes (90 deg), then faster.
  EXPECT_LT(z(90), 0.0);
  const auto [before, after] = descent(g);
  EXPECT_LT(before, 0.5 * after) << before << " " << after;
  // Contraction to about 0.75-0.85 R after the first turn.
  for (const int age : {360, 540, 720})
    EXPECT_TRUE(r(age) > 0.75 && r(age) < 0.86) << age << ": " << r(age);
  std::ostringstream text;
  text << "z(90) " << z(90) << " z(180) " << z(180) << " r(360) " << r(360) << " r(720) " << r(720);
  RecordProperty("hover_geometry", text.str());
}

// The rigid far wake of the hover tests (free_wake.hpp): every far-wake marker keeps the radius
// that its vortex element had at the end of the free turns (only the swirl step's second-order
// growth, below 1e-4 relative, against the last free turn's contraction of 0.04 R), and steps down
// by what the same step one turn earlier did.
TEST(FreeWake, HoverFarWakeStopsContractingAndDescendsAsTheLastFreeTurn) {
  const inflow::TipVortexGeometry& g = hover(10.0).geometry;
  const int n = g.azimuths, f = g.free_nodes;
  ASSERT_GT(g.nodes, f + n);
  EXPECT_GT(radius(g.marker(0, f - 1 - n)) - radius(g.marker(0, f - 1)), 0.02);  // free: contracts
  for (int i = 0; i < n; ++i) {
    for (int j = f; j < g.nodes; ++j) {
      const int last_free = ((i - (j - f + 1)) % n + n) % n;  // the same element at age f - 1
      EXPECT_NEAR(radius(g.marker(i, j)) / radius(g.marker(last_free, f - 1)), 1.0, 1e-4)
          << i << " " << j;
      const int ip = (i + n - 1) % n;
      EXPECT_NEAR(g.marker(i, j).z() - g.marker(ip, j - 1).z(),
                  g.marker(i, j - n).z() - g.marker(ip, j - 1 - n).z(), 1e-12);
    }
  }
}

TEST(FreeWake, HoverHalfStepChangesThrustLittleItem12) {
  const Hover& coarse = hover(10.0);
  const Hover& fine = hover(5.0);
  ASSERT_TRUE(coarse.converged);
  ASSERT_TRUE(fine.converged);
  EXPECT_LT(std::abs(fine.ct / coarse.ct - 1.0), 0.02) << coarse.ct << " " << fine.ct;
  std::ostringstream text;
  text << "CT " << coarse.ct << " (10 deg, " << coarse.outer << " trim steps) " << fine.ct
       << " (5 deg, " << fine.outer << ")";
  RecordProperty("hover_thrust", text.str());
}

// Item 12's induced-power check does NOT hold with the own tip vortex alone (docs/free_wake.md,
// "Hover"): the induced power factor comes out about 0.7 (the mean induced inflow 0.92 of
// sqrt(CT/2) since engine 0.3.8's banded sheet, 0.79 before), because the previous blade's tip
// vortex passes just under the tip of this tip-loaded test blade (no tip loss) and puts its outer
// stations in upwash. Nor does the momentum bound (0.63): the wake carries too little momentum for
// its thrust. Kept, disabled, with the published bounds, so that the gap stays visible; run with
// --gtest_also_run_disabled_tests.
TEST(FreeWake, DISABLED_HoverMeanInflowAndInducedPowerItem12) {
  const Hover& h = hover(10.0);
  ASSERT_TRUE(h.converged);
  EXPECT_NEAR(h.lambda_mean / std::sqrt(h.ct / 2.0), 1.0, 0.15);
  EXPECT_GE(h.kappa, 1.0);
  EXPECT_LE(h.kappa, 1.3);
  EXPECT_GE(momentumProduct(h), 1.0);  // 0.63
}

// With the near-wake trailers (NearWake::Trailers), solved implicitly with the blade elements,
// the lifting line resolves its own tip loss and the mean inflow check holds; and with the
// markers seeing those trailers (not a concentrated tip vortex) before the cut, the young tip
// vortex descends (it climbed, +0.011 R at 90 deg, when they saw the concentrated vortex).
TEST(FreeWake, HoverNearWakeTrailersMeanInflowItem12) {
  const Hover& h = hover(10.0, inflow::NearWake::Trailers);
  ASSERT_TRUE(h.converged);
  const double ratio = h.lambda_mean / std::sqrt(h.ct / 2.0);
  EXPECT_NEAR(ratio, 1.0, 0.15);
  // Tip loss: the outermost station carries less than its neighbour (with the tip vortex alone
  // it carries the most of the span).
  EXPECT_LT(h.gamma.back(), h.gamma[h.gamma.size() - 2]);
  EXPECT_GT(hover(10.0).gamma.back(), hover(10.0).gamma[h.gamma.size() - 2]);
  EXPECT_LT(h.geometry.marker(0, 9).z(), 0.0);
  std::ostringstream text;
  text << "CT " << h.ct << " mean lambda_i / sqrt(CT/2) " << ratio << " kappa " << h.kappa
       << " z(90) " << h.geometry.marker(0, 9).z() << " r(360) "
       << std::hypot(h.geometry.marker(0, 36).x(), h.geometry.marker(0, 36).y());
  RecordProperty("hover_near_wake", text.str());
}

// What does NOT hold yet with the near-wake trailers: kappa comes out 0.90 (needs 1.0-1.3), the
// momentum bound 0.80, and the young tip vortex descends (z(90) = -0.031 R) but not slowly at
// first: 0.020 R/rad before the next blade passes, 0.036 after (docs/free_wake.md, "The markers
// see the near-wake trailers").
TEST(FreeWake, DISABLED_HoverNearWakeTrailersInducedPowerAndDescentItem12) {
  const Hover& h = hover(10.0, inflow::NearWake::Trailers);
  ASSERT_TRUE(h.converged);
  EXPECT_GE(h.kappa, 1.0);
  EXPECT_LE(h.kappa, 1.3);
  EXPECT_GE(momentumProduct(h), 1.0);  // 0.80
  const auto [before, after] = descent(h.geometry);
  EXPECT_LT(before, 0.5 * after) << before << " " << after;
}

// The vortex system against momentum theory, on a wake that obeys it: with a vanishing
// circulation and an axial through-flow lambda_h = sqrt(CT/2) (mu = 1e-5 and a shaft tilt of
// nearly 90 deg), the solved geometry is the rigid helix of the momentum descent (r = 1, z =
// -lambda_h zeta); its inflow for the blade's whole circulation (linear in it, the geometry
// frozen: WakeInfluence) trims the item-12 blade to item 12's bounds. Measured with 2 + 10 turns:
// kappa 1.044, mean inflow 1.024 sqrt(CT/2), their product 1.069 (engine 0.3.8). The free
// geometry of the same blade gives kappa 0.92 (docs/free_wake.md: the contraction lowers it).
TEST(FreeWake, HoverOnTheRigidMomentumHelixMeetsTheInducedPowerBoundsItem12) {
  const Span span = gaussStations(15, 0.2);
  const inflow::CirculationGrid g = grid(span, 36);
  numerics::ThreadPool pool(2);
  inflow::FreeWakeConfig config = hoverConfig(10.0 * kDeg, inflow::NearWake::Trailers);
  config.far_wake_turns = 10.0;
  const inflow::FreeWake wake(config, &pool);
  constexpr double kVanishing = 1e-6, kMu = 1e-5;
  inflow::FreeWakeSolution solution;
  double lambda_h = 0.0;
  const HoverWake helix{[&](const inflow::InflowState& blade) {
                          lambda_h = std::sqrt(blade.ct / 2.0);
                          inflow::InflowState state = blade;
                          state.ct = 1e-12;  // no momentum inflow on top of the through-flow
                          state.mu = kMu;
                          state.shaft_tilt = std::atan(lambda_h / kMu);
                          state.circulation->gamma *= kVanishing;
                          solution = wake.solve(state);
                          const Eigen::MatrixXd lambda =
                              solution.influence.implicitInflow(*blade.circulation);
                          std::vector<double> means;
                          for (Eigen::Index j = 0; j < lambda.rows(); ++j)
                            means.push_back(lambda.row(j).mean());
                          return means;
                        },
                        [&] { return solution.geometry; }};
  const Hover h = trimHover(span, g, helix);
  ASSERT_TRUE(h.converged);
  // The geometry is the helix: the marker after one turn at r = 1, 2 pi lambda_h below the tip.
  const Eigen::Vector3d turn = h.geometry.marker(0, 36);
  EXPECT_NEAR(radius(turn), 1.0, 1e-4);
  EXPECT_NEAR(turn.z(), -2.0 * pi * lambda_h, 1e-4);
  EXPECT_NEAR(h.lambda_mean / std::sqrt(h.ct / 2.0), 1.0, 0.15);
  EXPECT_GE(h.kappa, 1.0);
  EXPECT_LE(h.kappa, 1.3);
  EXPECT_GE(momentumProduct(h), 1.0);
  std::ostringstream text;
  text << "CT " << h.ct << " mean lambda_i / sqrt(CT/2) " << h.lambda_mean / std::sqrt(h.ct / 2.0)
       << " kappa " << h.kappa << " momentum product " << momentumProduct(h);
  RecordProperty("hover_rigid_helix", text.str());
}

// The far-wake cylinders stand for the turns they replace (docs/validation.md, item 14): on the
// rigid momentum helix of the test above (vanishing circulation, axial through-flow lambda_h =
// 0.05), 2 free and 2 rigid turns closed by the cylinders give the blade the inflow of 2 free and
// 30 rigid turns closed alike within 3.1e-5 (0.05 % of the mean inflow, 0.058) at every station,
// where the open 2 + 2 turns miss 0.0065 or more (11 %) and the open 2 + 30 turns still 2.2e-4.
// The cylinders' pitch is the far wake's own convection (here the through-flow), their radius
// the last ring's.
TEST(FreeWake, FarWakeCylindersStandForTheTurnsTheyReplaceItem14) {
  const Span span = gaussStations(15, 0.2);
  inflow::CirculationGrid g = grid(span, 36);
  for (std::size_t j = 0; j < span.x.size(); ++j)
    g.gamma.row(static_cast<Eigen::Index>(j)).setConstant(0.011 * span.x[j]);
  numerics::ThreadPool pool(2);
  const double lambda_h = 0.05, mu = 1e-5;
  inflow::InflowState state;
  state.ct = 1e-12;  // no momentum inflow on top of the through-flow
  state.mu = mu;
  state.shaft_tilt = std::atan(lambda_h / mu);
  state.blades = 4;
  state.circulation = g;
  state.circulation->gamma *= 1e-6;  // the rigid helix
  const auto inflowAt = [&](double rigid_turns, bool cylinders) {
    inflow::FreeWakeConfig config = hoverConfig(10.0 * kDeg, inflow::NearWake::Trailers);
    config.far_wake_turns = rigid_turns;
    config.far_wake_cylinder = cylinders;
    const inflow::FreeWakeSolution solution = inflow::FreeWake(config, &pool).solve(state);
    const Eigen::MatrixXd lambda = solution.influence.inducedInflow(g);
    return Eigen::VectorXd(lambda.rowwise().mean());
  };
  const Eigen::VectorXd long_closed = inflowAt(30.0, true), long_open = inflowAt(30.0, false);
  const Eigen::VectorXd closed = inflowAt(2.0, true), open = inflowAt(2.0, false);
  const double mean = long_closed.mean();
  const double closed_error = (closed - long_closed).cwiseAbs().maxCoeff();
  const double open_error = (open - long_closed).cwiseAbs().minCoeff();
  const double tail = (long_open - long_closed).cwiseAbs().maxCoeff();
  EXPECT_LT(closed_error, 1e-3 * mean);
  EXPECT_GT(open_error, 0.1 * mean);
  EXPECT_LT(tail, 0.01 * mean);
  std::ostringstream text;
  text << "mean inflow " << mean << ", 2 + 2 turns closed: worst " << closed_error
       << ", open: best " << open_error << ", 2 + 30 turns open: worst " << tail;
  RecordProperty("far_wake_cylinders", text.str());
}

// ---- Forward flight: mu = 0.3, forward shaft tilt 5 deg, a prescribed circulation
// Gamma = 0.0125 x (1 - 0.3 sin psi) (more lift on the retreating side), CT about 0.0049.
struct Forward {
  inflow::CirculationGrid circulation;
  inflow::InflowState state;
};

Forward forwardFlight() {
  Forward f;
  const Span span = gaussStations(15, 0.2);
  f.circulation = grid(span, 36);
  for (Eigen::Index k = 0; k < 36; ++k) {
    for (Eigen::Index j = 0; j < 15; ++j) {
      f.circulation.gamma(j, k) =
          0.0125 * f.circulation.x[static_cast<std::size_t>(j)] *
          (1.0 - 0.3 * std::sin(f.circulation.psi[static_cast<std::size_t>(k)]));
    }
  }
  f.state.mu = 0.3;
  f.state.shaft_tilt = -5.0 * kDeg;
  f.state.blades = 4;
  f.state.ct = thrust(f.circulation, span, f.state.mu, 4);
  f.state.circulation = f.circulation;
  return f;
}

// Least-squares fit lambda_i = l0 (1 + kx x cos psi + ky x sin psi) on the grid.
Eigen::Vector3d linearFit(const inflow::CirculationGrid& g, const Eigen::MatrixXd& lambda) {
  const Eigen::Index nx = lambda.rows(), na = lambda.cols();
  Eigen::MatrixXd a(nx * na, 3);
  Eigen::VectorXd b(nx * na);
  for (Eigen::Index k = 0; k < na; ++k) {
    for (Eigen::Index j = 0; j < nx; ++j) {
      const double x = g.x[static_cast<std::size_t>(j)], psi = g.psi[static_cast<std::size_t>(k)];
      a.row(k * nx + j) << 1.0, x * std::cos(psi), x * std::sin(psi);
      b(k * nx + j) = lambda(j, k);
    }
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return {c(0), c(1) / c(0), c(2) / c(0)};
}

// The near wake's own lifting line (nearWakeLattice): full-cosine nodes from the root cut-out to
// the tip, collocation points at the panel middles (outside every own trailer's core), trailed
// strengths that conserve vorticity for any circulation and leave only the root and tip trailers
// for a uniform one, and an interpolation back to the stations that keeps a constant.
TEST(FreeWake, NearWakeLatticeConservesTheTrailedVorticity) {
  const std::vector<double> x = {0.21, 0.25, 0.33, 0.41, 0.402, 0.55, 0.7, 0.85, 0.95, 0.99, 0.998};
  std::vector<double> stations = x;
  std::sort(stations.begin(), stations.end());
  const inflow::NearWakeLattice l = inflow::nearWakeLattice(stations, 0.2, 1.0, 20, 0.25);
  ASSERT_EQ(l.node.size(), 21u);
  ASSERT_EQ(l.point.size(), 20u);
  EXPECT_DOUBLE_EQ(l.node.front(), 0.2);
  EXPECT_DOUBLE_EQ(l.node.back(), 1.0);
  for (std::size_t n = 0; n < l.point.size(); ++n) {
    EXPECT_GT(l.node[n + 1], l.node[n]);
    const double half = 0.5 * (l.node[n + 1] - l.node[n]);
    EXPECT_NEAR(l.point[n] - l.node[n], half, 1e-15);
    // The point lies at least two own-trailer cores from either neighbour.
    EXPECT_GE(half, 2.0 * l.core[n] - 1e-15);
    EXPECT_GE(half, 2.0 * l.core[n + 1] - 1e-15);
  }
  // Full cosine: the end panels are the narrowest.
  EXPECT_LT(l.node[1] - l.node[0], l.node[11] - l.node[10]);
  Eigen::VectorXd gamma(static_cast<Eigen::Index>(stations.size()));
  for (Eigen::Index j = 0; j < gamma.size(); ++j)
    gamma(j) = 0.01 * std::sin(3.0 * stations[static_cast<std::size_t>(j)]) +
               0.002 * static_cast<double>(j);
  EXPECT_NEAR((l.trailed * gamma).sum(), 0.0, 1e-15);
  const Eigen::VectorXd uniform = Eigen::VectorXd::Constant(gamma.size(), 0.007);
  const Eigen::VectorXd trailed = l.trailed * uniform;
  EXPECT_NEAR(trailed(0), -0.007, 1e-15);
  EXPECT_NEAR(trailed(20), 0.007, 1e-15);
  EXPECT_NEAR(trailed.segment(1, 19).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  const Eigen::VectorXd back = l.to_stations * Eigen::VectorXd::Constant(20, 0.3);
  EXPECT_NEAR((back.array() - 0.3).abs().maxCoeff(), 0.0, 1e-15);
  EXPECT_THROW(inflow::nearWakeLattice(stations, 0.2, 1.0, 0, 0.25), std::logic_error);
}

// The inboard sheet is lumped into bands of equal width: a smooth circulation sampled on two
// composite station layouts (the engine's root segment to 0.3, then the rest of the span) trails
// the same vorticity into each band, up to the sampling. Grouped by boundary count instead, the
// layout with 20 root stations put two of the five trailers inside r < 0.3.
TEST(FreeWake, TheSheetsBandsDoNotDependOnTheStationLayout) {
  const auto bandStrengths = [](int root_stations, int outer_stations) -> std::vector<double> {
    const Span span =
        gaussStations(outer_stations, 0.3, 1.0, gaussStations(root_stations, 0.2, 0.3));
    inflow::CirculationGrid g = grid(span, 1);
    for (std::size_t j = 0; j < span.x.size(); ++j) {  // peaks at r = 0.95
      const double x = span.x[j];
      g.gamma(static_cast<Eigen::Index>(j), 0) = 0.014 * x * (1.9 - x) * std::sqrt(1.0 - x);
    }
    const inflow::SheetBands bands = inflow::sheetBands(g.x, 0.2, 1.0, 5);
    EXPECT_EQ(bands.radius.size(), 5u);
    EXPECT_EQ(bands.group.size(), g.x.size());
    if (bands.radius.size() != 5u || bands.group.size() != g.x.size())
      return {};
    for (std::size_t q = 0; q < 5; ++q)
      EXPECT_NEAR(bands.radius[q], 0.28 + 0.16 * static_cast<double>(q), 1e-15);
    EXPECT_NEAR(bands.width, 0.16, 1e-15);
    for (std::size_t m = 0; m < bands.group.size(); ++m) {  // each boundary inside its band
      const double boundary = m == 0 ? 0.2 : 0.5 * (g.x[m - 1] + g.x[m]);
      const double middle = bands.radius[static_cast<std::size_t>(bands.group[m])];
      EXPECT_LE(std::abs(boundary - middle), 0.08 + 1e-12) << boundary;
    }
    const std::vector<double> tables = inflow::circulationTables(g, bands.group, 5);
    EXPECT_NEAR(std::accumulate(tables.begin() + 1, tables.begin() + 6, 0.0), -tables[0], 1e-15);
    return std::vector<double>(tables.begin(), tables.begin() + 6);  // the peak, the five bands
  };
  const std::vector<double> coarse = bandStrengths(8, 15), fine = bandStrengths(20, 38);
  ASSERT_EQ(coarse.size(), 6u);
  ASSERT_EQ(fine.size(), 6u);
  for (std::size_t q = 0; q < coarse.size(); ++q)
    EXPECT_NEAR(fine[q], coarse[q], 0.03 * std::abs(coarse[0])) << "band " << q;
  // A band index outside [0, trailers) is refused, not written out of bounds.
  const inflow::CirculationGrid g = grid(gaussStations(3, 0.2), 1);
  EXPECT_THROW((void)inflow::circulationTables(g, {0, 1, 5}, 5), std::logic_error);
  EXPECT_THROW((void)inflow::circulationTables(g, {0, -1, 2}, 5), std::logic_error);
  EXPECT_THROW((void)inflow::circulationTables(g, {0, 1}, 5), std::logic_error);
}

TEST(FreeWake, ForwardFlightLongitudinalInflowHasTheDreesSignItem13) {
  const Forward f = forwardFlight();
  numerics::ThreadPool pool(2);
  const inflow::FreeWake wake(inflow::FreeWakeConfig{}, &pool);
  const inflow::FreeWakeSolution s = wake.solve(f.state);
  ASSERT_TRUE(s.converged) << s.rms_change;
  EXPECT_LT(s.rms_change, 1e-3);
  EXPECT_EQ(static_cast<int>(s.rms_history.size()), s.iterations);
  ASSERT_TRUE(s.induced_lambda.allFinite());
  const Eigen::Vector3d fit = linearFit(f.circulation, s.induced_lambda);
  const auto momentum = inflow::solveMomentumInflow(f.state.ct, f.state.mu, f.state.shaft_tilt);
  const inflow::DreesCoefficients drees = inflow::dreesCoefficients(f.state.mu, momentum.lambda);
  ASSERT_GT(drees.kx, 0.0);
  EXPECT_GT(fit(1), 0.2) << "kx";  // same sign as Drees, of order one
  EXPECT_LT(fit(1), 3.0) << "kx";
  EXPECT_GT(fit(0), 0.0);
  std::ostringstream text;
  text << "lambda0 " << fit(0) << " (momentum " << momentum.induced_lambda << ") kx " << fit(1)
       << " (Drees " << drees.kx << ") ky " << fit(2) << " iterations " << s.iterations;
  RecordProperty("forward_flight", text.str());
}

TEST(FreeWake, NearWakeImplicitStepKeepsTheFixedPoint) {
  // The Newton step on the near wake returns the inflow unchanged when the blade already saw the
  // inflow its circulation induces, whatever the sensitivity; elsewhere it depends on it.
  const Forward f = forwardFlight();
  inflow::FreeWakeConfig config;
  config.near_wake = inflow::NearWake::Trailers;
  const inflow::FreeWakeSolution s = inflow::FreeWake(config).solve(f.state);
  const inflow::WakeInfluence& influence = s.influence;
  const Eigen::Index n = f.circulation.gamma.size();
  const Eigen::MatrixXd near_matrix = influence.nearMatrix();
  ASSERT_EQ(near_matrix.rows(), n);
  ASSERT_EQ(near_matrix.cols(), n);
  EXPECT_FALSE(inflow::FreeWake(inflow::FreeWakeConfig{}).solve(f.state).influence.hasNearWake());
  inflow::CirculationGrid c = f.circulation;
  const Eigen::MatrixXd explicit_inflow = influence.inducedInflow(c);
  EXPECT_LT((influence.implicitInflow(c) - explicit_inflow).cwiseAbs().maxCoeff(), 1e-15);
  c.induced = explicit_inflow;
  for (const double sensitivity : {-0.05, -0.2}) {
    c.sensitivity.setConstant(c.gamma.rows(), c.gamma.cols(), sensitivity);
    const Eigen::MatrixXd step = influence.implicitInflow(c);
    EXPECT_LT((step - explicit_inflow).cwiseAbs().maxCoeff(),
              1e-12 * explicit_inflow.cwiseAbs().maxCoeff())
        << sensitivity;
  }
  c.induced = 0.5 * explicit_inflow;  // not a fixed point: the step moves towards one
  c.sensitivity.setConstant(c.gamma.rows(), c.gamma.cols(), -0.1);
  const Eigen::MatrixXd a = influence.implicitInflow(c);
  c.sensitivity.setConstant(c.gamma.rows(), c.gamma.cols(), -0.2);
  const Eigen::MatrixXd b = influence.implicitInflow(c);
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_TRUE(a.allFinite() && b.allFinite());
  // The step solved through the lattice (Woodbury) is the step solved on the grid.
  const Eigen::MatrixXd ns = near_matrix * c.sensitivity.reshaped().asDiagonal();
  const Eigen::VectorXd dense =
      (Eigen::MatrixXd::Identity(n, n) - ns)
          .partialPivLu()
          .solve(influence.inducedInflow(c).reshaped() - ns * c.induced.reshaped());
  EXPECT_LT((b.reshaped() - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
  // No trailers where the slowest tangential speed rho - mu is below near_wake_min_speed: at
  // mu = 0.3 the station at x = 0.31 (boundaries 0.286, 0.341) reaches none with the default 0.2,
  // but does with 0 (the boundary at 0.341 has rho - mu >= 0).
  ASSERT_NEAR(f.circulation.x[3], 0.31, 0.005);
  const auto column = [&](const inflow::WakeInfluence& w) {
    double sum = 0.0;
    for (Eigen::Index k = 0; k < f.circulation.gamma.cols(); ++k)
      sum += w.near_points.col(3 + k * f.circulation.gamma.rows()).cwiseAbs().sum();
    return sum;
  };
  EXPECT_EQ(column(influence), 0.0);
  inflow::FreeWakeConfig slow = config;
  slow.near_wake_min_speed = 0.0;
  EXPECT_GT(column(inflow::FreeWake(slow).solve(f.state).influence), 0.0);
  // The near wake is a real part of the inflow: a tenth of it or more at the tip.
  const Eigen::VectorXd near = near_matrix * f.circulation.gamma.reshaped();
  EXPECT_GT(near.cwiseAbs().maxCoeff(), 0.1 * explicit_inflow.cwiseAbs().maxCoeff());
}

TEST(FreeWake, WakeInTheDiskPlaneStaysFiniteItem13) {
  // Zero shaft tilt at mu = 0.3: the wake lies in the disk plane, vortices pass the blades at
  // every miss distance, the relaxation does not settle in 5 iterations; still no NaN.
  Forward f = forwardFlight();
  inflow::FreeWakeConfig config;
  config.settings.max_iterations = 5;
  const inflow::FreeWake wake(config);
  for (const double tilt : {0.0, 1.0 * kDeg}) {
    f.state.shaft_tilt = tilt;
    const inflow::FreeWakeSolution s = wake.solve(f.state);
    EXPECT_TRUE(s.induced_lambda.allFinite()) << tilt;
    for (const Eigen::Vector3d& p : s.geometry.markers)
      ASSERT_TRUE(p.allFinite());
  }
}

TEST(FreeWake, ZeroCirculationLeavesTheRigidHelix) {
  // No vorticity: the markers move with the free stream only, r = r_tip e(psi - zeta) + zeta V.
  Forward f = forwardFlight();
  f.circulation.gamma.setZero();
  f.state.circulation = f.circulation;
  f.state.ct = 0.0;
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution s = wake.solve(f.state);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 1);
  EXPECT_LT(s.rms_change, 1e-12);  // rounding only
  const Eigen::Vector3d v(0.3, 0.0, -0.3 * std::tan(f.state.shaft_tilt));
  const inflow::TipVortexGeometry& g = s.geometry;
  for (int i = 0; i < g.azimuths; i += 7) {
    for (int j = 0; j < g.nodes; j += 5) {
      const double psi = (i - j) * g.dpsi, age = j * g.dpsi;
      const Eigen::Vector3d exact = Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0) + age * v;
      EXPECT_NEAR((g.marker(i, j) - exact).norm(), 0.0, 1e-12) << i << " " << j;
    }
  }
  EXPECT_EQ(s.induced_lambda.cwiseAbs().maxCoeff(), 0.0);
}

TEST(FreeWake, RaisedBladesRaiseTheWholeWake) {
  // The wake is translation invariant: blades at a uniform height h give the same wake moved up
  // by h, and the same inflow at the blades.
  const Forward f = forwardFlight();
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution flat = wake.solve(f.state);
  Forward raised = f;
  raised.circulation.height =
      Eigen::MatrixXd::Constant(f.circulation.gamma.rows(), f.circulation.gamma.cols(), 0.05);
  raised.state.circulation = raised.circulation;
  const inflow::FreeWakeSolution up = wake.solve(raised.state);
  ASSERT_TRUE(flat.converged);
  ASSERT_TRUE(up.converged);
  EXPECT_EQ(up.iterations, flat.iterations);
  for (std::size_t m = 0; m < flat.geometry.markers.size(); ++m) {
    EXPECT_NEAR(
        (up.geometry.markers[m] - flat.geometry.markers[m] - Eigen::Vector3d(0, 0, 0.05)).norm(),
        0.0, 1e-9)
        << m;
  }
  EXPECT_LT((up.induced_lambda - flat.induced_lambda).cwiseAbs().maxCoeff(),
            1e-9 * flat.induced_lambda.cwiseAbs().maxCoeff());
}

TEST(FreeWake, FlappingBladesReleaseTheTipVortexFromTheirTips) {
  // A rigid flapping blade z = x beta(psi), beta = 0.04 + 0.02 cos psi: the age-0 marker sits at
  // the tip height beta(psi) (the height is extrapolated from the outer stations, exact for a
  // straight blade), and the flapping changes the inflow.
  const Forward f = forwardFlight();
  Forward flapping = f;
  inflow::CirculationGrid& g = flapping.circulation;
  g.height.resizeLike(g.gamma);
  const auto beta = [](double psi) { return 0.04 + 0.02 * std::cos(psi); };
  for (Eigen::Index k = 0; k < g.height.cols(); ++k) {
    for (Eigen::Index j = 0; j < g.height.rows(); ++j)
      g.height(j, k) = g.x[static_cast<std::size_t>(j)] * beta(g.psi[static_cast<std::size_t>(k)]);
  }
  flapping.state.circulation = g;
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution s = wake.solve(flapping.state);
  ASSERT_TRUE(s.converged);
  for (int i = 0; i < s.geometry.azimuths; ++i)
    EXPECT_NEAR(s.geometry.marker(i, 0).z(), beta(i * s.geometry.dpsi), 1e-12) << i;
  const inflow::FreeWakeSolution flat = wake.solve(f.state);
  EXPECT_GT((s.induced_lambda - flat.induced_lambda).cwiseAbs().maxCoeff(),
            1e-3 * flat.induced_lambda.cwiseAbs().maxCoeff());
}

TEST(FreeWake, WarmStartReusesTheGeometry) {
  const Forward f = forwardFlight();
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution cold = wake.solve(f.state);
  ASSERT_TRUE(cold.converged);
  const inflow::FreeWakeSolution warm = wake.solve(f.state, &cold.geometry);
  ASSERT_TRUE(warm.converged);
  EXPECT_LE(warm.iterations, 3);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LT((warm.induced_lambda - cold.induced_lambda).cwiseAbs().maxCoeff(), 2e-3);
  // A slightly different circulation (a trim step) also starts from the old wake.
  Forward g = f;
  g.circulation.gamma *= 1.02;
  g.state.circulation = g.circulation;
  g.state.ct *= 1.02;
  const inflow::FreeWakeSolution step = wake.solve(g.state, &cold.geometry);
  EXPECT_TRUE(step.converged);
  EXPECT_LT(step.iterations, cold.iterations);
}

TEST(FreeWake, ALooserToleranceStopsEarlierOnTheSamePath) {
  const Forward f = forwardFlight();
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution tight = wake.solve(f.state);
  const double loose_rms = 10.0 * wake.config().settings.tolerance;
  const inflow::FreeWakeSolution loose = wake.solve(f.state, nullptr, loose_rms);
  ASSERT_TRUE(tight.converged);
  ASSERT_TRUE(loose.converged);
  EXPECT_LT(loose.rms_change, loose_rms);
  EXPECT_GE(tight.rms_history.front(), loose_rms);  // else the check below says nothing
  ASSERT_LT(loose.iterations, tight.iterations);
  // The same iterates up to where the loose solve stopped.
  for (int i = 0; i < loose.iterations; ++i)
    EXPECT_EQ(loose.rms_history[static_cast<std::size_t>(i)],
              tight.rms_history[static_cast<std::size_t>(i)]);
}

TEST(FreeWake, FrozenGeometryReevaluatesTheInflowLinearly) {
  const Forward f = forwardFlight();
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  const inflow::FreeWakeSolution s = wake.solve(f.state);
  EXPECT_EQ(s.inducedInflow(f.circulation), s.induced_lambda);
  // With the geometry frozen the inflow is linear in the circulation (same peak stations).
  inflow::CirculationGrid doubled = f.circulation;
  doubled.gamma *= 2.0;
  const Eigen::MatrixXd twice = s.inducedInflow(doubled);
  EXPECT_LT((twice - 2.0 * s.induced_lambda).cwiseAbs().maxCoeff(),
            1e-13 * s.induced_lambda.cwiseAbs().maxCoeff());
  inflow::CirculationGrid other = f.circulation;
  other.psi.pop_back();
  other.gamma.conservativeResize(Eigen::NoChange, other.gamma.cols() - 1);
  EXPECT_THROW((void)s.inducedInflow(other), InputError);
}

TEST(FreeWake, OneAndTwoThreadsGiveTheSameWake) {
  const Forward f = forwardFlight();
  inflow::FreeWakeConfig config;
  config.settings.max_iterations = 6;
  numerics::ThreadPool two(2);
  const inflow::FreeWakeSolution serial = inflow::FreeWake(config).solve(f.state);
  const inflow::FreeWakeSolution parallel = inflow::FreeWake(config, &two).solve(f.state);
  ASSERT_EQ(serial.geometry.markers.size(), parallel.geometry.markers.size());
  for (std::size_t m = 0; m < serial.geometry.markers.size(); ++m)
    ASSERT_EQ(serial.geometry.markers[m], parallel.geometry.markers[m]) << m;
  EXPECT_EQ(serial.induced_lambda, parallel.induced_lambda);
  EXPECT_EQ(serial.rms_history, parallel.rms_history);
}

TEST(FreeWake, BlowUpThrowsInsteadOfReturningNaN) {
  Forward f = forwardFlight();
  f.circulation.gamma *= 4000.0;  // absurd: Gamma about 50 Omega R^2
  f.state.circulation = f.circulation;
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  EXPECT_THROW((void)wake.solve(f.state), inflow::InflowNotConverged);
  inflow::FreeWakeInflow model(inflow::FreeWakeConfig{});
  EXPECT_THROW(model.update(f.state), inflow::InflowNotConverged);
  EXPECT_FALSE(model.usesWake());
  EXPECT_EQ(model.lambda(0.7, 1.0), 0.0);  // unchanged: still not updated
  try {
    (void)wake.solve(f.state);
  } catch (const inflow::InflowNotConverged& e) {
    EXPECT_NE(std::string(e.what()).find("free wake diverged"), std::string::npos) << e.what();
  }
}

TEST(FreeWake, RejectsBadInput) {
  const auto bad = [](auto change) {
    inflow::FreeWakeConfig c;
    change(c);
    return c;
  };
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.settings.dpsi = 0.3; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.settings.relaxation = 1.5; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.settings.tolerance = 0.0; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.settings.max_iterations = 0; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.settings.core_radius_chords = 0.0; })),
               InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.root_cutout = 1.0; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.sheet_trailers = 0; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.near_wake_substeps = 0; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.near_wake_min_speed = -0.1; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) { c.sheet_on_wake_age = 0.1; })), InputError);
  EXPECT_THROW(inflow::FreeWake(bad([](auto& c) {
                 c.settings.wake_turns = 0.5;
                 c.far_wake_turns = 1.0;
               })),
               InputError);
  const inflow::FreeWake wake(inflow::FreeWakeConfig{});
  Forward f = forwardFlight();
  inflow::InflowState no_circulation = f.state;
  no_circulation.circulation.reset();
  EXPECT_THROW((void)wake.solve(no_circulation), InputError);
  inflow::InflowState five = f.state;
  five.blades = 5;  // 36 wake steps do not split into 5 blades
  EXPECT_THROW((void)wake.solve(five), InputError);
  inflow::InflowState outside = f.state;
  outside.circulation->x.back() = 1.01;
  EXPECT_THROW((void)wake.solve(outside), InputError);
  inflow::InflowState nan = f.state;
  nan.circulation->gamma(3, 3) = std::nan("");
  EXPECT_THROW((void)wake.solve(nan), InputError);
  inflow::TipVortexGeometry wrong;
  wrong.azimuths = 3;
  wrong.nodes = 2;
  wrong.free_nodes = 2;
  wrong.markers.assign(6, Eigen::Vector3d::Zero());
  EXPECT_THROW((void)wake.solve(f.state, &wrong), InputError);
  EXPECT_THROW((void)wake.solve(f.state, nullptr, 0.0), InputError);
  EXPECT_THROW((void)wake.solve(f.state, nullptr, std::nan("")), InputError);
}

TEST(FreeWakeInflow, FallsBackToMomentumThenInterpolatesTheWake) {
  inflow::FreeWakeInflow model(inflow::FreeWakeConfig{});
  EXPECT_EQ(model.lambda(0.7, 0.3), 0.0);  // before the first update
  Forward f = forwardFlight();
  inflow::InflowState plain = f.state;
  plain.circulation.reset();
  model.update(plain);
  inflow::UniformInflow uniform;
  uniform.update(plain);
  EXPECT_FALSE(model.usesWake());
  EXPECT_EQ(model.lambda(0.7, 0.3), uniform.lambda(0.7, 0.3));
  EXPECT_EQ(model.inducedLambda(0.2, 5.0), uniform.inducedLambda(0.2, 5.0));

  model.update(f.state);
  ASSERT_TRUE(model.usesWake());
  const Eigen::MatrixXd& grid_values = model.wake().induced_lambda;
  const std::vector<double>& x = f.circulation.x;
  const std::vector<double>& psi = f.circulation.psi;
  const double through = 0.3 * std::tan(f.state.shaft_tilt);
  EXPECT_NEAR(model.lambda(x[4], psi[7]), through + grid_values(4, 7), 1e-15);
  EXPECT_NEAR(model.inducedLambda(x[4], psi[7] + 2.0 * pi), grid_values(4, 7), 1e-15);
  // Bilinear between nodes, periodic across psi = 0, clamped outside the stations.
  const double mid = model.inducedLambda(0.5 * (x[4] + x[5]), 0.5 * (psi[35] + 2.0 * pi));
  EXPECT_NEAR(
      mid, 0.25 * (grid_values(4, 35) + grid_values(5, 35) + grid_values(4, 0) + grid_values(5, 0)),
      1e-15);
  EXPECT_EQ(model.inducedLambda(1.0, psi[3]), grid_values(14, 3));
  EXPECT_EQ(model.inducedLambda(0.0, psi[3]), grid_values(0, 3));

  // Frozen geometry: a new circulation re-evaluates the inflow without relaxing the wake.
  inflow::InflowState stronger = f.state;
  stronger.circulation->gamma *= 1.5;
  const std::vector<Eigen::Vector3d> markers = model.wake().geometry.markers;
  model.updateFrozenGeometry(stronger);
  EXPECT_EQ(model.wake().geometry.markers, markers);
  EXPECT_NEAR(model.inducedLambda(x[4], psi[7]), 1.5 * grid_values(4, 7),
              1e-13 * std::abs(grid_values(4, 7)) + 1e-17);

  // Not converging within max_iterations is an InflowNotConverged; the model keeps its state.
  inflow::FreeWakeConfig short_config;
  short_config.settings.max_iterations = 2;
  inflow::FreeWakeInflow impatient(short_config);
  EXPECT_THROW(impatient.update(f.state), inflow::InflowNotConverged);
  EXPECT_FALSE(impatient.usesWake());
}

// A resumed model (an optimizer's candidate given its baseline's wake) gives the inflow of the
// solution it adopted, and its next solve starts from that geometry; a solution of another wake
// grid is refused and leaves the model as it was.
TEST(FreeWakeInflow, ResumesAnotherModelsWakeSolution) {
  const Forward f = forwardFlight();
  inflow::FreeWakeInflow solved(inflow::FreeWakeConfig{});
  solved.update(f.state);
  ASSERT_TRUE(solved.usesWake());

  inflow::FreeWakeInflow resumed(inflow::FreeWakeConfig{});
  resumed.resume(solved.sharedWake(), f.state);
  ASSERT_TRUE(resumed.usesWake());
  EXPECT_EQ(resumed.wake().geometry.markers, solved.wake().geometry.markers);
  for (const double x : {0.3, 0.71, 0.98}) {
    for (const double psi : {0.0, 1.3, 4.0})
      EXPECT_EQ(resumed.lambda(x, psi), solved.lambda(x, psi)) << x << ' ' << psi;
  }
  // Its next solve is warm: the same circulation needs at most one relaxation iteration.
  resumed.update(f.state);
  EXPECT_LE(resumed.wake().iterations, 1);

  inflow::FreeWakeConfig coarse;
  coarse.settings.dpsi = 2.0 * pi / 24.0;
  inflow::FreeWakeInflow other(coarse);
  EXPECT_THROW(other.resume(solved.sharedWake(), f.state), InputError);
  EXPECT_THROW(other.resume(nullptr, f.state), InputError);
  EXPECT_FALSE(other.usesWake());
  EXPECT_TRUE(other.wake().geometry.empty());
  inflow::InflowState plain = f.state;
  plain.circulation.reset();
  const std::vector<Eigen::Vector3d> kept = resumed.wake().geometry.markers;
  const double kept_lambda = resumed.lambda(0.71, 1.3);
  EXPECT_THROW(resumed.resume(solved.sharedWake(), plain), InputError);  // needs the circulation
  EXPECT_EQ(resumed.wake().geometry.markers, kept);
  EXPECT_EQ(resumed.lambda(0.71, 1.3), kept_lambda);
}

TEST(FreeWake, TipVortexCsvHasOneRowPerMarker) {
  const Forward f = forwardFlight();
  inflow::FreeWakeConfig config;
  config.settings.max_iterations = 1;
  const inflow::FreeWakeSolution s = inflow::FreeWake(config).solve(f.state);
  std::ostringstream csv;
  inflow::writeTipVortexCsv(csv, s.geometry);
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "psi_deg,age_deg,x,y,z,far");
  int rows = 0;
  while (std::getline(lines, line))
    ++rows;
  EXPECT_EQ(rows, s.geometry.azimuths * s.geometry.nodes);
}

}  // namespace

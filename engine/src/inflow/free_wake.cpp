#include "rotorstudio/inflow/free_wake.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "aero/check_input.hpp"
#include "rotorstudio/inflow/biot_savart.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/inflow/vortex_cylinder.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"

namespace rotorstudio::inflow {

namespace {

using std::numbers::pi;
constexpr double kTwoPi = 2.0 * pi;

// Segments per wake step of the near-wake trailers as the tip-vortex markers see them (the
// blades see near_wake_substeps): the markers lie on the tip trailer's path, a core or more from
// the others. One per step (10 deg) left the hover evaluation's wake unconverged (RMS change
// 6e-3 R after 100 iterations); two give the baseline's and hover's induced power of four within
// 0.1 % in about a sixth less time.
constexpr int kMarkerNearWakeSubsteps = 2;

std::size_t toSize(int n) {
  return static_cast<std::size_t>(n);
}

int toInt(std::size_t n) {
  return static_cast<int>(n);
}

Eigen::Vector3d radial(double radius, double azimuth) {
  return {radius * std::cos(azimuth), radius * std::sin(azimuth), 0.0};
}

// round(span / step) when step divides span into a whole number within 1e-9, else -1.
int wholeSteps(double span, double step) {
  const double n = std::round(span / step);
  return std::abs(n * step - span) <= 1e-9 * span ? static_cast<int>(n) : -1;
}

// Strength references into the circulation tables by azimuth (azimuthWeights on the grid).
class AzimuthInterpolator {
 public:
  explicit AzimuthInterpolator(std::vector<double> psi) : psi_(std::move(psi)) {}

  const std::vector<double>& grid() const { return psi_; }

  // The reference to table entries offset + k.
  WakeInfluence::StrengthRef at(double psi, int offset) const {
    const AzimuthWeights w = azimuthWeights(psi_, psi);
    WakeInfluence::StrengthRef ref;
    ref.index0 = offset + toInt(w.k0);
    ref.index1 = offset + toInt(w.k1);
    ref.weight0 = w.w0;
    ref.weight1 = w.w1;
    return ref;
  }

 private:
  std::vector<double> psi_;
};

double evaluate(const WakeInfluence::StrengthRef& ref, const std::vector<double>& tables) {
  return ref.weight0 * tables[toSize(ref.index0)] + ref.weight1 * tables[toSize(ref.index1)];
}

void checkGrid(const CirculationGrid& grid, const FreeWakeConfig& config,
               const std::string& source) {
  if (grid.x.empty() || grid.psi.empty())
    throw InputError(source, "circulation", "needs at least one radius and one azimuth");
  for (std::size_t j = 0; j < grid.x.size(); ++j) {
    if (j > 0 && !(grid.x[j] > grid.x[j - 1]))
      throw InputError(source, "circulation.x", "radii must be strictly increasing");
  }
  if (grid.x.front() < config.root_cutout || grid.x.back() > config.tip_radius) {
    throw InputError(source, "circulation.x",
                     "radii must lie between the root cut-out and the tip-vortex release radius");
  }
  for (std::size_t k = 1; k < grid.psi.size(); ++k) {
    if (!(grid.psi[k] > grid.psi[k - 1]))
      throw InputError(source, "circulation.psi", "azimuths must be strictly increasing");
  }
  if (!(grid.psi.back() - grid.psi.front() < kTwoPi))
    throw InputError(source, "circulation.psi", "azimuths must span less than one revolution");
}

// Everything a solve needs that does not change between iterations.
struct Setup {
  const FreeWakeConfig* config = nullptr;
  numerics::ThreadPool* pool = nullptr;
  int azimuths = 0, nodes = 0, free_nodes = 0, blades = 0, groups = 0;
  int stations = 0, grid_azimuths = 0, trailers = 0;
  int sheet_first = 0;  // first wake node of the sheet (near-wake cut)
  int near_first = 0;   // first node of the near-wake lattice with a trailer
  // NearWake::Trailers with a cut beyond age 0: the near-wake trailers stand for every blade's
  // tip vortex and sheet before the cut, at the blades and at the markers alike.
  bool near_trailers = false;
  int sheet_last_free = 0;  // last node of the sheet part acting on the tip-vortex markers
  int sheet_stride = 1;     // wake steps per sheet segment acting on the tip-vortex markers
  double dpsi = 0.0;
  Eigen::Vector3d free_stream = Eigen::Vector3d::Zero();
  Eigen::Vector3d convection = Eigen::Vector3d::Zero();  // V_inf + (0, 0, -lambda_0)
  std::vector<double> boundary;        // station boundaries: root cut-out, midpoints, tip radius
  NearWakeLattice lattice;             // the near-wake trailers' own lifting line
  std::vector<double> trailer_radius;  // lumped sheet trailers: the middles of their bands
  std::vector<int> sheet_group;        // the band of station boundary m < stations (sheetBands)
  std::vector<double> tables;
  AzimuthInterpolator azimuth{std::vector<double>{0.0}};
  double sheet_core = 0.0, bound_core = 0.0, blade_core = 0.0, core0 = 0.0;
  std::vector<double> segment_core;  // tip-vortex core radius of segment j (ages j, j + 1)
  std::vector<double> tip_gamma;     // [i * (nodes - 1) + j]
  std::vector<SegmentBuffer> fixed;  // per group: the bound vortices of all blades

  std::vector<double> station_x;    // the circulation grid's radii
  std::vector<double> station_psi;  // its azimuths
  Eigen::MatrixXd gamma;            // its bound circulation
  Eigen::MatrixXd height;           // its blade heights (empty: the shaft plane)

  // The circulation trailed from node m of the near-wake lattice (NearWakeLattice::trailed),
  // released at azimuth psi: linear between the grid's azimuths.
  double trailedCirculation(int m, double psi) const {
    const AzimuthWeights w = azimuthWeights(station_psi, psi);
    const auto row = lattice.trailed.row(m);
    return w.w0 * row.dot(gamma.col(static_cast<Eigen::Index>(w.k0))) +
           w.w1 * row.dot(gamma.col(static_cast<Eigen::Index>(w.k1)));
  }
  // The core of a near-wake trailer of that age as the tip-vortex markers and the other blades
  // see it: the tip vortex's, grown alike.
  double nearTrailerCore(double age) const {
    return coreRadius(core0, config->settings.core_growth_delta, config->viscosity, age);
  }
  // The core of the reference blade's own trailer from lattice node m at that age, seen at its
  // own lattice points: the lattice's initial core, grown alike.
  double ownTrailerCore(int m, double age) const {
    return coreRadius(lattice.core[toSize(m)], config->settings.core_growth_delta,
                      config->viscosity, age);
  }

  std::size_t at(int i, int j) const { return toSize(i * nodes + j); }
  // The height of the lifting line at radius r of the blade at azimuth psi: periodic linear in
  // psi, linear in r between the stations and extrapolated from the two end stations beyond them.
  double heightAt(double radius, double psi) const {
    if (height.size() == 0)
      return 0.0;
    const AzimuthWeights w = azimuthWeights(azimuth.grid(), psi);
    const auto column = [&](Eigen::Index j) {
      return w.w0 * height(j, static_cast<Eigen::Index>(w.k0)) +
             w.w1 * height(j, static_cast<Eigen::Index>(w.k1));
    };
    const std::size_t n = station_x.size();
    if (n == 1)
      return column(0);
    const auto upper = std::upper_bound(station_x.begin(), station_x.end(), radius);
    const auto above =
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - station_x.begin(), 1));
    const std::size_t j1 = std::min(above, n - 1);
    const std::size_t j0 = j1 - 1;
    const double t = (radius - station_x[j0]) / (station_x[j1] - station_x[j0]);
    const auto e0 = static_cast<Eigen::Index>(j0), e1 = static_cast<Eigen::Index>(j1);
    return (1.0 - t) * column(e0) + t * column(e1);
  }
  // The point at radius r on the (deflected) lifting line of the blade at azimuth psi.
  Eigen::Vector3d bladePoint(double radius, double psi) const {
    return radial(radius, psi) + Eigen::Vector3d(0.0, 0.0, heightAt(radius, psi));
  }
  Eigen::Vector3d tip(double azimuth_value) const {
    return bladePoint(config->tip_radius, azimuth_value);
  }
  // The rigid-wake position of a point released at radius r when the blade was at psi_release,
  // after the age zeta: the blade point + zeta (V_inf - lambda_0 z).
  Eigen::Vector3d rigid(double radius, double psi_release, double age) const {
    return bladePoint(radius, psi_release) + age * convection;
  }

  // The point at wake node j of sheet trailer q of the blade at azimuth phi whose tip-vortex
  // marker there is tip_marker: its rigid-wake position plus rho / r_tip times the tip vortex's
  // distortion from its own.
  Eigen::Vector3d sheetPoint(int q, double phi, const Eigen::Vector3d& tip_marker, int j) const {
    const double r_tip = config->tip_radius, rho = trailer_radius[toSize(q)], age = j * dpsi;
    return rigid(rho, phi - age, age) + rho / r_tip * (tip_marker - rigid(r_tip, phi - age, age));
  }

  // emit(start, end, strength reference, core radius) for the sheet of the blade at azimuth phi
  // whose tip-vortex markers are tip[0 .. nodes - 1], from node sheet_first to node last in
  // segments of `stride` wake steps (the last one shorter). Each trailer at radius rho follows the
  // tip vortex's distortion from the rigid wake scaled by rho / r_tip.
  template <class Emit>
  void emitSheet(double phi, const std::vector<Eigen::Vector3d>& tip_markers, int first, int last,
                 int stride, Emit&& emit) const {
    for (int q = 0; q < trailers; ++q) {
      const auto point = [&](int j) { return sheetPoint(q, phi, tip_markers[toSize(j)], j); };
      Eigen::Vector3d a = point(first);
      for (int j = first; j < last; j += stride) {
        const int next = std::min(j + stride, last);
        const Eigen::Vector3d b = point(next);
        emit(a, b, azimuth.at(phi - 0.5 * (j + next) * dpsi, grid_azimuths * (1 + q)),
             std::max(sheet_core, segment_core[toSize(j)]));
        a = b;
      }
    }
  }

  // emit(start, end, lattice node m, release azimuth, age at the segment's middle) for the
  // near-wake trailers (NearWake::Trailers) of the blade at azimuth phi whose tip-vortex markers
  // are tip_markers: every node m of the near-wake lattice from near_first on, from age 0 to the
  // cut (node sheet_first), `substeps` segments per wake step. A trailer point keeps its release
  // radius: in the plane it moves only along the circle the blade came on, by the free stream's
  // tangential component, so that it lags the blade by U_T times its age (U_T = rho + mu sin psi;
  // ahead of the blade in reverse flow); the free stream's radial component is left out, since
  // near U_T = 0 it would lay the trailers along the span, through the blade's own collocation
  // points. In height it follows the rigid wake plus the tip vortex's vertical distortion scaled
  // by its radius, like the sheet.
  template <class Emit>
  void emitNearTrailers(double phi, const std::vector<Eigen::Vector3d>& tip_markers, int substeps,
                        Emit&& emit) const {
    const double r_tip = config->tip_radius;
    const int steps = sheet_first * substeps;
    const double h = dpsi / substeps;
    for (int m = near_first; m < toInt(lattice.node.size()); ++m) {
      const double rho = lattice.node[toSize(m)], scale = rho / r_tip;
      const auto point = [&](int step) {
        const int j = std::min(step / substeps, nodes - 2);
        const double f = static_cast<double>(step - j * substeps) / substeps, age = step * h;
        const double released = phi - age;
        const Eigen::Vector3d tip_at =
            (1.0 - f) * tip_markers[toSize(j)] + f * tip_markers[toSize(j + 1)];
        const double distortion = (tip_at - rigid(r_tip, released, age)).z();
        const double advance =
            age * convection.dot(Eigen::Vector3d(-std::sin(released), std::cos(released), 0.0));
        const double along = released + advance / rho;  // azimuth on the circle of radius rho
        return (radial(rho, along) +
                Eigen::Vector3d(
                    0.0, 0.0, heightAt(rho, released) + age * convection.z() + scale * distortion))
            .eval();
      };
      Eigen::Vector3d a = point(0);
      for (int step = 0; step < steps; ++step) {
        const Eigen::Vector3d b = point(step + 1);
        emit(a, b, m, phi - (step + 0.5) * h, (step + 0.5) * h);
        a = b;
      }
    }
  }

  // The same for the bound vortex of that blade.
  template <class Emit>
  void emitBound(double phi, Emit&& emit) const {
    for (int j = 0; j < stations; ++j) {
      emit(bladePoint(boundary[toSize(j)], phi), bladePoint(boundary[toSize(j + 1)], phi),
           azimuth.at(phi, grid_azimuths * (1 + trailers + j)), bound_core);
    }
  }
};

Setup makeSetup(const FreeWakeConfig& config, numerics::ThreadPool* pool, int azimuths,
                int free_nodes, int nodes, const InflowState& state, double lambda0, int trailers) {
  const CirculationGrid& grid = *state.circulation;
  const model::FreeWakeSettings& settings = config.settings;
  Setup s;
  s.config = &config;
  s.pool = pool;
  s.azimuths = azimuths;
  s.nodes = nodes;
  s.free_nodes = free_nodes;
  s.blades = state.blades;
  s.groups = azimuths / state.blades;
  s.stations = toInt(grid.x.size());
  s.grid_azimuths = toInt(grid.psi.size());
  s.trailers = std::max(trailers, 1);
  s.dpsi = kTwoPi / azimuths;
  s.sheet_first =
      std::min(nodes - 1, static_cast<int>(std::ceil(config.near_wake_cut / s.dpsi - 1e-9)));
  s.near_trailers = config.near_wake == NearWake::Trailers && s.sheet_first > 0;
  const double sheet_nodes = std::floor(config.sheet_on_wake_age / s.dpsi + 1e-9);
  s.sheet_last_free =
      sheet_nodes >= nodes - 1 ? nodes - 1 : std::max(s.sheet_first, static_cast<int>(sheet_nodes));
  // About 30 deg per sheet segment on the markers: the lumped trailers carry cores of about
  // 0.08 R, so the chord error of a 30 deg segment (0.017 R at r = 0.5) is well inside them.
  s.sheet_stride = std::max(1, static_cast<int>(std::lround(kTwoPi / 12.0 / s.dpsi)));
  s.free_stream = {state.mu, 0.0, -state.mu * std::tan(state.shaft_tilt)};
  s.convection = s.free_stream - Eigen::Vector3d(0.0, 0.0, lambda0);
  s.boundary = stationBoundaries(grid.x, config.root_cutout, config.tip_radius);
  s.lattice = nearWakeLattice(grid.x, config.root_cutout, config.tip_radius,
                              config.near_wake_panels, config.near_wake_core_spacing);
  // Near-wake trailers where the slowest tangential speed, rho - mu, reaches near_wake_min_speed.
  s.near_first = 0;
  while (s.near_first < toInt(s.lattice.node.size()) &&
         s.lattice.node[toSize(s.near_first)] - state.mu < config.near_wake_min_speed)
    ++s.near_first;
  const SheetBands bands = sheetBands(grid.x, config.root_cutout, config.tip_radius, s.trailers);
  s.trailer_radius = bands.radius;
  s.sheet_group = bands.group;
  s.sheet_core = 0.5 * bands.width;
  s.tables = circulationTables(grid, s.sheet_group, s.trailers);
  s.azimuth = AzimuthInterpolator(grid.psi);
  s.station_x = grid.x;
  s.station_psi = grid.psi;
  s.gamma = grid.gamma;
  s.height = grid.height;
  const double core0 = settings.core_radius_chords * config.chord;
  s.core0 = core0;
  s.bound_core = std::max(core0, config.bound_core_chords * config.chord);
  s.blade_core = config.blade_core_chords * config.chord;
  for (int j = 0; j + 1 < nodes; ++j) {
    s.segment_core.push_back(
        coreRadius(core0, settings.core_growth_delta, config.viscosity, (j + 0.5) * s.dpsi));
  }
  s.tip_gamma.resize(toSize(azimuths * (nodes - 1)));
  for (int i = 0; i < azimuths; ++i) {
    for (int j = 0; j + 1 < nodes; ++j) {
      s.tip_gamma[toSize(i * (nodes - 1) + j)] =
          evaluate(s.azimuth.at((i - j - 0.5) * s.dpsi, 0), s.tables);
    }
  }
  s.fixed.resize(toSize(s.groups));
  for (int g = 0; g < s.groups; ++g) {
    SegmentBuffer& buffer = s.fixed[toSize(g)];
    for (int b = 0; b < s.blades; ++b) {
      s.emitBound((g + b * s.groups) * s.dpsi,
                  [&](const Eigen::Vector3d& a, const Eigen::Vector3d& e,
                      const WakeInfluence::StrengthRef& ref, double core) {
                    const double gamma = evaluate(ref, s.tables);
                    if (gamma != 0.0)
                      buffer.add(a, e, gamma, core);
                  });
    }
  }
  return s;
}

// The far wake beyond the last marker (FreeWakeConfig::far_wake_cylinder), one cylinder per
// trailed element: the tip vortex (table block 0) and each inboard-sheet trailer (block 1 + q).
// Each starts on its element's last ring of markers (all wake azimuths at the last age): at the
// ring's centroid, with the ring's mean distance from the axis as radius. Axis and pitch h are
// the far wake's own convection (farWakeConvection), the smoothing h / Nb (the helices'
// spacing), the tangential vorticity Nb Gamma_mean / h, signed by the sense in which the helices
// turn about the axis. In hover that continues the helices to infinity; in forward flight at
// mu = 0.3 three turns end some 5.7 R downstream and the cylinders change the baseline's induced
// power factor by 0.06 % (docs/free_wake.md).
struct FarWakeCylinder {
  VortexCylinder shape;
  WakeInfluence::FarStrength strength;
};

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& ring) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : ring)
    sum += p;
  return sum / static_cast<double>(ring.size());
}

// The far wake's convection: the free stream plus the tip cylinder's own velocity at its sheet,
// half its vorticity, along the shaft axis (what a long helix moves at, momentum theory's far
// wake): v = Nb Gamma / (4 pi |V_inf - v z|), solved by fixed-point iteration from its hover
// value. Returns V_inf - v z; gamma_tip is the tip vortex's mean circulation.
Eigen::Vector3d farWakeConvection(const Setup& s, double gamma_tip) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const double load = s.blades * gamma_tip / (4.0 * pi);
  double v = std::copysign(std::sqrt(std::abs(load)), load);
  for (int n = 0; n < 60; ++n) {
    const double speed = std::max((s.free_stream - v * z).norm(), 1e-9);
    v = 0.5 * v + 0.5 * load / speed;
  }
  return s.free_stream - v * z;
}

// The cylinder continuing helices whose last ring of markers is `end`, with the ring one step
// before the end `before` (the helices run before -> end, the direction of their circulation),
// convected by `convection`: none when the ring has no radius or the wake does not move.
std::optional<FarWakeCylinder> cylinderThrough(const std::vector<Eigen::Vector3d>& end,
                                               const std::vector<Eigen::Vector3d>& before,
                                               const Eigen::Vector3d& convection, int blades,
                                               int block, int table_azimuths) {
  const double pitch = 2.0 * pi * convection.norm();  // per revolution
  if (!(pitch > 1e-9))
    return std::nullopt;
  FarWakeCylinder c;
  c.shape.start = centroid(end);
  c.shape.axis = convection.normalized();
  double radius = 0.0, sense = 0.0;
  for (std::size_t i = 0; i < end.size(); ++i) {
    const Eigen::Vector3d offset = end[i] - c.shape.start;
    radius += (offset - offset.dot(c.shape.axis) * c.shape.axis).norm();
    sense += (before[i] - c.shape.start).cross(end[i] - before[i]).dot(c.shape.axis);
  }
  radius /= static_cast<double>(end.size());
  if (!(radius > 1e-9))
    return std::nullopt;
  c.shape.radius = radius;
  c.shape.smoothing = pitch / blades;
  c.strength.block = block;
  c.strength.per_gamma = (sense >= 0.0 ? 1.0 : -1.0) * blades / (pitch * table_azimuths);
  return c;
}

// The far-wake cylinders of geometry r (see above): none without far_wake_cylinder.
std::vector<FarWakeCylinder> farWakeCylinders(const Setup& s,
                                              const std::vector<Eigen::Vector3d>& r) {
  std::vector<FarWakeCylinder> cylinders;
  const int last = s.nodes - 1;
  if (!s.config->far_wake_cylinder || last < 1)
    return cylinders;
  double gamma_tip = 0.0;
  for (int k = 0; k < s.grid_azimuths; ++k)
    gamma_tip += s.tables[toSize(k)] / s.grid_azimuths;
  const Eigen::Vector3d convection = farWakeConvection(s, gamma_tip);
  std::vector<Eigen::Vector3d> end, before;
  const auto add = [&](const auto& at_node, int block) {
    end.clear();
    before.clear();
    for (int i = 0; i < s.azimuths; ++i) {
      end.push_back(at_node(i, last));
      before.push_back(at_node(i, last - 1));
    }
    if (auto c = cylinderThrough(end, before, convection, s.blades, block, s.grid_azimuths))
      cylinders.push_back(*c);
  };
  add([&](int i, int j) { return r[s.at(i, j)]; }, 0);
  for (int q = 0; q < s.trailers; ++q) {
    add([&](int i, int j) { return s.sheetPoint(q, i * s.dpsi, r[s.at(i, j)], j); }, 1 + q);
  }
  return cylinders;
}

// A cylinder's tangential vorticity for the circulation tables (WakeInfluence::FarStrength).
double farGamma(const WakeInfluence::FarStrength& f, const std::vector<double>& tables,
                int table_azimuths) {
  double sum = 0.0;
  for (int k = 0; k < table_azimuths; ++k)
    sum += tables[toSize(f.block * table_azimuths + k)];
  return f.per_gamma * sum;
}

// Adds the far-wake cylinders' velocity at `points` to `velocity` (one per point).
void addFarWake(const Setup& s, const std::vector<FarWakeCylinder>& cylinders,
                const std::vector<Eigen::Vector3d>& points,
                std::vector<Eigen::Vector3d>& velocity) {
  for (const FarWakeCylinder& c : cylinders) {
    const double gamma = farGamma(c.strength, s.tables, s.grid_azimuths);
    if (gamma == 0.0)
      continue;
    const auto body = [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p)
        velocity[p] += gamma * cylinderVelocity(c.shape, points[p]);
    };
    if (s.pool != nullptr)
      s.pool->parallelFor(0, points.size(), body);
    else
      body(0, points.size());
  }
}

// Appends to `segments` the elements of the blade at grid azimuth i of geometry r as the
// tip-vortex markers see them: its tip vortex (from the cut with near-wake trailers), its
// near-wake trailers (with the tip vortex's core, in kMarkerNearWakeSubsteps segments per wake
// step) and its sheet up to node sheet_last in segments of sheet_stride steps. The bound vortices
// are s.fixed's.
void addWakeOfBlade(const Setup& s, const std::vector<Eigen::Vector3d>& r, int i, int sheet_last,
                    int sheet_stride, std::vector<Eigen::Vector3d>& tip, SegmentBuffer& segments) {
  for (int j = s.near_trailers ? s.sheet_first : 0; j + 1 < s.nodes; ++j) {
    segments.add(r[s.at(i, j)], r[s.at(i, j + 1)], s.tip_gamma[toSize(i * (s.nodes - 1) + j)],
                 s.segment_core[toSize(j)]);
  }
  tip.assign(r.begin() + static_cast<std::ptrdiff_t>(s.at(i, 0)),
             r.begin() + static_cast<std::ptrdiff_t>(s.at(i, 0) + toSize(s.nodes)));
  if (s.near_trailers) {
    s.emitNearTrailers(i * s.dpsi, tip, kMarkerNearWakeSubsteps,
                       [&](const Eigen::Vector3d& a, const Eigen::Vector3d& e, int m,
                           double psi_release, double age) {
                         segments.add(a, e, s.trailedCirculation(m, psi_release),
                                      s.nearTrailerCore(age));
                       });
  }
  s.emitSheet(i * s.dpsi, tip, s.sheet_first, sheet_last, sheet_stride,
              [&](const Eigen::Vector3d& a, const Eigen::Vector3d& e,
                  const WakeInfluence::StrengthRef& ref, double core) {
                const double gamma = evaluate(ref, s.tables);
                if (gamma != 0.0)
                  segments.add(a, e, gamma, core);
              });
}

// v_induced at the free markers of geometry r: out[i * free_nodes + j].
void markerVelocities(const Setup& s, const std::vector<Eigen::Vector3d>& r,
                      std::vector<Eigen::Vector3d>& out) {
  out.resize(toSize(s.azimuths * s.free_nodes));
  SegmentBuffer segments;
  PointBuffer points;
  VelocityBuffer velocity;
  std::vector<Eigen::Vector3d> tip;
  for (int g = 0; g < s.groups; ++g) {
    segments = s.fixed[toSize(g)];
    points.clear();
    for (int b = 0; b < s.blades; ++b) {
      const int i = g + b * s.groups;
      addWakeOfBlade(s, r, i, s.sheet_last_free, s.sheet_stride, tip, segments);
      for (int j = 0; j < s.free_nodes; ++j)
        points.add(r[s.at(i, j)]);
    }
    inducedVelocity(segments, points, velocity, s.pool);
    std::size_t p = 0;
    for (int b = 0; b < s.blades; ++b) {
      const int i = g + b * s.groups;
      for (int j = 0; j < s.free_nodes; ++j)
        out[toSize(i * s.free_nodes + j)] = velocity.at(p++);
    }
  }
}

// The tip vortex's far-wake cylinder's velocity at the free markers of geometry r (same layout
// as markerVelocities; empty without a far-wake cylinder). The sheet's cylinders, inside the
// tip vortex's and outside their own reach, act on the blades only.
std::vector<Eigen::Vector3d> farWakeMarkerVelocities(const Setup& s,
                                                     const std::vector<Eigen::Vector3d>& r) {
  std::vector<FarWakeCylinder> cylinders = farWakeCylinders(s, r);
  std::vector<Eigen::Vector3d> out;
  if (cylinders.empty() || cylinders.front().strength.block != 0)
    return out;
  cylinders.resize(1);
  std::vector<Eigen::Vector3d> markers;
  for (int i = 0; i < s.azimuths; ++i) {
    for (int j = 0; j < s.free_nodes; ++j)
      markers.push_back(r[s.at(i, j)]);
  }
  out.assign(markers.size(), Eigen::Vector3d::Zero());
  addFarWake(s, cylinders, markers, out);
  return out;
}

void addTo(std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3d>& far) {
  for (std::size_t m = 0; m < far.size(); ++m)
    v[m] += far[m];
}

// A far-wake marker's step (see header): the induced displacement `earlier_step` of the same
// step one turn earlier (taken from `earlier_from`), less its component toward or away from the
// shaft axis, turned to the azimuth of `from`, plus the free stream's `free_step`. So the far wake
// descends and swirls as the last free turn does but stops contracting.
Eigen::Vector3d farWakeStep(const Eigen::Vector3d& from, const Eigen::Vector3d& earlier_from,
                            const Eigen::Vector3d& earlier_step, const Eigen::Vector3d& free_step) {
  const auto tangent = [](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized();  // zero on the axis
  };
  const Eigen::Vector3d induced = earlier_step - free_step;
  return free_step + induced.dot(tangent(earlier_from)) * tangent(from) +
         Eigen::Vector3d(0.0, 0.0, induced.z());
}

// One sweep in age of the discretised transport equation with the marker velocities v (see
// header), then the rigid far wake.
void march(const Setup& s, const std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3d>& r) {
  r.resize(toSize(s.azimuths * s.nodes));
  const int n = s.azimuths, f = s.free_nodes;
  for (int i = 0; i < n; ++i)
    r[s.at(i, 0)] = s.tip(i * s.dpsi);
  for (int j = 1; j < f; ++j) {
    for (int i = 0; i < n; ++i) {
      const int ip = (i + n - 1) % n;
      const Eigen::Vector3d mean = 0.25 * (v[toSize(ip * f + j - 1)] + v[toSize(ip * f + j)] +
                                           v[toSize(i * f + j - 1)] + v[toSize(i * f + j)]);
      r[s.at(i, j)] = r[s.at(ip, j - 1)] + s.dpsi * (s.free_stream + mean);
    }
  }
  for (int j = f; j < s.nodes; ++j) {
    for (int i = 0; i < n; ++i) {
      const int ip = (i + n - 1) % n;
      const Eigen::Vector3d& earlier = r[s.at(ip, j - 1 - n)];
      r[s.at(i, j)] =
          r[s.at(ip, j - 1)] + farWakeStep(r[s.at(ip, j - 1)], earlier, r[s.at(i, j - n)] - earlier,
                                           s.dpsi * s.free_stream);
    }
  }
}

bool allFinite(const std::vector<Eigen::Vector3d>& values) {
  return std::all_of(values.begin(), values.end(),
                     [](const Eigen::Vector3d& v) { return v.allFinite(); });
}

double rmsChange(const Setup& s, const std::vector<Eigen::Vector3d>& a,
                 const std::vector<Eigen::Vector3d>& b) {
  double sum = 0.0;
  for (int i = 0; i < s.azimuths; ++i) {
    for (int j = 1; j < s.free_nodes; ++j)
      sum += (a[s.at(i, j)] - b[s.at(i, j)]).squaredNorm();
  }
  return std::sqrt(sum / (s.azimuths * (s.free_nodes - 1)));
}

[[noreturn]] void throwDiverged(const InflowState& state, int iteration, const std::string& what) {
  std::ostringstream message;
  message.precision(6);
  message << "free wake diverged at iteration " << iteration << ": " << what
          << " (CT = " << state.ct << ", mu = " << state.mu << ", shaft tilt = " << state.shaft_tilt
          << " rad)";
  throw InflowNotConverged(message.str());
}

// Tip markers of the blade at azimuth phi (any value): wake times interpolated linearly, the
// age-0 marker exactly at the tip.
void markersAt(const Setup& s, const TipVortexGeometry& geometry, double phi,
               std::vector<Eigen::Vector3d>& out) {
  double t = std::fmod(phi / s.dpsi, static_cast<double>(s.azimuths));
  if (t < 0.0)
    t += s.azimuths;
  int i0 = static_cast<int>(std::floor(t));
  double f = t - i0;
  if (f < 1e-9) {
    f = 0.0;
  } else if (f > 1.0 - 1e-9) {
    f = 0.0;
    ++i0;
  }
  i0 %= s.azimuths;
  const int i1 = (i0 + 1) % s.azimuths;
  out.resize(toSize(s.nodes));
  for (int j = 0; j < s.nodes; ++j) {
    out[toSize(j)] = f == 0.0
                         ? geometry.marker(i0, j)
                         : ((1.0 - f) * geometry.marker(i0, j) + f * geometry.marker(i1, j)).eval();
  }
  out[0] = s.tip(phi);
}

// The rows of WakeInfluence::near for the blade at grid azimuth k (see emitNearTrailers): the
// near wake's lambda_i at the lattice points of the reference blade, -sum over segments of w_z *
// strength, interpolated to the stations (NearWakeLattice::to_stations); a segment's strength is
// its node's trailed circulation (NearWakeLattice::trailed, linear in the stations' Gamma)
// interpolated at its release azimuth. The reference blade's own trailers have the lattice's
// cores, the other blades' the blade core.
void addNearWakeRows(const Setup& s, const TipVortexGeometry& geometry, const CirculationGrid& grid,
                     std::size_t k, Eigen::MatrixXd& near_points) {
  SegmentBuffer segments;
  std::vector<std::pair<int, AzimuthWeights>> sources;  // lattice node m, release azimuth weights
  std::vector<Eigen::Vector3d> tip;
  for (int b = 0; b < s.blades; ++b) {
    const double phi = grid.psi[k] + kTwoPi * b / s.blades;
    markersAt(s, geometry, phi, tip);
    s.emitNearTrailers(phi, tip, s.config->near_wake_substeps,
                       [&](const Eigen::Vector3d& a, const Eigen::Vector3d& e, int m,
                           double psi_release, double age) {
                         const double core = b == 0
                                                 ? s.ownTrailerCore(m, age)
                                                 : std::max(s.nearTrailerCore(age), s.blade_core);
                         segments.add(a, e, 1.0, core);
                         sources.emplace_back(m, azimuthWeights(grid.psi, psi_release));
                       });
  }
  PointBuffer points;
  for (const double x : s.lattice.point)
    points.add(s.bladePoint(x, grid.psi[k]));
  Eigen::MatrixXd w;
  axialInfluence(segments, points, w);
  // At the lattice points, per unit strength of each segment: lambda_i = -w; gathered per release
  // azimuth kk and lattice node (by_node[kk]), then mapped to the stations' circulation.
  const Eigen::MatrixXd at_points = -w;
  const auto nx = static_cast<Eigen::Index>(grid.x.size());
  const auto np = static_cast<Eigen::Index>(s.lattice.point.size());
  const auto nodes = static_cast<Eigen::Index>(s.lattice.node.size());
  std::vector<Eigen::MatrixXd> by_node(grid.psi.size());
  for (std::size_t q = 0; q < sources.size(); ++q) {
    const auto [m, weights] = sources[q];
    for (const auto& [kk, weight] : {std::pair{weights.k0, weights.w0}, {weights.k1, weights.w1}}) {
      if (weight == 0.0)
        continue;
      Eigen::MatrixXd& block = by_node[kk];
      if (block.size() == 0)
        block = Eigen::MatrixXd::Zero(np, nodes);
      block.col(m) += weight * at_points.col(static_cast<Eigen::Index>(q));
    }
  }
  const auto row0 = static_cast<Eigen::Index>(k) * np;
  for (std::size_t kk = 0; kk < by_node.size(); ++kk) {
    if (by_node[kk].size() != 0) {
      near_points.block(row0, static_cast<Eigen::Index>(kk) * nx, np, nx).noalias() +=
          by_node[kk] * s.lattice.trailed;
    }
  }
}

WakeInfluence buildInfluence(const Setup& s, const TipVortexGeometry& geometry,
                             const CirculationGrid& grid) {
  WakeInfluence influence;
  influence.x = grid.x;
  influence.psi = grid.psi;
  influence.blades = s.blades;
  influence.trailers = s.trailers;
  influence.sheet_group = s.sheet_group;
  const std::size_t na = grid.psi.size();
  influence.axial.resize(na);
  influence.source.resize(na);
  const bool trailers = s.near_trailers;
  if (trailers) {
    influence.near_points =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(s.lattice.point.size() * na),
                              static_cast<Eigen::Index>(grid.x.size() * na));
    influence.to_stations = s.lattice.to_stations;
  }
  const std::vector<FarWakeCylinder> cylinders = farWakeCylinders(s, geometry.markers);
  for (const FarWakeCylinder& c : cylinders)
    influence.far_source.push_back(c.strength);
  if (!cylinders.empty())
    influence.far_axial.resize(na);
  const auto body = [&](std::size_t begin, std::size_t end) {
    SegmentBuffer segments;
    PointBuffer points;
    std::vector<Eigen::Vector3d> tip;
    for (std::size_t k = begin; k < end; ++k) {
      const double psi = grid.psi[k];
      segments.clear();
      std::vector<WakeInfluence::StrengthRef>& refs = influence.source[k];
      refs.clear();
      const auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const WakeInfluence::StrengthRef& ref, double core) {
        segments.add(a, b, 1.0, std::max(core, s.blade_core));
        refs.push_back(ref);
      };
      for (int b = 0; b < s.blades; ++b) {
        const double phi = psi + kTwoPi * b / s.blades;
        markersAt(s, geometry, phi, tip);
        for (int j = trailers ? s.sheet_first : 0; j + 1 < s.nodes; ++j) {
          add(tip[toSize(j)], tip[toSize(j + 1)], s.azimuth.at(phi - (j + 0.5) * s.dpsi, 0),
              s.segment_core[toSize(j)]);
        }
        s.emitSheet(phi, tip, s.sheet_first, s.nodes - 1, 1, add);
        if (b != 0)
          s.emitBound(phi, add);
      }
      points.clear();
      for (const double x : grid.x)
        points.add(s.bladePoint(x, psi));
      axialInfluence(segments, points, influence.axial[k]);
      if (!cylinders.empty()) {
        Eigen::MatrixXd& far = influence.far_axial[k];
        far.resize(static_cast<Eigen::Index>(grid.x.size()),
                   static_cast<Eigen::Index>(cylinders.size()));
        for (std::size_t c = 0; c < cylinders.size(); ++c) {
          for (std::size_t j = 0; j < grid.x.size(); ++j) {
            far(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(c)) =
                cylinderVelocity(cylinders[c].shape, s.bladePoint(grid.x[j], psi)).z();
          }
        }
      }
      if (trailers)
        addNearWakeRows(s, geometry, grid, k, influence.near_points);
    }
  };
  if (s.pool != nullptr)
    s.pool->parallelFor(0, na, body);
  else
    body(0, na);
  return influence;
}

}  // namespace

void FreeWakeConfig::validate(const std::string& source) const {
  using aero::detail::requireNonnegative;
  using aero::detail::requirePositive;
  const model::FreeWakeSettings& s = settings;
  requirePositive(source, "dpsi", s.dpsi);
  const int azimuths = wholeSteps(kTwoPi, s.dpsi);
  if (azimuths < 4) {
    throw InputError(source, "dpsi",
                     "must divide 360 deg into a whole number (>= 4) of steps (got " +
                         std::to_string(s.dpsi) + " rad)");
  }
  requirePositive(source, "wake_turns", s.wake_turns);
  if (std::lround(s.wake_turns * azimuths) < 1)
    throw InputError(source, "wake_turns", "must give at least one wake-age step");
  requirePositive(source, "core_radius_chords", s.core_radius_chords);
  requireNonnegative(source, "core_growth_delta", s.core_growth_delta);
  requirePositive(source, "relaxation", s.relaxation);
  if (s.relaxation > 1.0) {
    throw InputError(source, "relaxation",
                     "must lie in (0, 1] (got " + std::to_string(s.relaxation) + ")");
  }
  requirePositive(source, "tolerance", s.tolerance);
  if (s.max_iterations < 1) {
    throw InputError(source, "max_iterations",
                     "must be at least 1 (got " + std::to_string(s.max_iterations) + ")");
  }
  requirePositive(source, "chord", chord);
  requireNonnegative(source, "root_cutout", root_cutout);
  requirePositive(source, "tip_radius", tip_radius);
  if (!(root_cutout < tip_radius))
    throw InputError(source, "root_cutout", "must be below the tip radius");
  requireNonnegative(source, "viscosity", viscosity);
  requireNonnegative(source, "near_wake_cut", near_wake_cut);
  if (!(sheet_on_wake_age >= near_wake_cut)) {
    throw InputError(source, "sheet_on_wake_age",
                     "must not be below near_wake_cut (infinity: the whole wake)");
  }
  if (sheet_trailers < 1) {
    throw InputError(source, "sheet_trailers",
                     "must be at least 1 (got " + std::to_string(sheet_trailers) + ")");
  }
  requireNonnegative(source, "near_wake_min_speed", near_wake_min_speed);
  if (near_wake_substeps < 1) {
    throw InputError(source, "near_wake_substeps",
                     "must be at least 1 (got " + std::to_string(near_wake_substeps) + ")");
  }
  if (near_wake_panels < 1) {
    throw InputError(source, "near_wake_panels",
                     "must be at least 1 (got " + std::to_string(near_wake_panels) + ")");
  }
  if (!(near_wake_core_spacing > 0.0 && near_wake_core_spacing <= 1.0)) {
    throw InputError(source, "near_wake_core_spacing", "must be in (0, 1]");
  }
  requireNonnegative(source, "bound_core_chords", bound_core_chords);
  requireNonnegative(source, "blade_core_chords", blade_core_chords);
  requireNonnegative(source, "far_wake_turns", far_wake_turns);
  if (far_wake_turns > 0.0 && std::lround(s.wake_turns * azimuths) < azimuths) {
    throw InputError(source, "far_wake_turns",
                     "a far wake needs at least one free turn (wake_turns >= 1)");
  }
  requirePositive(source, "divergence_rms", divergence_rms);
}

AzimuthWeights azimuthWeights(const std::vector<double>& psi, double value) {
  AzimuthWeights w;
  const std::size_t n = psi.size();
  if (n < 2)
    return w;
  double u = value - psi.front();
  if (!(u >= 0.0 && u < kTwoPi)) {
    u = std::fmod(u, kTwoPi);
    if (u < 0.0)
      u += kTwoPi;
    if (u >= kTwoPi)
      u = 0.0;
  }
  const double key = psi.front() + u;
  // k: the last grid azimuth <= key (0 if none). Guessed as for a uniform grid, then moved to
  // the right place, so that any grid works and a uniform one needs no search.
  std::size_t k = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n) / kTwoPi));
  while (k > 0 && psi[k] > key)
    --k;
  while (k + 1 < n && psi[k + 1] <= key)
    ++k;
  const double next = k + 1 < n ? psi[k + 1] : psi.front() + kTwoPi;
  const double t = std::clamp((key - psi[k]) / (next - psi[k]), 0.0, 1.0);
  w.k0 = k;
  w.k1 = (k + 1) % n;
  w.w0 = 1.0 - t;
  w.w1 = t;
  return w;
}

const Eigen::Vector3d& TipVortexGeometry::marker(int i, int j) const {
  return markers[toSize(i * nodes + j)];
}

std::vector<double> stationBoundaries(const std::vector<double>& x, double root_cutout,
                                      double tip_radius) {
  std::vector<double> boundary{root_cutout};
  for (std::size_t j = 0; j + 1 < x.size(); ++j)
    boundary.push_back(0.5 * (x[j] + x[j + 1]));
  boundary.push_back(tip_radius);
  return boundary;
}

namespace {

// The matrix (to.size() x from.size()) that interpolates values at the increasing radii `from`
// linearly to the radii `to`, holding the end values beyond them.
Eigen::MatrixXd linearInterpolation(const std::vector<double>& from,
                                    const std::vector<double>& to) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(to.size()),
                                            static_cast<Eigen::Index>(from.size()));
  for (std::size_t i = 0; i < to.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    if (from.size() == 1 || to[i] <= from.front()) {
      p(row, 0) = 1.0;
      continue;
    }
    if (to[i] >= from.back()) {
      p(row, static_cast<Eigen::Index>(from.size() - 1)) = 1.0;
      continue;
    }
    const auto upper =
        static_cast<std::size_t>(std::upper_bound(from.begin(), from.end(), to[i]) - from.begin());
    const double t = (to[i] - from[upper - 1]) / (from[upper] - from[upper - 1]);
    p(row, static_cast<Eigen::Index>(upper - 1)) = 1.0 - t;
    p(row, static_cast<Eigen::Index>(upper)) = t;
  }
  return p;
}

}  // namespace

NearWakeLattice nearWakeLattice(const std::vector<double>& x, double root_cutout, double tip_radius,
                                int panels, double core_spacing) {
  if (x.empty() || panels < 1 || !(root_cutout < tip_radius) || !(core_spacing > 0.0))
    throw std::logic_error("nearWakeLattice: needs stations, panels >= 1, a span and a core");
  NearWakeLattice lattice;
  const double middle = 0.5 * (root_cutout + tip_radius), half = 0.5 * (tip_radius - root_cutout);
  for (int n = 0; n <= panels; ++n)
    lattice.node.push_back(middle - half * std::cos(pi * n / panels));
  lattice.node.front() = root_cutout;
  lattice.node.back() = tip_radius;
  for (int n = 0; n < panels; ++n) {
    lattice.point.push_back(0.5 * (lattice.node[toSize(n)] + lattice.node[toSize(n + 1)]));
  }
  for (int n = 0; n <= panels; ++n) {
    const double left = n > 0 ? lattice.node[toSize(n)] - lattice.node[toSize(n - 1)] : 1e300;
    const double right = n < panels ? lattice.node[toSize(n + 1)] - lattice.node[toSize(n)] : 1e300;
    lattice.core.push_back(core_spacing * std::min(left, right));
  }
  const Eigen::MatrixXd at_points = linearInterpolation(x, lattice.point);
  const auto p = static_cast<Eigen::Index>(panels);
  lattice.trailed = Eigen::MatrixXd::Zero(p + 1, static_cast<Eigen::Index>(x.size()));
  lattice.trailed.topRows(p) -= at_points;
  lattice.trailed.bottomRows(p) += at_points;
  lattice.to_stations = linearInterpolation(lattice.point, x);
  return lattice;
}

SheetBands sheetBands(const std::vector<double>& x, double root_cutout, double tip_radius,
                      int trailers) {
  SheetBands bands;
  const int count = std::max(1, trailers);
  bands.width = (tip_radius - root_cutout) / count;
  for (int q = 0; q < count; ++q)
    bands.radius.push_back(root_cutout + (q + 0.5) * bands.width);
  const std::vector<double> boundary = stationBoundaries(x, root_cutout, tip_radius);
  for (std::size_t m = 0; m < x.size(); ++m) {  // the tip boundary is the tip vortex's
    const double band = std::floor((boundary[m] - root_cutout) / bands.width);
    bands.group.push_back(std::clamp(static_cast<int>(band), 0, count - 1));
  }
  return bands;
}

std::vector<double> circulationTables(const CirculationGrid& circulation,
                                      const std::vector<int>& sheet_group, int trailers) {
  const Eigen::Index nx = circulation.gamma.rows(), na = circulation.gamma.cols();
  const Eigen::Index groups = std::max(1, trailers);
  if (sheet_group.size() != static_cast<std::size_t>(nx) ||
      std::any_of(sheet_group.begin(), sheet_group.end(),
                  [groups](int q) { return q < 0 || q >= groups; })) {
    throw std::logic_error("circulationTables: one sheet band in [0, trailers) per boundary");
  }
  std::vector<double> tables(static_cast<std::size_t>(na * (1 + groups + nx)), 0.0);
  const auto entry = [&](Eigen::Index block, Eigen::Index k) -> double& {
    return tables[static_cast<std::size_t>(block * na + k)];
  };
  for (Eigen::Index k = 0; k < na; ++k) {
    Eigen::Index peak = 0;
    for (Eigen::Index j = 1; j < nx; ++j) {
      if (std::abs(circulation.gamma(j, k)) > std::abs(circulation.gamma(peak, k)))
        peak = j;
    }
    const double gamma_peak = nx > 0 ? circulation.gamma(peak, k) : 0.0;
    entry(0, k) = gamma_peak;
    for (Eigen::Index m = 0; m < nx; ++m) {
      const double inboard = m > 0 ? circulation.gamma(m - 1, k) : 0.0;
      if (m <= peak)
        entry(1 + sheet_group[static_cast<std::size_t>(m)], k) += inboard - circulation.gamma(m, k);
      entry(1 + groups + m, k) = m <= peak ? circulation.gamma(m, k) : gamma_peak;
    }
  }
  return tables;
}

Eigen::MatrixXd WakeInfluence::inducedInflow(const CirculationGrid& circulation) const {
  if (circulation.x != x || circulation.psi != psi ||
      circulation.gamma.rows() != static_cast<Eigen::Index>(x.size()) ||
      circulation.gamma.cols() != static_cast<Eigen::Index>(psi.size())) {
    throw InputError("free wake", "circulation",
                     "grid differs from the one the wake influence was built for");
  }
  const std::vector<double> tables = circulationTables(circulation, sheet_group, trailers);
  Eigen::MatrixXd lambda(circulation.gamma.rows(), circulation.gamma.cols());
  for (std::size_t k = 0; k < psi.size(); ++k) {
    const std::vector<StrengthRef>& refs = source[k];
    Eigen::VectorXd strength(static_cast<Eigen::Index>(refs.size()));
    for (std::size_t s = 0; s < refs.size(); ++s)
      strength(static_cast<Eigen::Index>(s)) = evaluate(refs[s], tables);
    lambda.col(static_cast<Eigen::Index>(k)) = -(axial[k] * strength);
  }
  if (!far_source.empty()) {
    Eigen::VectorXd gamma(static_cast<Eigen::Index>(far_source.size()));
    for (std::size_t c = 0; c < far_source.size(); ++c)
      gamma(static_cast<Eigen::Index>(c)) = farGamma(far_source[c], tables, toInt(psi.size()));
    for (std::size_t k = 0; k < psi.size(); ++k)
      lambda.col(static_cast<Eigen::Index>(k)) -= far_axial[k] * gamma;
  }
  if (hasNearWake())
    lambda.reshaped() += toStations(near_points * circulation.gamma.reshaped());
  return lambda;
}

Eigen::VectorXd WakeInfluence::toStations(const Eigen::VectorXd& at_points) const {
  const Eigen::Index np = to_stations.cols(), nx = to_stations.rows();
  const auto na = static_cast<Eigen::Index>(psi.size());
  Eigen::VectorXd out(nx * na);
  for (Eigen::Index k = 0; k < na; ++k)
    out.segment(k * nx, nx).noalias() = to_stations * at_points.segment(k * np, np);
  return out;
}

Eigen::MatrixXd WakeInfluence::nearMatrix() const {
  if (!hasNearWake())
    return {};
  const Eigen::Index np = to_stations.cols(), nx = to_stations.rows();
  const auto na = static_cast<Eigen::Index>(psi.size());
  Eigen::MatrixXd near(nx * na, near_points.cols());
  for (Eigen::Index k = 0; k < na; ++k)
    near.middleRows(k * nx, nx).noalias() = to_stations * near_points.middleRows(k * np, np);
  return near;
}

Eigen::MatrixXd WakeInfluence::implicitInflow(const CirculationGrid& circulation) const {
  Eigen::MatrixXd lambda = inducedInflow(circulation);
  if (!hasNearWake() || circulation.induced.size() == 0)
    return lambda;
  if (circulation.induced.rows() != circulation.gamma.rows() ||
      circulation.induced.cols() != circulation.gamma.cols() ||
      circulation.sensitivity.rows() != circulation.gamma.rows() ||
      circulation.sensitivity.cols() != circulation.gamma.cols()) {
    throw InputError("free wake", "circulation.sensitivity",
                     "the induced inflow and the sensitivity must have the shape of gamma");
  }
  // (I - N S) lambda = far + N gamma - N S induced = rhs, S = diag(sensitivity), with N = A B:
  // A = the block-diagonal interpolation from the lattice points to the stations, B =
  // near_points. By the Woodbury identity (I - A B S)^-1 = I + A (I - B S A)^-1 B S, so the
  // factorised matrix has the lattice's size (20 x 36 points) rather than the grid's (38 x 36).
  const Eigen::VectorXd s = circulation.sensitivity.reshaped();
  const Eigen::MatrixXd bs = near_points * s.asDiagonal();
  const Eigen::Index np = to_stations.cols(), nx = to_stations.rows();
  const auto na = static_cast<Eigen::Index>(psi.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Identity(np * na, np * na);
  for (Eigen::Index k = 0; k < na; ++k)
    system.middleCols(k * np, np).noalias() -= bs.middleCols(k * nx, nx) * to_stations;
  const Eigen::VectorXd rhs = lambda.reshaped() - toStations(bs * circulation.induced.reshaped());
  lambda.reshaped() = rhs + toStations(system.partialPivLu().solve(bs * rhs));
  return lambda;
}

FreeWake::FreeWake(const FreeWakeConfig& config, numerics::ThreadPool* pool)
    : config_(config), pool_(pool) {
  config_.validate();
  const model::FreeWakeSettings& s = config_.settings;
  azimuths_ = wholeSteps(kTwoPi, s.dpsi);
  free_nodes_ = toInt(static_cast<std::size_t>(std::lround(s.wake_turns * azimuths_))) + 1;
  nodes_ = free_nodes_ +
           toInt(static_cast<std::size_t>(std::lround(config_.far_wake_turns * azimuths_)));
}

bool FreeWake::fitsGrid(const TipVortexGeometry& geometry) const {
  return geometry.azimuths == azimuths_ && geometry.nodes == nodes_ &&
         geometry.free_nodes == free_nodes_ &&
         geometry.markers.size() == toSize(azimuths_ * nodes_) && allFinite(geometry.markers);
}

FreeWakeSolution FreeWake::solve(const InflowState& state, const TipVortexGeometry* warm_start,
                                 std::optional<double> tolerance) const {
  const std::string source = "free wake";
  state.validate(source);
  if (!state.circulation)
    throw InputError(source, "circulation", "the free wake needs the bound circulation");
  checkGrid(*state.circulation, config_, source);
  if (azimuths_ % state.blades != 0) {
    throw InputError(source, "dpsi",
                     "the " + std::to_string(azimuths_) +
                         " wake azimuth steps must be a multiple of the blade count " +
                         std::to_string(state.blades));
  }
  const MomentumSolution momentum = solveMomentumInflowOrThrow(state, MomentumOptions{});
  const Setup s = makeSetup(config_, pool_, azimuths_, free_nodes_, nodes_, state,
                            momentum.induced_lambda, config_.sheet_trailers);

  FreeWakeSolution solution;
  solution.momentum_lambda0 = momentum.induced_lambda;
  TipVortexGeometry& geometry = solution.geometry;
  geometry.azimuths = azimuths_;
  geometry.nodes = nodes_;
  geometry.free_nodes = free_nodes_;
  geometry.dpsi = s.dpsi;
  std::vector<Eigen::Vector3d>& r = geometry.markers;
  if (warm_start != nullptr && !warm_start->empty()) {
    if (!fitsGrid(*warm_start)) {
      throw InputError(source, "warm_start",
                       "geometry does not match the wake grid or is not finite");
    }
    r = warm_start->markers;
  } else {
    // The prescribed rigid wake: the tip path convected with the free stream and lambda_0.
    r.resize(toSize(azimuths_ * nodes_));
    for (int i = 0; i < azimuths_; ++i) {
      for (int j = 0; j < nodes_; ++j) {
        const double age = j * s.dpsi;
        r[s.at(i, j)] = s.rigid(config_.tip_radius, (i - j) * s.dpsi, age);
      }
    }
  }

  const model::FreeWakeSettings& settings = config_.settings;
  const double omega = settings.relaxation;
  const double converged_rms = tolerance.value_or(settings.tolerance);
  if (!(converged_rms > 0.0))
    throw InputError(source, "tolerance", "must be positive");
  std::vector<Eigen::Vector3d> v_old, v_pred, r_pred, r_new;
  markerVelocities(s, r, v_old);
  std::vector<Eigen::Vector3d> far = farWakeMarkerVelocities(s, r);
  addTo(v_old, far);
  for (int iteration = 1; iteration <= settings.max_iterations; ++iteration) {
    march(s, v_old, r_pred);
    if (!allFinite(r_pred))
      throwDiverged(state, iteration, "non-finite predicted marker position");
    const double predicted = rmsChange(s, r_pred, r);
    if (!(predicted <= config_.divergence_rms)) {
      throwDiverged(state, iteration,
                    "predictor RMS change " + std::to_string(predicted) + " R above the limit " +
                        std::to_string(config_.divergence_rms) + " R");
    }
    markerVelocities(s, r_pred, v_pred);
    addTo(v_pred, far);
    for (std::size_t m = 0; m < v_pred.size(); ++m)
      v_pred[m] = omega * v_pred[m] + (1.0 - omega) * v_old[m];
    march(s, v_pred, r_new);
    if (!allFinite(r_new))
      throwDiverged(state, iteration, "non-finite marker position");
    const double change = rmsChange(s, r_new, r);
    solution.iterations = iteration;
    solution.rms_change = change;
    solution.rms_history.push_back(change);
    if (!(change <= config_.divergence_rms)) {
      throwDiverged(state, iteration,
                    "RMS change " + std::to_string(change) + " R above the limit " +
                        std::to_string(config_.divergence_rms) + " R");
    }
    r.swap(r_new);
    if (change < converged_rms) {
      solution.converged = true;
      break;
    }
    if (iteration < settings.max_iterations) {
      markerVelocities(s, r, v_old);
      far = farWakeMarkerVelocities(s, r);
      addTo(v_old, far);
    }
  }

  solution.influence = buildInfluence(s, geometry, *state.circulation);
  solution.induced_lambda = solution.influence.implicitInflow(*state.circulation);
  if (!solution.induced_lambda.allFinite())
    throwDiverged(state, solution.iterations, "non-finite inflow at the blade");
  return solution;
}

double FreeWake::meanInflowBetweenBlades(const InflowState& state,
                                         const TipVortexGeometry& geometry, int radii) const {
  const std::string source = "free wake";
  state.validate(source);
  if (!state.circulation)
    throw InputError(source, "circulation", "the mean inflow needs the bound circulation");
  checkGrid(*state.circulation, config_, source);
  if (!fitsGrid(geometry) || azimuths_ % state.blades != 0 || radii < 1)
    throw InputError(source, "geometry", "not a geometry of this wake's grid, or no radii");
  const MomentumSolution momentum = solveMomentumInflowOrThrow(state, MomentumOptions{});
  const Setup s = makeSetup(config_, pool_, azimuths_, free_nodes_, nodes_, state,
                            momentum.induced_lambda, config_.sheet_trailers);
  SegmentBuffer segments;
  PointBuffer points;
  VelocityBuffer velocity;
  std::vector<Eigen::Vector3d> tip;
  double sum = 0.0, area = 0.0;
  const double dr = config_.tip_radius / radii;
  const std::vector<FarWakeCylinder> cylinders = farWakeCylinders(s, geometry.markers);
  std::vector<Eigen::Vector3d> where;
  for (int g = 0; g < s.groups; ++g) {
    segments = s.fixed[toSize(g)];
    points.clear();
    where.clear();
    for (int b = 0; b < s.blades; ++b) {
      const int i = g + b * s.groups;
      addWakeOfBlade(s, geometry.markers, i, s.nodes - 1, 1, tip, segments);
      const double between = (i + 0.5 * s.groups) * s.dpsi;
      for (int n = 0; n < radii; ++n)
        where.push_back(s.bladePoint((n + 0.5) * dr, between));
    }
    for (const Eigen::Vector3d& p : where)
      points.add(p);
    inducedVelocity(segments, points, velocity, s.pool);
    std::vector<Eigen::Vector3d> at(points.size());
    for (std::size_t p = 0; p < at.size(); ++p)
      at[p] = velocity.at(p);
    addFarWake(s, cylinders, where, at);
    std::size_t p = 0;
    for (int b = 0; b < s.blades; ++b) {
      for (int n = 0; n < radii; ++n) {
        const double weight = (n + 0.5) * dr;
        sum -= weight * at[p++].z();
        area += weight;
      }
    }
  }
  return sum / area;
}

void writeTipVortexCsv(std::ostream& out, const TipVortexGeometry& geometry) {
  const double deg = 180.0 / pi;
  out << "psi_deg,age_deg,x,y,z,far\n";
  for (int i = 0; i < geometry.azimuths; ++i) {
    for (int j = 0; j < geometry.nodes; ++j) {
      const Eigen::Vector3d& p = geometry.marker(i, j);
      out << i * geometry.dpsi * deg << ',' << j * geometry.dpsi * deg << ',' << p.x() << ','
          << p.y() << ',' << p.z() << ',' << (j >= geometry.free_nodes ? 1 : 0) << '\n';
    }
  }
}

}  // namespace rotorstudio::inflow

#pragma once
// Free vortex wake of the rotor (docs/model.md section 6; docs/free_wake.md has every modelling
// choice and the numbers behind it). Model units: lengths by R, time by 1/Omega (wake age zeta and
// azimuth psi in radians), velocity by Omega R, circulation by Omega R^2.
//
// Frames (docs/model.md section 1): hub/shaft axes, x aft (downstream), y to starboard, z up. The
// rotor turns counter-clockwise seen from above; the reference blade at azimuth psi lies along (cos
// psi, sin psi, 0) (psi = 0 points aft, psi = 90 deg is the advancing side), so a point at radius r
// on it is r (cos psi, sin psi, 0) plus the height z(r, psi) of the circulation grid
// (CirculationGrid::height: precone and flap deflection; none means the shaft plane); blade k
// sits at psi + 2 pi k / Nb. The free stream relative to the rotor is, in shaft axes,
//   V_inf = (mu, 0, -mu tan(alpha_s)),
// so that the through-flow mu tan(alpha_s) is positive down, and the induced inflow
// lambda_i = -w (w the induced z velocity) adds to it: lambda = mu tan(alpha_s) + lambda_i.
//
// Vortex system of each blade:
// - a tip vortex released at r = tip_radius, of strength Gamma_tip(psi_release) = the bound
//   circulation of largest magnitude over the span (its sign kept) at the blade azimuth where it
//   left the blade; its core is Vatistas n = 2 with r_c(zeta) = sqrt(r_c0^2 + 4 alpha_L delta nu
//   zeta), r_c0 = core_radius_chords * chord (vortex_core.hpp);
// - the bound vortex, a lifting line from root_cutout to tip_radius carrying the local bound
//   circulation inboard of the peak station and the peak value outboard of it (so that it joins
//   the tip vortex without a jump), core bound_core_chords * chord (the chordwise spread of lift);
// - the inboard trailed sheet: the trailed vorticity Gamma_(m-1) - Gamma_m at the station
//   boundaries inboard of the peak (the root cut-out and the midpoints between stations; together
//   -Gamma_peak), lumped into sheet_trailers trailers at fixed radii rho (bands of equal width,
//   sheetBands). Its geometry is
//   prescribed from the free tip vortex: the rigid-wake position (released on the blade, convected
//   with V_inf and the mean momentum inflow (0, 0, -lambda_0) of state.ct) plus rho / tip_radius
//   times the tip vortex's distortion from its own rigid-wake position, so that it contracts and
//   descends with the tip vortex. It starts at the near-wake cut (near_wake_cut; the first part
//   behind each blade is the unsteady aerodynamic model's, docs/model.md section 6) and runs to the
//   end of the wake; a core of half the trailer spacing smooths it.
// - with far_wake_cylinder, the wake beyond the last marker: the tip vortex's and each sheet
//   trailer's helices as semi-infinite cylinders of tangential vorticity (vortex_cylinder.hpp),
//   convected with the free stream and their own far-wake velocity.
// The tip-vortex geometry r(psi, zeta) on the grid psi_i = i dpsi (i < N_psi = 2 pi / dpsi),
// zeta_j = j dpsi (j <= N_zeta = wake_turns N_psi) satisfies the wake transport equation
//   dr/dpsi + dr/dzeta = V_inf + v_induced(r),   r(psi, 0) = tip of the blade at psi,
// periodic in psi. It is solved by the pseudo-implicit predictor-corrector relaxation of Bagai &
// Leishman (1995, J. Aircraft 32(6); Leishman 2006, ch. 10): the five-point central difference
// about the cell centre, which for d psi = d zeta reduces to
//   r(i, j) = r(i - 1, j - 1) + d psi [V_inf + (v(i-1, j-1) + v(i-1, j) + v(i, j-1) + v(i, j)) /
//   4],
// swept in age from the blade. Per iteration n: the predictor sweeps with the velocities at the
// previous geometry, v_old = v(r^(n-1)); the velocities v_pred are computed at the predicted
// geometry; the corrector sweeps with omega v_pred + (1 - omega) v_old (omega = relaxation). The
// iteration stops when the RMS marker displacement between iterations (over the free markers, in
// R) is below the tolerance. Optionally far_wake_turns more turns are appended and kept rigid
// (a hover boundary condition, after Bhagwat & Leishman): each far-wake marker repeats the
// induced displacement of the same step one turn earlier in its swirl and axial components, not
// its contraction (so in hover the far wake is a helix at the last free turn's radius, descending
// at its rate), plus the free stream; they induce velocity but are not solved for.
// The velocity at a marker is that of every element of every blade: all tip vortices (free and
// far), bound vortices and the sheets up to the age sheet_on_wake_age (in segments of about
// 30 deg), the sheets from the near-wake cut; with NearWake::Trailers every blade's near-wake
// trailers up to the cut and its tip vortex from there, the vortex system the blades see.
//
// Inflow at the blade: lambda_i(x_j, psi_k) on the aerodynamic grid of the circulation, from the
// Biot-Savart sum of every element of every blade except the reference blade's own bound vortex
// (zero on its own line anyway), with the near wake before the cut as NearWake says. Every
// element has a core of at least blade_core_chords * chord (the lifting line averages a passing
// vortex over its chord) except the reference blade's own near-wake trailers, which keep the tip
// vortex's core (their collocation points lie between them: the discrete lifting line). Wake
// geometry at an azimuth between two wake steps is interpolated linearly in time, the age-0 marker
// put exactly at the tip. It is stored as influence coefficients (axial velocity per unit strength
// of every segment, and each segment's strength as an interpolation in the circulation tables), so
// inducedInflow() re-evaluates it for a new circulation with the geometry frozen at the cost of a
// matrix-vector product (plus, for the near wake's implicit step, one dense LU of the grid's
// size).
//
// Failure: a marker that leaves the finite numbers, or an RMS change above divergence_rms, throws
// InflowNotConverged (momentum_inflow.hpp) naming the iteration, the change and the rotor state;
// no NaN is ever returned. Running out of iterations is not an error here: the solution says
// converged = false (FreeWakeInflow turns that into InflowNotConverged).
#include <cstddef>
#include <iosfwd>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rotorstudio/inflow/inflow_state.hpp"
#include "rotorstudio/inflow/vortex_core.hpp"
#include "rotorstudio/inflow/vortex_cylinder.hpp"
#include "rotorstudio/model/analysis_settings.hpp"

namespace rotorstudio::numerics {
class ThreadPool;
}

namespace rotorstudio::inflow {

// What the blade sees of the wake between its trailing edge and the near-wake cut.
enum class NearWake {
  // Every blade's tip vortex from age 0; the inboard sheet only from the cut (a lumped near
  // wake, kept for the hover checks that compare it).
  TipVortex,
  // Every blade's trailed vorticity from the nodes of the near-wake lattice (nearWakeLattice)
  // from age 0 to the cut, in near_wake_substeps segments per wake step, each following the tip
  // vortex's distortion scaled by its radius (as the sheet); the rolled-up tip vortex and the
  // sheet from the cut on, for the blades and for the tip-vortex markers alike (the markers
  // before the cut trace the tip trailer's path and carry no vortex of their own). The discrete
  // lifting line: it resolves the tip loss, and, with the circulation's sensitivity, it is
  // solved implicitly with the blade's response (WakeInfluence::implicitInflow). What the
  // evaluation uses.
  Trailers,
};

struct FreeWakeConfig {
  model::FreeWakeSettings settings;  // dpsi, wake_turns, core, relaxation, tolerance, iterations
  double chord = 0.055;              // c/R, for the core radii
  double root_cutout = 0.2;          // r/R: root end of the bound vortex, innermost trailer
  double tip_radius = 1.0;           // r/R: tip-vortex release point, outer end of the bound vortex
  // nu / (Omega R^2); the default is air (kAirKinematicViscosity) on the baseline rotor
  // (Omega = 40.1 rad/s, R = 4.94 m): 1.49e-8.
  double viscosity = modelViscosity(kAirKinematicViscosity, 40.1, 4.94);
  // Near-wake cut: the inboard sheet starts at the first wake node at or beyond this age; what
  // lies before it is chosen by near_wake.
  double near_wake_cut = std::numbers::pi / 6.0;
  NearWake near_wake = NearWake::TipVortex;
  int near_wake_substeps = 4;  // segments per wake step of the near-wake trailers at the blades
  // The near-wake trailers' own lifting line (nearWakeLattice): panels between the root cut-out
  // and the tip, and the initial core of the reference blade's own trailers as a fraction of the
  // narrower panel beside each trailer.
  int near_wake_panels = 20;
  double near_wake_core_spacing = 0.25;
  // Near-wake trailers only at the lattice nodes rho whose slowest tangential speed over the
  // revolution, rho - mu (Omega R), is at least this; inboard of them the near wake is cut. The
  // evaluation takes 0, the whole span: on the lattice the implicit step converges there too
  // (on the airload stations' boundaries it had not, with unsteady aerodynamics).
  double near_wake_min_speed = 0.2;
  int sheet_trailers = 5;  // lumped trailers of the inboard sheet
  // The sheet acts on the blades over the whole wake length and on the tip-vortex markers up to
  // this wake age (>= the cut; infinity: the whole wake). Shortening it trades fidelity (the
  // sheet's pull on the tip vortex: docs/free_wake.md) for speed.
  double sheet_on_wake_age = std::numeric_limits<double>::infinity();
  double bound_core_chords = 0.5;  // core of the bound vortices (the chordwise spread of lift)
  // Smallest core, in chords, of any wake element seen by the blade (lifting-line averaging).
  double blade_core_chords = 0.5;
  double far_wake_turns = 0.0;  // rigid turns after the free wake (needs wake_turns >= 1)
  // The wake beyond its last marker as semi-infinite vortex cylinders (free_wake.cpp,
  // farWakeCylinders): every one acts on the blades, the tip vortex's on the markers too.
  bool far_wake_cylinder = false;
  double divergence_rms = 0.5;  // RMS change (R) taken as a blow-up

  // Throws InputError(source, field, problem): dpsi must divide 2 pi into a whole number of
  // steps (>= 4), wake_turns give at least one step, core radius > 0, delta >= 0, relaxation in
  // (0, 1], tolerance > 0, max_iterations >= 1, chord > 0, 0 <= root_cutout < tip_radius,
  // viscosity >= 0, 0 <= near_wake_cut <= sheet_on_wake_age, sheet_trailers >= 1,
  // near_wake_substeps >= 1, core chords
  // >= 0, far_wake_turns >= 0 (> 0 needs wake_turns >= 1), divergence_rms > 0.
  void validate(const std::string& source = "free wake") const;
};

// Tip-vortex markers of the reference blade: marker(i, j) at wake time psi_i = i dpsi and age
// zeta_j = j dpsi; j < free_nodes are solved for, the rest is the rigid far wake. The other
// blades' wakes are the same shape shifted in time: blade k at psi_i has the markers of time
// i + k N_psi / Nb.
struct TipVortexGeometry {
  int azimuths = 0;    // N_psi
  int nodes = 0;       // markers per azimuth (ages 0 .. nodes - 1)
  int free_nodes = 0;  // N_zeta + 1
  double dpsi = 0.0;
  std::vector<Eigen::Vector3d> markers;  // [i * nodes + j]

  const Eigen::Vector3d& marker(int i, int j) const;
  bool empty() const { return markers.empty(); }
};

// Influence coefficients of a frozen wake on the aerodynamic grid (see header comment).
struct WakeInfluence {
  // Where a segment's strength comes from: weight0 * table[index0] + weight1 * table[index1] in
  // the circulation tables of circulationTables().
  struct StrengthRef {
    int index0 = 0, index1 = 0;
    double weight0 = 0.0, weight1 = 0.0;
  };
  std::vector<double> x, psi;  // the aerodynamic grid it was built for
  int blades = 0;
  int trailers = 0;                              // sheet bands of circulationTables()
  std::vector<int> sheet_group;                  // the band of each station boundary
  std::vector<Eigen::MatrixXd> axial;            // per psi[k]: x.size() x segments
  std::vector<std::vector<StrengthRef>> source;  // per psi[k]: one per segment
  // NearWake::Trailers: the near wake's lambda_i at the lattice points (NearWakeLattice::point),
  // near_points * vec(gamma), vec column-major (gamma index j + k * x.size(), point index
  // p + k * points); at the stations through to_stations (NearWakeLattice::to_stations) at each
  // azimuth. It is linear in the circulation. Both empty otherwise.
  Eigen::MatrixXd near_points;
  Eigen::MatrixXd to_stations;
  bool hasNearWake() const { return near_points.size() != 0; }
  // The near wake at the stations, lambda_i = nearMatrix() * vec(gamma) (x.size() psi.size()
  // square; empty without a near wake): assembled for checks, the solves use the factors.
  Eigen::MatrixXd nearMatrix() const;
  // Point values (p + k * points) interpolated to the stations at every azimuth (j + k * x.size()).
  Eigen::VectorXd toStations(const Eigen::VectorXd& at_points) const;
  // The far-wake cylinders (FreeWakeConfig::far_wake_cylinder): per psi[k], x.size() x cylinders,
  // the axial velocity per unit tangential vorticity; each cylinder's vorticity is
  // per_gamma times the sum of its table block (the mean circulation over the release azimuths
  // times Nb / h, signed by the helices' sense about the axis). Empty without cylinders.
  struct FarStrength {
    int block = 0;  // tables [block * Na, (block + 1) * Na)
    double per_gamma = 0.0;
  };
  std::vector<Eigen::MatrixXd> far_axial;
  std::vector<FarStrength> far_source;

  // lambda_i(x_j, psi_k) that a circulation on the same grid induces (InputError otherwise).
  Eigen::MatrixXd inducedInflow(const CirculationGrid& circulation) const;
  // The next inflow for the blade. Without a near wake, or without circulation.induced and
  // .sensitivity, inducedInflow(). Otherwise one Newton step on the near wake: the blade is
  // expected to answer lambda with gamma + S (lambda - induced) (S = sensitivity), so
  //   (I - N S) lambda = far(gamma) + N gamma - N S induced,
  // with the far wake explicit. A fixed point (induced = the result) is the same whatever S;
  // a plain substitution would diverge, since the loop gain N S of trailers 0.01-0.05 R apart
  // exceeds 1 near the tip.
  Eigen::MatrixXd implicitInflow(const CirculationGrid& circulation) const;
};

struct FreeWakeSolution {
  TipVortexGeometry geometry;
  int iterations = 0;       // PIPC iterations done
  double rms_change = 0.0;  // RMS marker change of the last iteration, R
  bool converged = false;   // rms_change < tolerance
  std::vector<double> rms_history;
  double momentum_lambda0 = 0.0;  // lambda_0 convecting the sheet (from state.ct)
  // lambda_i(x_j, psi_k) on the circulation grid, positive down: influence.implicitInflow of the
  // circulation solved for.
  Eigen::MatrixXd induced_lambda;
  WakeInfluence influence;

  // = influence.implicitInflow(circulation): new circulation, same geometry.
  Eigen::MatrixXd inducedInflow(const CirculationGrid& circulation) const {
    return influence.implicitInflow(circulation);
  }
};

class FreeWake {
 public:
  // Validates the configuration (InputError). pool (not owned, may be nullptr for the calling
  // thread only) runs the Biot-Savart sums; it must outlive this object.
  explicit FreeWake(const FreeWakeConfig& config, numerics::ThreadPool* pool = nullptr);

  // Solves the wake for state (state.circulation required; the state, the circulation grid and
  // N_psi divisible by state.blades are checked: InputError). warm_start, if given and not empty,
  // is the first iterate (a geometry of an earlier solve: InputError if its grid differs);
  // otherwise the prescribed rigid wake (tip path convected with V_inf and lambda_0) starts it.
  // The geometry converges at an RMS change below `tolerance` (R), the settings' tolerance if
  // not given.
  FreeWakeSolution solve(const InflowState& state, const TipVortexGeometry* warm_start = nullptr,
                         std::optional<double> tolerance = std::nullopt) const;

  // The time-mean induced inflow lambda_i = -w, area-weighted over the disk, at points midway
  // between neighbouring blades: at every wake azimuth step, `radii` equal rings from the axis
  // to the tip at the azimuth halfway to the next blade, on the surface the blades sweep
  // (CirculationGrid::height). Every element of every blade acts there, the near wakes through
  // the tip vortex's core, the bound vortices through theirs. Momentum theory's mean inflow
  // (Glauert's CT / (2 sqrt(mu^2 + lambda^2))) is its estimate: the blades' own sampled mean
  // lies above it. state and geometry as for solve()'s result (InputError otherwise).
  double meanInflowBetweenBlades(const InflowState& state, const TipVortexGeometry& geometry,
                                 int radii = 40) const;
  // Whether `geometry` is a finite geometry on this wake's grid (what solve() can start from).
  bool fitsGrid(const TipVortexGeometry& geometry) const;
  const FreeWakeConfig& config() const { return config_; }
  int azimuthSteps() const { return azimuths_; }
  int freeNodes() const { return free_nodes_; }
  int nodes() const { return nodes_; }

 private:
  FreeWakeConfig config_;
  numerics::ThreadPool* pool_ = nullptr;
  int azimuths_ = 0, free_nodes_ = 0, nodes_ = 0;
};

// The station boundaries of a lifting line with stations x (strictly increasing): the root
// cut-out, the midpoints between neighbouring stations, the tip radius (x.size() + 1 values).
std::vector<double> stationBoundaries(const std::vector<double>& x, double root_cutout,
                                      double tip_radius);

// The lifting line of the near-wake trailers (NearWake::Trailers), its own rather than the
// airload stations', so that it converges as a discrete lifting line whatever the stations
// (Gauss points cluster at the ends of their segments, 0.002 R apart there): trailers at the
// `panels` + 1 nodes of a full-cosine spacing between the root cut-out and the tip, collocation
// points at the panel middles (half a panel from the nearest trailer, so outside its core), the
// reference blade's own trailer cores `core_spacing` times the narrower adjacent panel. The
// circulation at the points is interpolated linearly from the stations' (held beyond the end
// stations); node m trails Gamma(point m - 1) - Gamma(point m) (the root -Gamma(point 0), the tip
// +Gamma(last point)); the inflow at the points is interpolated back to the stations.
struct NearWakeLattice {
  std::vector<double> node;     // trailer radii, root cut-out to tip (panels + 1)
  std::vector<double> point;    // collocation radii, the panel middles (panels)
  std::vector<double> core;     // initial core of the own trailer at each node
  Eigen::MatrixXd trailed;      // (panels + 1) x stations: trailed circulation per station Gamma
  Eigen::MatrixXd to_stations;  // stations x panels: point values interpolated to the stations
};
// logic_error without stations, panels < 1, an empty span or core_spacing <= 0.
NearWakeLattice nearWakeLattice(const std::vector<double>& x, double root_cutout, double tip_radius,
                                int panels, double core_spacing);

// The inboard sheet lumped into `trailers` bands of equal width between root_cutout and
// tip_radius: band q's trailer at its middle (radius[q]), and the band each station boundary
// m < x.size() trails into (group[m]; stationBoundaries, the tip boundary being the tip
// vortex's). Bands by radius, not by boundary count, so that the sheet's geometry does not
// depend on how the stations are laid out (grouped by count, Gauss points clustered at the ends
// of the composite rule's segments put two of five trailers at r < 0.3 with 20 root stations;
// docs/free_wake.md). A band without a boundary carries no strength.
struct SheetBands {
  std::vector<int> group;
  std::vector<double> radius;
  double width = 0.0;
};
SheetBands sheetBands(const std::vector<double>& x, double root_cutout, double tip_radius,
                      int trailers);

// The circulation tables the strengths refer to, for a grid with Nx stations and Na azimuths
// and the sheet lumped into `trailers` bands (sheet_group: sheetBands' group for the grid's
// radii; logic_error unless one band in [0, trailers) per station):
// [0, Na) Gamma_tip(psi_k), the peak by magnitude with its sign; then one block of Na per band,
// the sum of its boundaries' Gamma_(m-1) - Gamma_m for m <= peak station (Gamma_(-1) = 0); then
// one block of Na per station for the bound vortex (Gamma_j inboard of the peak, Gamma_peak
// outboard).
std::vector<double> circulationTables(const CirculationGrid& circulation,
                                      const std::vector<int>& sheet_group, int trailers);

// Periodic linear interpolation on azimuths psi (strictly increasing, spanning less than one
// revolution; the last interval wraps to psi[0] + 2 pi): value ~ w0 f[k0] + w1 f[k1].
struct AzimuthWeights {
  std::size_t k0 = 0, k1 = 0;
  double w0 = 1.0, w1 = 0.0;
};
AzimuthWeights azimuthWeights(const std::vector<double>& psi, double value);

// CSV of the tip-vortex markers: psi_deg,age_deg,x,y,z,far (far = 1 for far-wake markers), one
// row per marker, azimuth-major.
void writeTipVortexCsv(std::ostream& out, const TipVortexGeometry& geometry);

}  // namespace rotorstudio::inflow

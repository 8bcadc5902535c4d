#include "evaluation_json.hpp"

#include <complex>
#include <numbers>

#include "rotorstudio/optim/objectives.hpp"

namespace rotorstudio::cli {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

nlohmann::json loadsJson(const loads::LoadVector& v) {
  nlohmann::json j;
  for (std::size_t i = 0; i < 6; ++i)
    j[loads::kLoadNames[i]] = v[i];
  return j;
}

nlohmann::json stabilityJson(const aeroelastic::BladeStability& s) {
  if (!s.failure.empty())
    return {{"failure", s.failure}};
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : s.floquet.modes) {
    modes.push_back(
        {{"kind", structure::toString(s.kinds.at(static_cast<std::size_t>(m.dominant_mode)))},
         {"basis_mode", m.dominant_mode + 1},
         {"frequency_per_rev", m.frequency},
         {"decay_rate", m.decay_rate},
         {"damping_ratio", m.damping_ratio},
         {"multiplier_abs", std::abs(m.multiplier)}});
  }
  return {{"verdict", response::toString(s.floquet.verdict())},
          {"neutral_decay_rate", response::kNeutralDecayRate},
          {"largest_multiplier", s.floquet.largest_multiplier},
          {"modes", modes}};
}

nlohmann::json toJson(const aeroelastic::Evaluation& e, std::optional<double> minmax) {
  const auto& c = e.trim.controls;
  nlohmann::json vib;
  for (std::size_t i = 0; i < 6; ++i) {
    vib[loads::kLoadNames[i]] = {{"cos", e.vibratory.harmonic[i].cos},
                                 {"sin", e.vibratory.harmonic[i].sin},
                                 {"amplitude", e.vibratory.amplitude[i]},
                                 {"normalized", e.vibratory.normalized[i]}};
  }
  nlohmann::json azimuth;
  std::vector<double> psi_deg;
  for (double p : e.psi)
    psi_deg.push_back(p * kDeg);
  azimuth["psi_deg"] = psi_deg;
  for (std::size_t i = 0; i < 6; ++i)
    azimuth[loads::kLoadNames[i]] = loads::component(e.hub_loads, i);
  std::vector<double> torsion_deg;
  for (double t : e.tip_torsion)
    torsion_deg.push_back(t * kDeg);
  nlohmann::json out = {{"converged", e.converged},
                        {"failure", e.failure},
                        {"iterations", e.trim_iterations},
                        {"response_solves", e.response_solves},
                        {"wall_ms", e.wall_ms},
                        {"response", e.response.summary()},
                        {"trim",
                         {{"theta0_deg", c.theta0 * kDeg},
                          {"theta1c_deg", c.theta1c * kDeg},
                          {"theta1s_deg", c.theta1s * kDeg},
                          {"shaft_tilt_deg", c.shaft_tilt * kDeg},
                          {"shaft_roll_deg", c.shaft_roll * kDeg},
                          {"tail_rotor_thrust", e.trim.tail_thrust},
                          {"ct", e.trim.ct},
                          {"beta0_deg", e.trim.beta0 * kDeg},
                          {"beta1c_deg", e.trim.beta1c * kDeg},
                          {"beta1s_deg", e.trim.beta1s * kDeg},
                          {"residual", e.trim.residual}}},
                        {"inflow",
                         {{"model", e.inflow.model},
                          {"lambda0", e.inflow.lambda0},
                          {"kx", e.inflow.kx},
                          {"ky", e.inflow.ky},
                          {"mean_lambda_i", e.inflow.mean_lambda_i}}},
                        {"wake",
                         {{"used", e.wake.used},
                          {"couplings", e.wake.couplings},
                          {"iterations", e.wake.iterations},
                          {"rms_change", e.wake.rms_change},
                          {"inflow_change", e.wake.inflow_change},
                          {"disk_mean_lambda_i", e.wake.disk_mean_lambda_i},
                          {"momentum_lambda_i", e.wake.momentum_lambda_i}}},
                        {"performance",
                         {{"ct", e.performance.ct},
                          {"cq", e.performance.cq},
                          {"cp", e.performance.cp},
                          {"cp_induced", e.performance.cp_induced},
                          {"induced_power_factor", e.performance.induced_power_factor}}},
                        {"hub_loads",
                         {{"units", "model units: forces m0 Omega^2 R^2, moments m0 Omega^2 R^3"},
                          {"steady", loadsJson(e.vibratory.steady)},
                          {"vibratory", vib}}},
                        {"hub_loads_azimuth", azimuth},
                        {"tip_response",
                         {{"psi_deg", psi_deg},
                          {"flap", e.tip_flap},
                          {"lag", e.tip_lag},
                          {"torsion_deg", torsion_deg}}}};
  if (e.stability)
    out["stability"] = stabilityJson(*e.stability);
  if (minmax) {
    out["objectives"] = {{"euclidean", optim::euclideanObjective(e.vibratory.normalized)},
                         {"minmax", *minmax}};
  }
  return out;
}

}  // namespace rotorstudio::cli

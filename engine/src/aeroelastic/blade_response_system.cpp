#include "rotorstudio/aeroelastic/blade_response_system.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "rotorstudio/aero/kirchhoff.hpp"

namespace rotorstudio::aeroelastic {

BladeResponseSystem::BladeResponseSystem(const structure::BladeModel& blade,
                                         const structure::ModalBasis& basis,
                                         const BladeAirloads& airloads,
                                         const inflow::InflowModel& inflow,
                                         const OperatingPoint& op, double mu)
    : BladeResponseSystem(blade,
                          std::make_shared<const ModalBlade>(blade, basis, airloads.stations()),
                          airloads, inflow, op, mu) {}

BladeResponseSystem::BladeResponseSystem(const structure::BladeModel& blade,
                                         std::shared_ptr<const ModalBlade> modal,
                                         const BladeAirloads& airloads,
                                         const inflow::InflowModel& inflow,
                                         const OperatingPoint& op, double mu)
    : blade_(blade),
      modal_(std::move(modal)),
      airloads_(airloads),
      inflow_(inflow),
      op_(op),
      mu_(mu) {
  if (!modal_ || modal_->stationCount() != airloads.stations().size() ||
      modal_->phi.rows() != blade.dofCount()) {
    throw std::invalid_argument(
        "BladeResponseSystem: the modal blade does not fit the blade or the airloads");
  }
}

structure::BladeKinematics BladeResponseSystem::kinematics(double psi) const {
  structure::BladeKinematics kin;
  kin.pitch = op_.pitch(psi);
  kin.pitch_rate = op_.pitchRate(psi);
  kin.pitch_accel = op_.pitchAccel(psi);
  return kin;
}

BladeState BladeResponseSystem::bladeState(const response::ModalPoint& point) const {
  // The axial equations S_u = K_uu u + g(other DOFs) = 0 hold along the trajectory, so with the
  // modal rates alone in q', q'' (axial rates zero), u = -K_uu^-1 S_u, u' = -K_uu^-1 dS_u/dpsi
  // and u'' = -K_uu^-1 d2S_u/dpsi2 (g does not depend on u).
  BladeState s{point.psi, modal_->q_static + modal_->phi * point.p, modal_->phi * point.pd,
               modal_->phi * point.pdd};
  const structure::AxialForceRates f =
      modal_->axial_force.rates(point.p, point.pd, point.pdd, kinematics(point.psi));
  const auto na = static_cast<Eigen::Index>(modal_->axial.size());
  Eigen::Matrix<double, Eigen::Dynamic, 3> u(na, 3);        // value, rate, second rate
  u.col(0).noalias() = modal_->axial_compliance * f.value;  // three products with a vector:
  u.col(1).noalias() = modal_->axial_compliance * f.rate;   // cheaper than one through gemm
  u.col(2).noalias() = modal_->axial_compliance * f.second_rate;
  for (Eigen::Index a = 0; a < na; ++a) {
    const Eigen::Index dof = modal_->axial[static_cast<std::size_t>(a)];
    s.q(dof) += u(a, 0);
    s.qd(dof) += u(a, 1);
    s.qdd(dof) += u(a, 2);
  }
  return s;
}

BladeResponseSystem::StationMotions BladeResponseSystem::stationMotions(
    const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const {
  StationMotions m{modal_->station_static, Eigen::VectorXd()};
  m.s.noalias() += modal_->station_map * p;
  m.sd.noalias() = modal_->station_map * pd;
  return m;
}

void BladeResponseSystem::beginIteration(const std::vector<response::ModalPoint>& trajectory) {
  if (iteration_hook_)
    iteration_hook_();
  if (!airloads_.unsteady() || trajectory.empty())
    return;
  const std::size_t n = trajectory.size(), stations = modal_->stationCount();
  std::vector<StationPoint> motion(n * stations);
  Eigen::VectorXd sdd;
  for (std::size_t k = 0; k < n; ++k) {
    const StationMotions at = stationMotions(trajectory[k].p, trajectory[k].pd);
    sdd.noalias() = modal_->station_map * trajectory[k].pdd;
    for (std::size_t j = 0; j < stations; ++j)
      motion[k * stations + j] = {at.at(j), sdd.segment<6>(6 * static_cast<Eigen::Index>(j))};
  }
  memory_psi_.resize(n);
  memory_.assign(n, std::vector<aero::IndicialState>(stations));
  memory_steps_.assign(n, std::vector<MarchStep>(stations));
  separation_samples_.resize(n * kMemorySubsteps * stations);  // every entry is written below
  // Once around the revolution from a step change at the first point (its start is forgotten by
  // closeRevolution), ending with the step from the last point back to the first.
  std::vector<aero::IndicialState> state(stations);
  {
    const Azimuth at(trajectory[0].psi, op_);
    const StationInflow air = airloads_.stationInflow(at, inflow_, InflowUse::Memory);
    for (std::size_t j = 0; j < stations; ++j)
      airloads_.advanceMemory(j, motion[j].motion, at, mu_, air, 0.0, state[j]);
  }
  const std::vector<aero::IndicialState> start = state;
  for (std::size_t step = 1; step <= n; ++step) {
    const std::size_t k = step % n;
    const double psi = trajectory[k].psi;
    const double previous =
        k == 0 ? trajectory[n - 1].psi - 2.0 * std::numbers::pi : trajectory[k - 1].psi;
    marchMemory(&motion[(step - 1) * stations], &motion[k * stations], previous, psi - previous,
                state, memory_steps_[k], &separation_samples_[k * kMemorySubsteps * stations]);
    memory_psi_[k] = psi;
    memory_[k] = state;
  }
  closeRevolution(start);
}

namespace {

// The cubic Hermite basis on [0, 1]: p(t) = h00 p(0) + h10 d p'(0) + h01 p(1) + h11 d p'(1) over
// a step of length d.
struct HermiteBasis {
  double h00, h10, h01, h11;
  explicit HermiteBasis(double t)
      : h00((2.0 * t - 3.0) * t * t + 1.0),
        h10(((t - 2.0) * t + 1.0) * t),
        h01((3.0 - 2.0 * t) * t * t),
        h11((t - 1.0) * t * t) {}
};

}  // namespace

void BladeResponseSystem::marchMemory(const StationPoint* from, const StationPoint* to,
                                      double psi_from, double dpsi,
                                      std::vector<aero::IndicialState>& state,
                                      std::vector<MarchStep>& steps,
                                      SeparationSample* samples) const {
  // Over S equal sub-steps, x_i = d_i x_(i-1) + g_i (u_i - u_(i-1)): for inputs u_i = b(t_i) du
  // (b a Shape) the whole step is x = D x_0 + G du with D = prod d_i and
  // G <- d_i G + g_i (b(t_i) - b(t_(i-1))).
  const auto shapes = [dpsi](const HermiteBasis& h, double t) {
    std::array<double, kShapeCount> b{};
    b[kRise] = h.h01;
    b[kRiseBump] = h.h01 * (1.0 - t);
    b[kFallBump] = h.h00 * t;
    b[kSlopeIn] = dpsi * h.h11;
    b[kSlopeOut] = dpsi * h.h10;
    b[kSlopeInBump] = dpsi * h.h11 * (1.0 - t);
    b[kSlopeOutBump] = dpsi * h.h10 * t;
    return b;
  };
  std::fill(steps.begin(), steps.end(), MarchStep{});
  const double count = static_cast<double>(kMemorySubsteps);
  using V = aero::MemoryStep::Variable;
  std::array<double, kShapeCount> before = shapes(HermiteBasis(0.0), 0.0);
  for (int i = 1; i <= kMemorySubsteps; ++i) {
    const double t = i / count;
    const HermiteBasis h(t);
    const std::array<double, kShapeCount> now = shapes(h, t);
    const Azimuth at(psi_from + t * dpsi, op_);
    const StationInflow air = airloads_.stationInflow(at, inflow_, InflowUse::Memory);
    for (std::size_t j = 0; j < steps.size(); ++j) {
      const StationMotion& a = from[j].motion;
      const StationMotion& b = to[j].motion;
      const StationMotion m{
          h.h00 * a.s + h.h10 * dpsi * a.sd + h.h01 * b.s + h.h11 * dpsi * b.sd,
          h.h00 * a.sd + h.h10 * dpsi * from[j].sdd + h.h01 * b.sd + h.h11 * dpsi * to[j].sdd};
      const aero::MemoryStep sub =
          airloads_.advanceMemory(j, m, at, mu_, air, dpsi / count, state[j]);
      MarchStep& total = steps[j];
      for (std::size_t v = 0; v < 4; ++v) {
        for (std::size_t s = 0; s < kShapeCount; ++s)
          total.gain[s][v] = sub.decay[v] * total.gain[s][v] + sub.gain[v] * (now[s] - before[s]);
        total.decay[v] *= sub.decay[v];
      }
      const aero::IndicialState& x = state[j];
      samples[static_cast<std::size_t>(i - 1) * steps.size() + j] = {
          x.effectiveAngle(), sub.decay[V::kX], sub.decay[V::kY], sub.ds, sub.reset};
    }
    before = now;
  }
}

namespace {

// x_0 - x_start for the periodic state x_0 = (x_end - P x_start) / (1 - P) of a linear recursion
// whose decays multiply to P around the revolution; zero (the march left as it is) when the
// revolution forgets almost nothing (1 - P at rounding level: a section that barely moves).
double periodicShift(double end, double start, double around) {
  constexpr double kForgetsNothing = 1e-12;
  return 1.0 - around > kForgetsNothing ? (end - start) / (1.0 - around) : 0.0;
}

}  // namespace

void BladeResponseSystem::closeRevolution(const std::vector<aero::IndicialState>& start) {
  const std::vector<SeparationSample>& samples = separation_samples_;
  const std::size_t n = memory_.size(), stations = start.size();
  const aero::IndicialModel& model = *airloads_.indicial();
  using V = aero::MemoryStep::Variable;
  const auto value = [](aero::IndicialState& s, std::size_t v) -> double& {
    return v == V::kX ? s.x : v == V::kY ? s.y : v == V::kCnAlpha ? s.cn_alpha : s.cn_q;
  };
  constexpr auto kSubsteps = static_cast<std::size_t>(kMemorySubsteps);
  std::vector<double> lag_product(n);
  for (std::size_t j = 0; j < stations; ++j) {
    // The linear variables: shift = x_0 - x_start = (x_end - x_start) / (1 - P).
    std::array<double, 4> around{1.0, 1.0, 1.0, 1.0}, shift{};
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t v = 0; v < 4; ++v)
        around[v] *= memory_steps_[k][j].decay[v];
    }
    aero::IndicialState begin = start[j];
    for (std::size_t v = 0; v < 4; ++v)
      shift[v] = periodicShift(value(memory_[0][j], v), value(begin, v), around[v]);
    std::array<double, 4> product{1.0, 1.0, 1.0, 1.0};
    for (std::size_t step = 1; step <= n; ++step) {
      const std::size_t k = step % n;
      for (std::size_t v = 0; v < 4; ++v) {
        product[v] *= memory_steps_[k][j].decay[v];
        value(memory_[k][j], v) += product[v] * shift[v];
      }
    }
    // The separation point over the sub-steps, its target from the periodic X and Y.
    double decay_x = 1.0, decay_y = 1.0;  // since the first point
    const auto target = [&](double alpha_e) {
      return aero::separationPoint(alpha_e - decay_x * shift[V::kX] - decay_y * shift[V::kY],
                                   model.airfoil());
    };
    double from = target(begin.effectiveAngle());
    double f = begin.f, lag = 1.0;
    for (std::size_t step = 1; step <= n; ++step) {
      const std::size_t k = step % n;
      for (std::size_t i = 0; i < kSubsteps; ++i) {
        const SeparationSample& sample = samples[(k * kSubsteps + i) * stations + j];
        decay_x *= sample.decay_x;
        decay_y *= sample.decay_y;
        const double to = target(sample.alpha_e);
        if (sample.reset) {
          f = to;  // the steady state of the reset
          lag = 0.0;
        } else {
          const aero::SeparationLagStep l = model.lagSeparation(f, from, to, sample.ds);
          f = l.f;
          lag *= l.decay;
        }
        from = to;
      }
      memory_[k][j].f = f;
      lag_product[k] = lag;
    }
    const double shift_f = periodicShift(f, begin.f, lag);
    for (std::size_t k = 0; k < n; ++k)
      memory_[k][j].f += lag_product[k] * shift_f;
  }
}

namespace {

void requireFinite(const response::ModalPoint& point) {
  if (!point.p.allFinite() || !point.pd.allFinite() || !point.pdd.allFinite())
    throw std::runtime_error("blade response: non-finite modal state");
}

// The memory inputs of aero::MemoryStep's chains: alpha_3/4 (X and Y), alpha, pitch rate.
Eigen::Vector3d memoryInputs(const aero::IndicialInput& in) {
  return {in.alphaThreeQuarter(), in.alpha, in.pitch_rate};
}

}  // namespace

response::MemoryLinearisation BladeResponseSystem::memoryLinearisation(
    const std::vector<response::ModalPoint>& trajectory) const {
  const std::size_t count = trajectory.size(), stations = modal_->stationCount();
  response::MemoryLinearisation out;
  if (memory_steps_.size() != count || count == 0)
    return out;
  const Eigen::Index n = size();
  const auto rows = static_cast<Eigen::Index>(3 * stations);
  // Per point, stacked over the stations (rows 3 j .. 3 j + 2 for station j): the memory inputs'
  // sensitivity to [p, p'] (3S x 2n), and the residual's sensitivity to the memory variables
  // [X (= Y), cn_alpha, cn_q] (n x 3S); both zero where a station uses no memory.
  struct Local {
    Eigen::MatrixXd inputs, residual_dm;
    std::vector<bool> memory;
  };
  std::vector<Local> local(count);
  const double h = 1e-7, dm = 1e-6;
  for (std::size_t k = 0; k < count; ++k) {
    const response::ModalPoint& point = trajectory[k];
    const Azimuth at(point.psi, op_);
    const StationInflow air = airloads_.stationInflow(at, inflow_);
    Local& l = local[k];
    l.inputs.setZero(rows, 2 * n);
    l.residual_dm.setZero(n, rows);
    l.memory.assign(stations, false);
    const StationMotions motions = stationMotions(point.p, point.pd);
    for (std::size_t j = 0; j < stations; ++j) {
      const StationMotion m = motions.at(j);
      const auto base = airloads_.indicialInput(j, m, at, mu_, air);
      if (!base)
        continue;
      l.memory[j] = true;
      const auto row = static_cast<Eigen::Index>(3 * j);
      const Eigen::Vector3d u0 = memoryInputs(*base);
      // By differences in the station's 12 motion components (fewer than the 2n modal directions),
      // then through the station's map to the modes.
      Eigen::Matrix<double, 3, 12> by_motion;
      for (Eigen::Index c = 0; c < 12; ++c) {
        StationMotion moved = m;
        (c < 6 ? moved.s(c) : moved.sd(c - 6)) += h;
        const auto in = airloads_.indicialInput(j, moved, at, mu_, air);
        by_motion.col(c) =
            in ? Eigen::Vector3d((memoryInputs(*in) - u0) / h) : Eigen::Vector3d::Zero();
      }
      l.inputs.block(row, 0, 3, n).noalias() = by_motion.leftCols<6>() * modal_->stationMap(j);
      l.inputs.block(row, n, 3, n).noalias() = by_motion.rightCols<6>() * modal_->stationMap(j);
      const aero::IndicialState& memory = memory_[k][j];
      const StationLoad g0 = airloads_.stationLoad(j, m, at, mu_, air, &memory);
      for (int v = 0; v < 3; ++v) {
        aero::IndicialState moved = memory;
        (v == 0 ? moved.x : v == 1 ? moved.cn_alpha : moved.cn_q) += dm;
        const StationLoad g = airloads_.stationLoad(j, m, at, mu_, air, &moved);
        l.residual_dm.col(row + v) =
            -airloads_.weights()[j] * (modal_->stationMap(j).transpose() * (g - g0)) / dm;
      }
    }
  }
  // The memory state of the linearisation (memory_linearisation.hpp): the four variables
  // [X, Y, cn_alpha, cn_q] of every station, row 4 j + v; X and Y both act through the residual's
  // X column and on the input alpha_3/4, cn_alpha and cn_q on their own.
  using V = aero::MemoryStep::Variable;
  constexpr std::size_t kVariables = 4;
  const auto m = static_cast<Eigen::Index>(kVariables * stations);
  const auto stateRow = [](std::size_t j, std::size_t v) {
    return static_cast<Eigen::Index>(kVariables * j + v);
  };
  const auto inputRow = [](std::size_t j, std::size_t v) {
    return static_cast<Eigen::Index>(3 * j + (v <= V::kY ? 0 : v - 1));
  };
  out.output.resize(count);
  out.decay.resize(count);
  out.input.resize(count);
  out.direct.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    out.output[i].resize(n, m);
    out.decay[i].resize(m);
    for (std::size_t j = 0; j < stations; ++j) {
      for (std::size_t v = 0; v < kVariables; ++v) {
        out.output[i].col(stateRow(j, v)) = local[i].residual_dm.col(inputRow(j, v));
        out.decay[i](stateRow(j, v)) = memory_steps_[i][j].decay[v];
      }
    }
  }
  // A change of the state at source k changes the march's inputs over the steps into and out of
  // k by J(t) times the Hermite shapes (MarchStep's Shape): dm h01 then h00 = 1 - h01 for the
  // point's own motion change dm (displacement by dp, velocity by dp'), and also dpsi h11 then
  // dpsi h10 for the displacement's change by the velocity's, Phi dp'. J, the inputs' sensitivity
  // to the motion, is taken linear in psi over each step: J(t) = J_k + (1 - t) (J_(k-1) - J_k)
  // into k, J_k + t (J_(k+1) - J_k) out of it. So six chains per station and memory variable,
  // each the change of the memory per unit of its input shape, at k and at k + 1 (after that they
  // only decay: the recursion's e):
  // - the hat, H(k) = G_rise(k), H(k+1) = decay(k+1) H(k) - G_rise(k+1) (h00 = 1 - h01), acting
  //   with J_k;
  // - into, G_risebump(k) then decaying, acting with J_(k-1) - J_k; out, G_fallbump(k+1) at k + 1,
  //   acting with J_(k+1) - J_k;
  // - the same three for the slope shapes (G_slopein(k), then + G_slopeout(k + 1); the bumps),
  //   acting with the displacement part of J (its p columns) on dp'.
  // The acceleration's share of the velocity's interpolation (dpsi h11 s'' into k, dpsi h10 s''
  // out of it) is left out: the linearisation takes p and p' only.
  constexpr std::size_t kChains = 6;
  enum Chain : std::size_t { kHat, kInto, kOut, kSlope, kSlopeInto, kSlopeOutOf };
  using Chains = std::array<std::array<double, kVariables>, kChains>;
  // J_neighbour - J_k for the stations with memory at both points, else zero.
  const auto difference = [&](const Local& neighbour, const Local& own, Eigen::MatrixXd& to) {
    to.setZero(rows, 2 * n);
    for (std::size_t j = 0; j < stations; ++j) {
      if (own.memory[j] && neighbour.memory[j]) {
        const auto row = static_cast<Eigen::Index>(3 * j);
        to.middleRows<3>(row) = neighbour.inputs.middleRows<3>(row) - own.inputs.middleRows<3>(row);
      }
    }
  };
  // Per chain its input sensitivity: J_k, J_(k-1) - J_k, J_(k+1) - J_k.
  std::array<Eigen::MatrixXd, 3> sensitivity;
  std::vector<Chains> chains(stations);
  // The memory state's change for the chains as they are now (m x 2n).
  const auto sumChains = [&](const Local& source) {
    Eigen::MatrixXd summed = Eigen::MatrixXd::Zero(m, 2 * n);
    for (std::size_t j = 0; j < stations; ++j) {
      if (!source.memory[j])
        continue;
      const Chains& c = chains[j];
      for (std::size_t v = 0; v < kVariables; ++v) {
        const Eigen::Index input = inputRow(j, v);
        auto row = summed.row(stateRow(j, v));
        row = c[kHat][v] * sensitivity[0].row(input) + c[kInto][v] * sensitivity[1].row(input) +
              c[kOut][v] * sensitivity[2].row(input);
        row.tail(n) += c[kSlope][v] * sensitivity[0].row(input).head(n) +
                       c[kSlopeInto][v] * sensitivity[1].row(input).head(n) +
                       c[kSlopeOutOf][v] * sensitivity[2].row(input).head(n);
      }
    }
    return summed;
  };
  for (std::size_t k = 0; k < count; ++k) {
    const Local& source = local[k];
    sensitivity[0] = source.inputs;
    difference(local[(k + count - 1) % count], source, sensitivity[1]);
    difference(local[(k + 1) % count], source, sensitivity[2]);
    const std::size_t next = (k + 1) % count;
    for (std::size_t j = 0; j < stations; ++j) {
      const MarchStep& into = memory_steps_[k][j];
      chains[j] = Chains{};
      chains[j][kHat] = into.gain[kRise];
      chains[j][kInto] = into.gain[kRiseBump];
      chains[j][kSlope] = into.gain[kSlopeIn];
      chains[j][kSlopeInto] = into.gain[kSlopeInBump];
    }
    out.direct[k].noalias() = out.output[k] * sumChains(source);
    for (std::size_t j = 0; j < stations; ++j) {
      const MarchStep& s = memory_steps_[next][j];
      Chains& c = chains[j];
      for (std::size_t v = 0; v < kVariables; ++v) {
        for (std::array<double, kVariables>& chain : c)
          chain[v] *= s.decay[v];
        c[kHat][v] -= s.gain[kRise][v];
        c[kOut][v] += s.gain[kFallBump][v];
        c[kSlope][v] += s.gain[kSlopeOut][v];
        c[kSlopeOutOf][v] += s.gain[kSlopeOutBump][v];
      }
    }
    out.input[k] = sumChains(source);
  }
  return out;
}

std::vector<aero::IndicialState> BladeResponseSystem::memoryAt(double psi) const {
  if (memory_.empty())
    return {};
  const double two_pi = 2.0 * std::numbers::pi;
  psi = std::fmod(std::fmod(psi, two_pi) + two_pi, two_pi);
  const auto upper = std::upper_bound(memory_psi_.begin(), memory_psi_.end(), psi);
  const std::size_t n = memory_psi_.size();
  const std::size_t b = static_cast<std::size_t>(upper - memory_psi_.begin()) % n;
  const std::size_t a = (b + n - 1) % n;
  double span = memory_psi_[b] - memory_psi_[a], offset = psi - memory_psi_[a];
  if (span <= 0.0)
    span += two_pi;
  if (offset < 0.0)
    offset += two_pi;
  const double t = span > 0.0 ? std::clamp(offset / span, 0.0, 1.0) : 0.0;
  std::vector<aero::IndicialState> out(memory_[a].size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    const auto& p = memory_[a][j];
    const auto& q = memory_[b][j];
    const auto mix = [t](double x, double y) { return x + t * (y - x); };
    out[j].x = mix(p.x, q.x);
    out[j].y = mix(p.y, q.y);
    out[j].cn_alpha = mix(p.cn_alpha, q.cn_alpha);
    out[j].cn_q = mix(p.cn_q, q.cn_q);
    out[j].f = mix(p.f, q.f);
  }
  return out;
}

BladeResponseSystem::AzimuthAir BladeResponseSystem::airAt(double psi) const {
  const Azimuth at(psi, op_);
  return {at, airloads_.stationInflow(at, inflow_), memoryAt(psi)};
}

Eigen::VectorXd BladeResponseSystem::weightedStationLoads(const StationMotions& motions,
                                                          const AzimuthAir& air) const {
  Eigen::VectorXd loads(modal_->station_static.size());
  for (std::size_t j = 0; j < modal_->stationCount(); ++j) {
    loads.segment<6>(6 * static_cast<Eigen::Index>(j)) =
        airloads_.weights()[j] *
        airloads_.stationLoad(j, motions.at(j), air.at, mu_, air.inflow, air.memory(j));
  }
  return loads;
}

Eigen::VectorXd BladeResponseSystem::modalAirload(const Eigen::VectorXd& p,
                                                  const Eigen::VectorXd& pd,
                                                  const AzimuthAir& air) const {
  return modal_->station_map.transpose() * weightedStationLoads(stationMotions(p, pd), air);
}

Eigen::VectorXd BladeResponseSystem::structuralResidual(const response::ModalPoint& point) const {
  const BladeState s = bladeState(point);
  return modalStructuralForce(blade_.evaluate(s.q, s.qd, s.qdd, kinematics(point.psi), false),
                              point);
}

Eigen::VectorXd BladeResponseSystem::modalStructuralForce(const structure::StructuralForces& f,
                                                          const response::ModalPoint& point) const {
  return modal_->phi.transpose() * f.force + modal_->structural_damping.cwiseProduct(point.pd);
}

response::ModalResidual BladeResponseSystem::residual(const response::ModalPoint& point,
                                                      bool tangents) const {
  requireFinite(point);
  const BladeState s = bladeState(point);
  const structure::BladeKinematics kin = kinematics(point.psi);
  const structure::StructuralForces f = blade_.evaluate(s.q, s.qd, s.qdd, kin, tangents);
  const AzimuthAir air = airAt(point.psi);
  const Eigen::VectorXd aero = modalAirload(point.p, point.pd, air);
  response::ModalResidual r;
  r.r = modalStructuralForce(f, point) - aero;
  if (!tangents)
    return r;
  // The condensed axial DOFs u = C a(p) (bladeState; C = -K_uu^-1, a the reduced axial force
  // ReducedAxialForce) and their rates u' = C a'(p)[p'], u'' = C (a'(p)[p''] + a''(p)[p', p']):
  // dq/dp = dq'/dp' = dq''/dp'' = T = Phi + E C a'(p), and u' also moves with p, u'' with p and
  // p'. Through the Coriolis force on the lag DOFs (dS/dq' on the axial columns) and the radial
  // inertia (dS/dq''), those two are the flap-lag Coriolis coupling of the foreshortening
  // (2 w' w'-dot). Left out up to engine 0.3.8, with T from the structural stiffness's axial rows
  // (the same without centre-of-mass offsets): at some designs of the paper's bounds the FET's
  // Newton iteration then contracted at only 0.7 per correction (an evaluation took 2 to 4 s).
  const structure::AxialRateTangents axial =
      modal_->axial_force.rateTangents(point.p, point.pd, point.pdd, kin);
  Eigen::MatrixXd transfer = modal_->phi;
  transfer(modal_->axial, Eigen::all) += modal_->axial_compliance * axial.value_dp;
  r.dr_dp = modal_->phi.transpose() * f.stiffness * transfer;
  r.dr_dpd = modal_->phi.transpose() * f.gyroscopic * transfer;
  r.dr_dpd.diagonal() += modal_->structural_damping;
  r.dr_dpdd = modal_->phi.transpose() * f.mass * transfer;
  const Eigen::MatrixXd gyroscopic_axial =
      f.gyroscopic(Eigen::all, modal_->axial) * modal_->axial_compliance;
  const Eigen::MatrixXd mass_axial = f.mass(Eigen::all, modal_->axial) * modal_->axial_compliance;
  r.dr_dp.noalias() += modal_->phi.transpose() *
                       (gyroscopic_axial * axial.rate_dp + mass_axial * axial.second_rate_dp);
  r.dr_dpd.noalias() += modal_->phi.transpose() * (mass_axial * axial.second_rate_dpd);
  // Airloads: forward differences in p and p' at this azimuth only.
  const double h = 1e-7;
  for (Eigen::Index i = 0; i < size(); ++i) {
    Eigen::VectorXd p = point.p, pd = point.pd;
    const double hp = h * std::max(1.0, std::abs(p(i)));
    p(i) += hp;
    r.dr_dp.col(i) -= (modalAirload(p, point.pd, air) - aero) / hp;
    const double hd = h * std::max(1.0, std::abs(pd(i)));
    pd(i) += hd;
    r.dr_dpd.col(i) -= (modalAirload(point.p, pd, air) - aero) / hd;
  }
  return r;
}

std::vector<aero::SectionLoads> BladeResponseSystem::airloadsAt(
    const response::ModalPoint& point) const {
  std::vector<aero::SectionLoads> out;
  const AzimuthAir air = airAt(point.psi);
  const StationMotions motions = stationMotions(point.p, point.pd);
  for (std::size_t j = 0; j < modal_->stationCount(); ++j) {
    out.push_back(airloads_.sectionLoads(j, motions.at(j), air.at, mu_, air.inflow, air.memory(j)));
  }
  return out;
}

loads::LoadVector BladeResponseSystem::rootLoads(const response::ModalPoint& point) const {
  const StationMotions motions = stationMotions(point.p, point.pd);
  return rootLoads(point, motions, weightedStationLoads(motions, airAt(point.psi)));
}

loads::LoadVector BladeResponseSystem::equilibriumRootLoads(response::ModalPoint point,
                                                            int passes) const {
  requireFinite(point);
  const StationMotions motions = stationMotions(point.p, point.pd);
  const Eigen::VectorXd loads = weightedStationLoads(motions, airAt(point.psi));
  const Eigen::VectorXd aero = modal_->station_map.transpose() * loads;
  for (int pass = 0; pass < passes; ++pass) {
    point.pdd -= modal_->mass_factor.solve(structuralResidual(point) - aero);
    requireFinite(point);
  }
  return rootLoads(point, motions, loads);
}

loads::LoadVector BladeResponseSystem::rootLoads(const response::ModalPoint& point,
                                                 const StationMotions& motions,
                                                 const Eigen::VectorXd& weighted_loads) const {
  const BladeState s = bladeState(point);
  const loads::LoadVector inertial = blade_.inertialLoads(s.q, s.qd, s.qdd, kinematics(point.psi));
  Eigen::Vector3d force(inertial[0], inertial[1], inertial[2]);
  Eigen::Vector3d moment(inertial[3], inertial[4], inertial[5]);
  for (std::size_t j = 0; j < modal_->stationCount(); ++j) {
    const StationMotion m = motions.at(j);
    const auto g = weighted_loads.segment<6>(6 * static_cast<Eigen::Index>(j));
    const Eigen::Vector3d f = g.head<3>();
    const Eigen::Vector3d r(airloads_.stations()[j] + m.s(0), m.s(1), m.s(2));
    force += f;
    moment += r.cross(f) + Eigen::Vector3d(g(5), 0.0, 0.0);
  }
  // Preconed blade frame -> rotating hub-plane frame [radial, tangential, vertical].
  const double cb = std::cos(blade_.rotor().precone), sb = std::sin(blade_.rotor().precone);
  const auto toHub = [cb, sb](const Eigen::Vector3d& a) {
    return Eigen::Vector3d(cb * a(0) - sb * a(2), a(1), sb * a(0) + cb * a(2));
  };
  const Eigen::Vector3d fh = toHub(force), mh = toHub(moment);
  return {fh(0), fh(1), fh(2), mh(0), mh(1), mh(2)};
}

}  // namespace rotorstudio::aeroelastic

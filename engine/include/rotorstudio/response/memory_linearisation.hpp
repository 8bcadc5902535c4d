#pragma once
// MemoryLinearisation: how the residual of a system with memory (modal_system.hpp) depends on its
// state along a periodic trajectory of `count` points, through that memory, as a linear recursion.
//
// With x_k = [dp_k; dp'_k] (2n) the change of the state at point k, the memory's change is a
// state e of m variables that the step into point i decays and point i - 1's change feeds,
//   e_i = diag(decay_i) e_(i-1) + input_(i-1) x_(i-1)          (indices modulo count),
// periodic over the revolution, and the residual at point i changes beyond its local tangents by
//   dr_i = output_i e_i + direct_i x_i.
// The periodic steady state of the recursion makes the tangent block of target i and source k
// (block()) direct_k [i = k] + output_i diag(D(k, i') / (1 - P)) input_k, D(k, i') the product of
// decay_j over j = k + 2, ..., i' (i' = i after k, i + count up to k; empty = 1) and P the product
// of every decay around the revolution. A variable with 1 - P <= kForgetsNothing has no periodic
// state (its march keeps its start: BladeResponseSystem's closeRevolution): it holds the changes
// since the revolution's first point only, factor 1 for i > k and 0 for i <= k.
// It is the chain rule of a memory marched once around the revolution and closed periodically
// (for example BladeResponseSystem's indicial states), and lets a solver add every block to its
// Jacobian in one sweep instead of count^2 products.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rotorstudio::response {

struct MemoryLinearisation {
  // Below this 1 - P a memory variable forgets nothing over a revolution (see above).
  static constexpr double kForgetsNothing = 1e-12;

  std::vector<Eigen::MatrixXd> output;  // per point, n x m
  std::vector<Eigen::VectorXd> decay;   // per point, m: the step into the point
  std::vector<Eigen::MatrixXd> input;   // per point k, m x 2n: x_k's share of e_(k+1)
  std::vector<Eigen::MatrixXd> direct;  // per point, n x 2n

  // No memory (every solver then keeps its local tangents alone).
  bool empty() const { return output.empty(); }
  std::size_t count() const { return output.size(); }

  // Per memory variable (m) the factor of the state at the first point that the earlier
  // revolutions leave, on the one that a revolution marched from zero ends with: 1 / (1 - P), or 0
  // where the variable forgets nothing (see above).
  Eigen::VectorXd periodicFactor() const;
  // dr_i / d[p_k, p'_k] (n x 2n), summed over every revolution: the reference the solvers'
  // sweeps are tested against (O(count) per block).
  Eigen::MatrixXd block(std::size_t i, std::size_t k) const;
  // Throws std::logic_error unless every point has the sizes above for n and one m.
  void validate(Eigen::Index n) const;
};

}  // namespace rotorstudio::response

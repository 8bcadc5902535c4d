#pragma once
// Operators of the real-coded genetic algorithm (Murugan & Ganguli, section 4.0.1; docs/model.md
// section 9). A genome is the vector of real design variables; every operator returns offspring
// clipped into the bounds [lower, upper]; Delta_i = (upper_i - lower_i) / 2.
//   averaging crossover:  X' = X + a (Y - X), Y' = Y + a (X - Y), one a ~ U[0, 1] per pair, so
//                         both offspring lie on the segment between the parents;
//   heuristic crossover:  X'_i = X_i + r c Delta_i, Y'_i = Y_i + r c Delta_i, r ~ U[-1, 1]
//                         drawn afresh for every gene of every offspring (c the crossover rate);
//                         the paper leaves this open, and one r per pair would move both
//                         offspring along the box diagonal only (docs/genetic_algorithm.md);
//   heuristic mutation:   one gene i, uniform among the genes with lower_i < upper_i (a fixed
//                         variable is never picked), x'_i = x_i + r m Delta_i, r ~ U[-1, 1]
//                         (m the mutation rate); the other genes are copied.
// Tournament selection: `size` draws with replacement, the lowest fitness wins (NaN counts as
// +infinity; on a tie the earlier draw wins). All draws come from the Rng passed in, in the order
// documented per function, so a fixed stream gives a fixed result.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rotorstudio/optim/random.hpp"

namespace rotorstudio::optim {

using Genome = std::vector<double>;

struct Bounds {
  Genome lower;
  Genome upper;

  std::size_t size() const { return lower.size(); }
  // Delta_i: half the span of variable i.
  double halfSpan(std::size_t i) const { return 0.5 * (upper[i] - lower[i]); }
  // Throws std::invalid_argument unless lower and upper have the same, positive size and every
  // pair is finite with lower_i <= upper_i (lower_i == upper_i fixes variable i).
  void validate() const;
  // Whether g has this size and lower_i <= g_i <= upper_i for every i.
  bool contains(const Genome& g) const;
};

// Fitness order of the optimizer: lower is better, NaN is treated as +infinity.
double fitnessOrInfinity(double fitness);
bool fitterThan(double a, double b);

// Feasibility first (Deb 2000): the fitness of a design that violates its constraints is
// kInfeasibleFitness plus its total violation, above every feasible design's objective and
// below a failed one's +infinity, so that any optimizer that only compares or ranks fitness
// prefers every feasible design to every infeasible one, and infeasible ones by their violation.
// Objectives must stay below it (the study's are of order 1).
inline constexpr double kInfeasibleFitness = 1e6;
double infeasibleFitness(double total_violation);
// Whether a fitness is a feasible, evaluated design's (below kInfeasibleFitness).
bool isFeasibleFitness(double fitness);

// x with every gene clamped into [lower_i, upper_i] (x.size() must equal bounds.size()).
Genome clipToBounds(Genome x, const Bounds& bounds);

// A genome uniform within the bounds: gene i = uniform(lower_i, upper_i), i ascending.
Genome randomGenome(const Bounds& bounds, Rng& rng);

// Draws: a. The parents must have bounds.size() genes (std::invalid_argument otherwise).
std::array<Genome, 2> averagingCrossover(const Genome& x, const Genome& y, const Bounds& bounds,
                                         Rng& rng);
// Draws: r for X' gene by gene, then r for Y' gene by gene.
std::array<Genome, 2> heuristicCrossover(const Genome& x, const Genome& y, const Bounds& bounds,
                                         double crossover_rate, Rng& rng);
// Draws: the gene (below(number of free genes)), then r. Returns x unchanged if every variable
// is fixed (no draws then).
Genome heuristicMutation(const Genome& x, const Bounds& bounds, double mutation_rate, Rng& rng);

// The index of the tournament winner among fitness[0..n). With `exclude`, that index never
// takes part (the candidates are drawn from the other n - 1), which is how the second parent of
// a pair is kept distinct from the first. Throws std::invalid_argument if size is 0 or there is
// no candidate.
std::size_t tournamentSelect(std::span<const double> fitness, std::size_t size, Rng& rng,
                             std::optional<std::size_t> exclude = std::nullopt);

}  // namespace rotorstudio::optim

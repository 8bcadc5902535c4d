#include "rotorstudio/optim/genetic_operators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rotorstudio::optim {

namespace {
void requireSize(const Genome& x, const Bounds& bounds, const char* what) {
  if (x.size() != bounds.size()) {
    throw std::invalid_argument(std::string(what) + ": the genome has " + std::to_string(x.size()) +
                                " genes but the bounds have " + std::to_string(bounds.size()));
  }
}

// x + r c Delta gene by gene, r ~ U[-1, 1] afresh for each gene.
Genome perturbEveryGene(const Genome& x, const Bounds& bounds, double rate, Rng& rng) {
  Genome out = x;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] += rng.uniform(-1.0, 1.0) * rate * bounds.halfSpan(i);
  return clipToBounds(std::move(out), bounds);
}
}  // namespace

bool Bounds::contains(const Genome& g) const {
  if (g.size() != size())
    return false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!(g[i] >= lower[i] && g[i] <= upper[i]))
      return false;
  }
  return true;
}

void Bounds::validate() const {
  if (lower.empty())
    throw std::invalid_argument("GA bounds: there must be at least one variable");
  if (lower.size() != upper.size()) {
    throw std::invalid_argument("GA bounds: " + std::to_string(lower.size()) + " lower but " +
                                std::to_string(upper.size()) + " upper bounds");
  }
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i]) {
      throw std::invalid_argument("GA bounds: variable " + std::to_string(i) +
                                  ": need finite lower <= upper, got [" + std::to_string(lower[i]) +
                                  ", " + std::to_string(upper[i]) + "]");
    }
  }
}

double fitnessOrInfinity(double fitness) {
  return std::isnan(fitness) ? std::numeric_limits<double>::infinity() : fitness;
}

double infeasibleFitness(double total_violation) {
  return kInfeasibleFitness + total_violation;
}

bool isFeasibleFitness(double fitness) {
  return fitness < kInfeasibleFitness;
}

bool fitterThan(double a, double b) {
  return fitnessOrInfinity(a) < fitnessOrInfinity(b);
}

Genome clipToBounds(Genome x, const Bounds& bounds) {
  requireSize(x, bounds, "clipToBounds");
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::clamp(x[i], bounds.lower[i], bounds.upper[i]);
  return x;
}

Genome randomGenome(const Bounds& bounds, Rng& rng) {
  Genome x(bounds.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = rng.uniform(bounds.lower[i], bounds.upper[i]);
  return x;
}

std::array<Genome, 2> averagingCrossover(const Genome& x, const Genome& y, const Bounds& bounds,
                                         Rng& rng) {
  requireSize(x, bounds, "averagingCrossover");
  requireSize(y, bounds, "averagingCrossover");
  const double a = rng.uniform01();
  Genome xo = x;
  Genome yo = y;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xo[i] += a * (y[i] - x[i]);
    yo[i] += a * (x[i] - y[i]);
  }
  // The segment lies in the box; clipping only removes rounding.
  return {clipToBounds(std::move(xo), bounds), clipToBounds(std::move(yo), bounds)};
}

std::array<Genome, 2> heuristicCrossover(const Genome& x, const Genome& y, const Bounds& bounds,
                                         double crossover_rate, Rng& rng) {
  requireSize(x, bounds, "heuristicCrossover");
  requireSize(y, bounds, "heuristicCrossover");
  Genome xo = perturbEveryGene(x, bounds, crossover_rate, rng);
  Genome yo = perturbEveryGene(y, bounds, crossover_rate, rng);
  return {std::move(xo), std::move(yo)};
}

Genome heuristicMutation(const Genome& x, const Bounds& bounds, double mutation_rate, Rng& rng) {
  requireSize(x, bounds, "heuristicMutation");
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (bounds.lower[i] < bounds.upper[i])
      free.push_back(i);
  }
  if (free.empty())
    return x;
  const std::size_t gene = free[static_cast<std::size_t>(rng.below(free.size()))];
  Genome out = x;
  out[gene] += rng.uniform(-1.0, 1.0) * mutation_rate * bounds.halfSpan(gene);
  return clipToBounds(std::move(out), bounds);
}

std::size_t tournamentSelect(std::span<const double> fitness, std::size_t size, Rng& rng,
                             std::optional<std::size_t> exclude) {
  if (size == 0)
    throw std::invalid_argument("tournamentSelect: the tournament size must be >= 1");
  const bool excluding = exclude.has_value() && *exclude < fitness.size();
  const std::size_t candidates = fitness.size() - (excluding ? 1 : 0);
  if (candidates == 0)
    throw std::invalid_argument("tournamentSelect: no candidate to select");
  std::size_t winner = 0;
  for (std::size_t k = 0; k < size; ++k) {
    std::size_t c = static_cast<std::size_t>(rng.below(candidates));
    if (excluding && c >= *exclude)
      ++c;
    if (k == 0 || fitterThan(fitness[c], fitness[winner]))
      winner = c;
  }
  return winner;
}

}  // namespace rotorstudio::optim

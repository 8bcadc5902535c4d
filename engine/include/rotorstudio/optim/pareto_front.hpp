#pragma once
// Pareto dominance and the non-dominated front of a set of objective vectors, all minimised
// (Deb et al. 2002, "A fast and elitist multiobjective genetic algorithm: NSGA-II", IEEE Trans.
// Evol. Comput. 6(2), section II): a dominates b when a is no worse than b on every objective and
// better on at least one.
#include <cstddef>
#include <vector>

namespace rotorstudio::optim {

// Whether `a` dominates `b` (both of the same length).
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

// The indices of the members of `points` that no other member dominates, ordered by the first
// objective, then the second, and so on (ties by index). A member with a value that is not a
// feasible one (isFeasibleFitness: a failed or an infeasible candidate) is never on the front,
// and of members with identical vectors only the first is: the front lists distinct points.
// Empty when no member is feasible.
std::vector<std::size_t> nonDominatedFront(const std::vector<std::vector<double>>& points);

}  // namespace rotorstudio::optim

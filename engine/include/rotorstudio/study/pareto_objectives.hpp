#pragma once
// The objective vector of a pareto objective (study_spec.hpp: ObjectiveSpec::pareto), each entry
// normalised by the baseline's value so that the baseline is 1 on every objective:
//   Fx ... Mz  the 4/rev hub load over the baseline's (DesignResult::normalized);
//   euclidean  the Euclidean objective (W1 = W2 = 1, zero utopia: objectives.hpp) over the
//              baseline's;
//   minmax     the min-max objective, max_i f_i / f_i,baseline (1 at the baseline already);
//   mass       the blade mass, the integral of m dr over the blade, over the baseline's. A design
//              scales every section's mass by X_m / X_b,m (design_vector.hpp), so the ratio is
//              exactly the design's mass variable over the baseline's.
// A result that did not converge is +infinity on every objective (dominated by every finite
// vector).
#include <string>
#include <vector>

#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::study {

// The objective vector of `r` for `objective`'s pareto names, in their order. Throws
// std::invalid_argument when the baseline's loads are not positive.
std::vector<double> paretoObjectives(const DesignResult& r, const ObjectiveSpec& objective,
                                     const DesignResult& baseline);

// "Fz 4/rev / baseline", "mass / baseline": what an axis or a column of the objective shows.
std::string paretoObjectiveLabel(std::size_t name);

}  // namespace rotorstudio::study

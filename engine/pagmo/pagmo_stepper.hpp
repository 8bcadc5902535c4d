#pragma once
// PagmoStepper: one pagmo2 algorithm (CMA-ES, SaDE or NSGA-II) over the unit box [0, 1]^n, run
// one generation at a time so that the caller can evaluate each generation's candidates as one
// batch (pagmo_optimizers.hpp, nsga2.hpp). It is built into a shared library of its own,
// rotorstudio_pagmo, for pagmo's instruction set and with nothing visible but makePagmoStepper:
// pagmo's CMA-ES holds Eigen matrices, and Eigen allocates them differently for the engine's
// -march=x86-64-v3 (32-byte alignment) than for pagmo's build (16), so engine code must never
// copy or free them. Only std types cross this interface.
//
// A point's fitness is its objective vector: one value for CMA-ES and SaDE, two or more for
// NSGA-II. A failed point is +infinity on every objective; with two or more objectives pagmo is
// given the largest finite double instead (dominated by every finite vector, and never an
// infinity whose differences make NaN in the crowding distance), and members() and
// memberFitness() give it back as +infinity. Single-objective fitness goes to pagmo as it is.
#include <functional>
#include <memory>
#include <vector>

namespace rotorstudio::optim {

using UnitPoint = std::vector<double>;
using ObjectiveVector = std::vector<double>;

class PagmoStepper {
 public:
  virtual ~PagmoStepper() = default;
  // The candidates of the next generation: the generation run on a copy of the state (the
  // generator's included), every point it asks for recorded and answered 0 on every objective.
  virtual std::vector<UnitPoint> ask() const = 0;
  // The generation run on the real state: asked[i] is answered fitness[i], any other point
  // alone(point).
  virtual void tell(const std::vector<UnitPoint>& asked,
                    const std::vector<ObjectiveVector>& fitness,
                    const std::function<ObjectiveVector(const UnitPoint&)>& alone) = 0;
  // The population after the last generation, and its fitness.
  virtual std::vector<UnitPoint> members() const = 0;
  virtual std::vector<ObjectiveVector> memberFitness() const = 0;
};

enum class PagmoAlgorithm { Cmaes, Sade, Nsga2 };

struct PagmoStepperSettings {
  PagmoAlgorithm algorithm = PagmoAlgorithm::Cmaes;
  double sigma0 = 0.3;   // CMA-ES's initial step size (the box is [0, 1]^n)
  unsigned variant = 2;  // SaDE's mutation variant
  // NSGA-II's simulated binary crossover (probability, distribution index) and polynomial
  // mutation (probability per variable, distribution index): pagmo::nsga2's defaults.
  double cr = 0.95, eta_c = 10.0, m = 0.01, eta_m = 50.0;
  unsigned objectives = 1;  // the length of every fitness vector (NSGA-II: at least 2)
  unsigned seed = 0;
};

// A stepper whose initial population is `points` (each of the same size n >= 1, within [0, 1])
// with their `fitness` (each of settings.objectives values), already evaluated. Throws
// std::invalid_argument for what pagmo refuses (too small a population, NSGA-II's population not
// a multiple of 4, a setting out of pagmo's range).
[[gnu::visibility("default")]] std::unique_ptr<PagmoStepper> makePagmoStepper(
    const PagmoStepperSettings& settings, const std::vector<UnitPoint>& points,
    const std::vector<ObjectiveVector>& fitness);

}  // namespace rotorstudio::optim

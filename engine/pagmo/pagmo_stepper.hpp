#pragma once
// PagmoStepper: one pagmo2 algorithm (CMA-ES or SaDE) over the unit box [0, 1]^n, run one
// generation at a time so that the caller can evaluate each generation's candidates as one batch
// (pagmo_optimizers.hpp). It is built into a shared library of its own, rotorstudio_pagmo, for
// pagmo's instruction set and with nothing visible but makePagmoStepper: pagmo's CMA-ES holds
// Eigen matrices, and Eigen allocates them differently for the engine's -march=x86-64-v3 (32-byte
// alignment) than for pagmo's build (16), so engine code must never copy or free them. Only std
// types cross this interface.
#include <functional>
#include <memory>
#include <vector>

namespace rotorstudio::optim {

using UnitPoint = std::vector<double>;

class PagmoStepper {
 public:
  virtual ~PagmoStepper() = default;
  // The candidates of the next generation: the generation run on a copy of the state (the
  // generator's included), every point it asks for recorded and answered 0.
  virtual std::vector<UnitPoint> ask() const = 0;
  // The generation run on the real state: asked[i] is answered fitness[i], any other point
  // alone(point).
  virtual void tell(const std::vector<UnitPoint>& asked, const std::vector<double>& fitness,
                    const std::function<double(const UnitPoint&)>& alone) = 0;
  // The population after the last generation, and its fitness.
  virtual std::vector<UnitPoint> members() const = 0;
  virtual std::vector<double> memberFitness() const = 0;
};

enum class PagmoAlgorithm { Cmaes, Sade };

struct PagmoStepperSettings {
  PagmoAlgorithm algorithm = PagmoAlgorithm::Cmaes;
  double sigma0 = 0.3;   // CMA-ES's initial step size (the box is [0, 1]^n)
  unsigned variant = 2;  // SaDE's mutation variant
  unsigned seed = 0;
};

// A stepper whose initial population is `points` (each of the same size n >= 1, within [0, 1])
// with their `fitness`, already evaluated. Throws std::invalid_argument for what pagmo refuses
// (too small a population).
[[gnu::visibility("default")]] std::unique_ptr<PagmoStepper> makePagmoStepper(
    const PagmoStepperSettings& settings, const std::vector<UnitPoint>& points,
    const std::vector<double>& fitness);

}  // namespace rotorstudio::optim

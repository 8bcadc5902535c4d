#include "pagmo_stepper.hpp"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <map>
#include <stdexcept>
#include <utility>

namespace rotorstudio::optim {

namespace {

// Between a stepper and the problem pagmo evaluates: while `recording`, every point asked for is
// kept and answered 0 (the dry run); otherwise the generation's fitness is served, and a point
// not among it goes to `alone`.
struct Exchange {
  bool recording = true;
  std::vector<UnitPoint> asked;
  std::map<UnitPoint, double> served;
  const std::function<double(const UnitPoint&)>* alone = nullptr;
};

// The unit box [0, 1]^n that pagmo optimizes over (a pagmo user-defined problem).
struct UnitBox {
  std::shared_ptr<Exchange> exchange;
  std::size_t dimension = 0;

  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    if (exchange->recording) {
      exchange->asked.push_back(u);
      return {0.0};
    }
    const auto found = exchange->served.find(u);
    return {found != exchange->served.end() ? found->second : (*exchange->alone)(u)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

template <class Algorithm>
class Stepper final : public PagmoStepper {
 public:
  Stepper(Algorithm algorithm, unsigned seed, const std::vector<UnitPoint>& points,
          const std::vector<double>& fitness)
      : algorithm_(std::move(algorithm)), exchange_(std::make_shared<Exchange>()) {
    if (points.empty() || points.size() != fitness.size())
      throw std::invalid_argument("PagmoStepper: no points, or not one fitness per point");
    population_ =
        pagmo::population(pagmo::problem(UnitBox{exchange_, points.front().size()}), 0u, seed);
    for (std::size_t i = 0; i < points.size(); ++i)
      population_.push_back(points[i], {fitness[i]});
  }

  std::vector<UnitPoint> ask() const override {
    exchange_->recording = true;
    exchange_->asked.clear();
    const Algorithm dry = algorithm_;
    dry.evolve(population_);
    return exchange_->asked;
  }

  void tell(const std::vector<UnitPoint>& asked, const std::vector<double>& fitness,
            const std::function<double(const UnitPoint&)>& alone) override {
    exchange_->served.clear();
    for (std::size_t i = 0; i < asked.size() && i < fitness.size(); ++i)
      exchange_->served.emplace(asked[i], fitness[i]);
    exchange_->alone = &alone;
    exchange_->recording = false;
    population_ = algorithm_.evolve(population_);
    exchange_->alone = nullptr;
  }

  std::vector<UnitPoint> members() const override { return population_.get_x(); }

  std::vector<double> memberFitness() const override {
    std::vector<double> f;
    for (const auto& v : population_.get_f())
      f.push_back(v.front());
    return f;
  }

 private:
  Algorithm algorithm_;
  std::shared_ptr<Exchange> exchange_;
  pagmo::population population_;
};

}  // namespace

std::unique_ptr<PagmoStepper> makePagmoStepper(const PagmoStepperSettings& settings,
                                               const std::vector<UnitPoint>& points,
                                               const std::vector<double>& fitness) {
  // One generation per evolve call; the state (and the generator) persists in the algorithm
  // (memory), and the tolerances are 0 so that pagmo never ends a generation early.
  if (settings.algorithm == PagmoAlgorithm::Cmaes) {
    return std::make_unique<Stepper<pagmo::cmaes>>(
        pagmo::cmaes(1u, -1.0, -1.0, -1.0, -1.0, settings.sigma0, 0.0, 0.0, true, true,
                     settings.seed),
        settings.seed, points, fitness);
  }
  return std::make_unique<Stepper<pagmo::sade>>(
      pagmo::sade(1u, settings.variant, 1u, 0.0, 0.0, true, settings.seed), settings.seed, points,
      fitness);
}

}  // namespace rotorstudio::optim

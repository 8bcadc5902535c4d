#include "pagmo_stepper.hpp"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace rotorstudio::optim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kLargest = std::numeric_limits<double>::max();

// A fitness vector as pagmo is given it: with two or more objectives a failure's +infinity is the
// largest finite double (pagmo_stepper.hpp).
ObjectiveVector toPagmo(ObjectiveVector f) {
  if (f.size() >= 2) {
    for (double& v : f)
      v = v == kInfinity ? kLargest : v;
  }
  return f;
}

ObjectiveVector fromPagmo(ObjectiveVector f) {
  if (f.size() >= 2) {
    for (double& v : f)
      v = v == kLargest ? kInfinity : v;
  }
  return f;
}

// Between a stepper and the problem pagmo evaluates: while `recording`, every point asked for is
// kept and answered 0 (the dry run); otherwise the generation's fitness is served, and a point
// not among it goes to `alone`.
struct Exchange {
  bool recording = true;
  std::vector<UnitPoint> asked;
  std::map<UnitPoint, ObjectiveVector> served;
  const std::function<ObjectiveVector(const UnitPoint&)>* alone = nullptr;
};

// The unit box [0, 1]^n that pagmo optimizes over (a pagmo user-defined problem) with
// `objectives` objectives.
struct UnitBox {
  std::shared_ptr<Exchange> exchange;
  std::size_t dimension = 0;
  pagmo::vector_double::size_type objectives = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    if (exchange->recording) {
      exchange->asked.push_back(u);
      return pagmo::vector_double(objectives, 0.0);
    }
    const auto found = exchange->served.find(u);
    ObjectiveVector f = found != exchange->served.end() ? found->second : (*exchange->alone)(u);
    if (f.size() != objectives)
      throw std::invalid_argument("PagmoStepper: a fitness of the wrong length");
    return toPagmo(std::move(f));
  }
  pagmo::vector_double::size_type get_nobj() const { return objectives; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

template <class Algorithm>
class Stepper final : public PagmoStepper {
 public:
  Stepper(Algorithm algorithm, const PagmoStepperSettings& settings,
          const std::vector<UnitPoint>& points, const std::vector<ObjectiveVector>& fitness)
      : algorithm_(std::move(algorithm)), exchange_(std::make_shared<Exchange>()) {
    if (points.empty() || points.size() != fitness.size())
      throw std::invalid_argument("PagmoStepper: no points, or not one fitness per point");
    population_ = pagmo::population(
        pagmo::problem(UnitBox{exchange_, points.front().size(), settings.objectives}), 0u,
        settings.seed);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (fitness[i].size() != settings.objectives)
        throw std::invalid_argument("PagmoStepper: a fitness of the wrong length");
      population_.push_back(points[i], toPagmo(fitness[i]));
    }
  }

  std::vector<UnitPoint> ask() const override {
    exchange_->recording = true;
    exchange_->asked.clear();
    const Algorithm dry = algorithm_;
    dry.evolve(population_);
    return exchange_->asked;
  }

  void tell(const std::vector<UnitPoint>& asked, const std::vector<ObjectiveVector>& fitness,
            const std::function<ObjectiveVector(const UnitPoint&)>& alone) override {
    exchange_->served.clear();
    for (std::size_t i = 0; i < asked.size() && i < fitness.size(); ++i)
      exchange_->served.emplace(asked[i], fitness[i]);
    exchange_->alone = &alone;
    exchange_->recording = false;
    population_ = algorithm_.evolve(population_);
    exchange_->alone = nullptr;
  }

  std::vector<UnitPoint> members() const override { return population_.get_x(); }

  std::vector<ObjectiveVector> memberFitness() const override {
    std::vector<ObjectiveVector> f;
    for (const auto& v : population_.get_f())
      f.push_back(fromPagmo(v));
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
                                               const std::vector<ObjectiveVector>& fitness) {
  // One generation per evolve call; the state (and the generator) persists in the algorithm
  // (memory), and the tolerances are 0 so that pagmo never ends a generation early.
  switch (settings.algorithm) {
    case PagmoAlgorithm::Cmaes:
      return std::make_unique<Stepper<pagmo::cmaes>>(
          pagmo::cmaes(1u, -1.0, -1.0, -1.0, -1.0, settings.sigma0, 0.0, 0.0, true, true,
                       settings.seed),
          settings, points, fitness);
    case PagmoAlgorithm::Sade:
      return std::make_unique<Stepper<pagmo::sade>>(
          pagmo::sade(1u, settings.variant, 1u, 0.0, 0.0, true, settings.seed), settings, points,
          fitness);
    case PagmoAlgorithm::Nsga2:
      // NSGA-II (Deb et al. 2002) draws every offspring of a generation (tournaments on the
      // current ranks and crowding, crossover, mutation) before its fitness matters: the dry
      // run asks for exactly the points the real one evaluates.
      return std::make_unique<Stepper<pagmo::nsga2>>(
          pagmo::nsga2(1u, settings.cr, settings.eta_c, settings.m, settings.eta_m, settings.seed),
          settings, points, fitness);
  }
  throw std::invalid_argument("PagmoStepper: unknown algorithm");
}

}  // namespace rotorstudio::optim

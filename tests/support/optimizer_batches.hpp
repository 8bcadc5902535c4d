#pragma once
// What the optimizer tests share (the paper's GA, the pagmo optimizers): batch evaluators over a
// test function (in order, or shuffled over two threads), the sphere, a 4-variable box, and the
// bit-for-bit comparison of two runs.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <span>
#include <stop_token>
#include <thread>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "rotorstudio/optim/random.hpp"

namespace rotorstudio::test {

using optim::BatchEvaluator;
using optim::Bounds;
using optim::GaResult;
using optim::Genome;
using optim::Rng;
using Objective = std::function<double(const Genome&)>;

inline double sphere(const Genome& x) {
  return std::inner_product(x.begin(), x.end(), x.begin(), 0.0);
}

// The box [lower, upper]^4.
inline Bounds box(double lower, double upper) {
  return {Genome(4, lower), Genome(4, upper)};
}

inline BatchEvaluator inOrder(Objective f) {
  return [f = std::move(f)](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token) {
    for (std::size_t i = 0; i < designs.size(); ++i)
      fitness[i] = f(designs[i]);
  };
}

// The batch shuffled (a permutation that changes from batch to batch) and split over two
// std::jthreads, the second walking its half backwards.
inline BatchEvaluator shuffledOnTwoThreads(Objective f) {
  auto calls = std::make_shared<std::uint64_t>(0);
  return [f = std::move(f), calls](std::span<const Genome> designs, std::span<double> fitness,
                                   std::stop_token) {
    std::vector<std::size_t> order(designs.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    Rng shuffle(1000 + (*calls)++);
    for (std::size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[static_cast<std::size_t>(shuffle.below(i))]);
    const std::size_t half = order.size() / 2;
    {
      std::jthread first([&] {
        for (std::size_t k = 0; k < half; ++k)
          fitness[order[k]] = f(designs[order[k]]);
      });
      std::jthread second([&] {
        for (std::size_t k = order.size(); k > half; --k)
          fitness[order[k - 1]] = f(designs[order[k - 1]]);
      });
    }
  };
}

inline std::vector<std::uint64_t> bits(const std::vector<double>& v) {
  std::vector<std::uint64_t> out;
  for (double x : v)
    out.push_back(std::bit_cast<std::uint64_t>(x));
  return out;
}

inline std::vector<std::uint64_t> bits(const std::vector<Genome>& population) {
  std::vector<std::uint64_t> out;
  for (const auto& x : population) {
    const auto b = bits(x);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

inline void expectIdentical(const GaResult& a, const GaResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(bits(a.population), bits(b.population));
  EXPECT_EQ(bits(a.fitness), bits(b.fitness));
  EXPECT_EQ(bits(a.best_genome), bits(b.best_genome));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.best_fitness),
            std::bit_cast<std::uint64_t>(b.best_fitness));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    const auto& ra = a.history[g];
    const auto& rb = b.history[g];
    EXPECT_EQ(ra.generation, rb.generation);
    EXPECT_EQ(bits(std::vector<double>{ra.best_fitness, ra.mean_fitness, ra.worst_fitness}),
              bits(std::vector<double>{rb.best_fitness, rb.mean_fitness, rb.worst_fitness}));
    EXPECT_EQ(ra.failed, rb.failed);
    EXPECT_EQ(ra.evaluations, rb.evaluations);
    EXPECT_EQ(ra.generations_without_improvement, rb.generations_without_improvement);
    EXPECT_EQ(bits(ra.population), bits(rb.population)) << "generation " << g;
    EXPECT_EQ(bits(ra.fitness), bits(rb.fitness)) << "generation " << g;
  }
}

}  // namespace rotorstudio::test

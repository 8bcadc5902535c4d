// Operators of the real-coded GA (genetic_operators.hpp; docs/validation.md item 18): offspring
// inside the bounds for parents anywhere (at the bounds included) and any rate; averaging offspring
// on the segment between the parents; the displacement distributions of heuristic crossover and
// heuristic mutation against their formulas (mean, spread, range, independence) for fixed seeds;
// mutation changes exactly one gene; tournament selection probabilities. Tolerances are about
// five standard errors of the sampled statistic.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rotorstudio/optim/genetic_operators.hpp"

namespace {

using rotorstudio::optim::averagingCrossover;
using rotorstudio::optim::Bounds;
using rotorstudio::optim::clipToBounds;
using rotorstudio::optim::fitnessOrInfinity;
using rotorstudio::optim::fitterThan;
using rotorstudio::optim::Genome;
using rotorstudio::optim::heuristicCrossover;
using rotorstudio::optim::heuristicMutation;
using rotorstudio::optim::randomGenome;
using rotorstudio::optim::Rng;
using rotorstudio::optim::tournamentSelect;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSamples = 100'000;

// Four variables of different spans and offsets (Delta = 1, 2, 10, 0.25).
const Bounds kBounds{{-1.0, 0.0, 10.0, 100.0}, {1.0, 4.0, 30.0, 100.5}};

Genome centre(const Bounds& b) {
  Genome x(b.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = 0.5 * (b.lower[i] + b.upper[i]);
  return x;
}

void expectInside(const Genome& x, const Bounds& b) {
  ASSERT_EQ(x.size(), b.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_GE(x[i], b.lower[i]) << "gene " << i;
    ASSERT_LE(x[i], b.upper[i]) << "gene " << i;
  }
}

// Sample statistics of values expected to be U[-1, 1]: mean 0 (standard error sqrt(1/(3N))),
// variance 1/3 (standard error sqrt(4/(45N))), all within [-1, 1].
void expectUniformMinusOneToOne(const std::vector<double>& r) {
  const double n = static_cast<double>(r.size());
  double mean = 0.0;
  for (double v : r)
    mean += v;
  mean /= n;
  double variance = 0.0;
  for (double v : r)
    variance += (v - mean) * (v - mean);
  variance /= n - 1.0;
  EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(1.0 / (3.0 * n)));
  EXPECT_NEAR(variance, 1.0 / 3.0, 5.0 * std::sqrt(4.0 / (45.0 * n)));
  EXPECT_GE(*std::min_element(r.begin(), r.end()), -1.0);
  EXPECT_LE(*std::max_element(r.begin(), r.end()), 1.0);
}

double meanProduct(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    s += a[i] * b[i];
  return s / static_cast<double>(a.size());
}

TEST(GeneticOperators, BoundsValidation) {
  EXPECT_NO_THROW(kBounds.validate());
  EXPECT_NO_THROW((Bounds{{1.0, 2.0}, {1.0, 3.0}}.validate()));  // a fixed variable
  EXPECT_THROW((Bounds{{}, {}}.validate()), std::invalid_argument);
  EXPECT_THROW((Bounds{{0.0, 0.0}, {1.0}}.validate()), std::invalid_argument);
  EXPECT_THROW((Bounds{{0.0}, {-1.0}}.validate()), std::invalid_argument);
  EXPECT_THROW((Bounds{{kNaN}, {1.0}}.validate()), std::invalid_argument);
  EXPECT_THROW((Bounds{{0.0}, {kInf}}.validate()), std::invalid_argument);
  EXPECT_DOUBLE_EQ(kBounds.halfSpan(2), 10.0);
}

TEST(GeneticOperators, FitnessOrderTreatsNaNAsInfinity) {
  EXPECT_EQ(fitnessOrInfinity(kNaN), kInf);
  EXPECT_EQ(fitnessOrInfinity(-3.0), -3.0);
  EXPECT_TRUE(fitterThan(1.0, 2.0));
  EXPECT_TRUE(fitterThan(1e300, kNaN));
  EXPECT_FALSE(fitterThan(kNaN, kInf));
  EXPECT_FALSE(fitterThan(kInf, kNaN));
}

TEST(GeneticOperators, WrongGenomeSizesAreRejected) {
  Rng rng(1);
  const Genome short_genome{0.0, 1.0};
  const Genome x = centre(kBounds);
  EXPECT_THROW(clipToBounds(short_genome, kBounds), std::invalid_argument);
  EXPECT_THROW(averagingCrossover(x, short_genome, kBounds, rng), std::invalid_argument);
  EXPECT_THROW(heuristicCrossover(short_genome, x, kBounds, 0.5, rng), std::invalid_argument);
  EXPECT_THROW(heuristicMutation(short_genome, kBounds, 0.2, rng), std::invalid_argument);
}

TEST(GeneticOperators, RandomGenomesAreUniformWithinTheBounds) {
  Rng rng(5);
  std::vector<double> r;
  for (int k = 0; k < kSamples; ++k) {
    const Genome x = randomGenome(kBounds, rng);
    expectInside(x, kBounds);
    // Gene 2 mapped back onto [-1, 1].
    r.push_back((x[2] - 20.0) / 10.0);
  }
  expectUniformMinusOneToOne(r);
}

TEST(GeneticOperators, OffspringStayInsideTheBoundsForParentsAnywhereAndAnyRate) {
  Rng rng(17);
  const std::array<double, 4> rates = {0.2, 0.5, 1.0, 3.0};
  // Each gene of a parent is at the lower bound, at the upper bound or inside.
  const auto parent = [&] {
    Genome x = randomGenome(kBounds, rng);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::uint64_t where = rng.below(3);
      if (where == 0)
        x[i] = kBounds.lower[i];
      if (where == 1)
        x[i] = kBounds.upper[i];
    }
    return x;
  };
  for (int k = 0; k < 20'000; ++k) {
    const Genome x = parent();
    const Genome y = parent();
    const double rate = rates[rng.below(rates.size())];
    for (const Genome& child : averagingCrossover(x, y, kBounds, rng))
      expectInside(child, kBounds);
    for (const Genome& child : heuristicCrossover(x, y, kBounds, rate, rng))
      expectInside(child, kBounds);
    expectInside(heuristicMutation(x, kBounds, rate, rng), kBounds);
  }
}

TEST(GeneticOperators, AveragingOffspringLieOnTheSegmentBetweenTheParents) {
  Rng rng(23);
  std::vector<double> r;
  for (int k = 0; k < kSamples; ++k) {
    const Genome x = randomGenome(kBounds, rng);
    const Genome y = randomGenome(kBounds, rng);
    const auto [xo, yo] = averagingCrossover(x, y, kBounds, rng);
    // X' = X + a (Y - X) with one a for all genes (read off gene 2, the widest), Y' = X + Y - X'.
    const double a = (xo[2] - x[2]) / (y[2] - x[2]);
    ASSERT_GE(a, -1e-12);
    ASSERT_LE(a, 1.0 + 1e-12);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double scale = 1e-12 * (std::abs(x[i]) + std::abs(y[i]));
      ASSERT_NEAR(xo[i], x[i] + a * (y[i] - x[i]), scale + 1e-9 * std::abs(y[i] - x[i]));
      ASSERT_NEAR(xo[i] + yo[i], x[i] + y[i], scale);
      ASSERT_GE(xo[i], std::min(x[i], y[i]));
      ASSERT_LE(xo[i], std::max(x[i], y[i]));
      ASSERT_GE(yo[i], std::min(x[i], y[i]));
      ASSERT_LE(yo[i], std::max(x[i], y[i]));
    }
    r.push_back(2.0 * a - 1.0);  // a ~ U[0, 1]
  }
  expectUniformMinusOneToOne(r);
}

TEST(GeneticOperators, HeuristicCrossoverDisplacementIsRTimesRateTimesHalfSpanPerGene) {
  // Parents at the centre: c Delta_i < Delta_i, so nothing is clipped and the displacement is
  // exactly r c Delta_i. r must be U[-1, 1], independent between genes and between offspring.
  Rng rng(29);
  const double c = 0.5;
  const Genome x = centre(kBounds);
  const Genome y = x;
  std::array<std::vector<double>, 4> rx;
  std::vector<double> ry0;
  for (int k = 0; k < kSamples; ++k) {
    const auto [xo, yo] = heuristicCrossover(x, y, kBounds, c, rng);
    for (std::size_t i = 0; i < x.size(); ++i)
      rx[i].push_back((xo[i] - x[i]) / (c * kBounds.halfSpan(i)));
    ry0.push_back((yo[0] - y[0]) / (c * kBounds.halfSpan(0)));
  }
  for (const auto& r : rx)
    expectUniformMinusOneToOne(r);
  expectUniformMinusOneToOne(ry0);
  // E[r_i r_j] = 0 for independent draws; its standard error is 1 / (3 sqrt(N)).
  const double tolerance = 5.0 / (3.0 * std::sqrt(static_cast<double>(kSamples)));
  EXPECT_NEAR(meanProduct(rx[0], rx[1]), 0.0, tolerance);
  EXPECT_NEAR(meanProduct(rx[2], rx[3]), 0.0, tolerance);
  EXPECT_NEAR(meanProduct(rx[0], ry0), 0.0, tolerance);
}

TEST(GeneticOperators, HeuristicMutationChangesExactlyOneUniformlyChosenGene) {
  Rng rng(31);
  const double m = 0.2;
  const Genome x = centre(kBounds);
  std::array<int, 4> chosen{};
  std::array<std::vector<double>, 4> r;
  for (int k = 0; k < kSamples; ++k) {
    const Genome xo = heuristicMutation(x, kBounds, m, rng);
    int changed = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (xo[i] == x[i])
        continue;
      ++changed;
      ++chosen[i];
      r[i].push_back((xo[i] - x[i]) / (m * kBounds.halfSpan(i)));
    }
    ASSERT_EQ(changed, 1);
  }
  double chi2 = 0.0;
  for (int count : chosen)
    chi2 += (count - kSamples / 4.0) * (count - kSamples / 4.0) / (kSamples / 4.0);
  EXPECT_LT(chi2, 21.1);  // the 0.9999 quantile of chi-square with 3 degrees of freedom
  for (const auto& ri : r)
    expectUniformMinusOneToOne(ri);
}

TEST(GeneticOperators, HeuristicMutationNeverPicksAFixedVariable) {
  Rng rng(37);
  const Bounds bounds{{0.0, 5.0, 0.0}, {1.0, 5.0, 1.0}};
  const Genome x{0.5, 5.0, 0.5};
  for (int k = 0; k < 10'000; ++k) {
    const Genome xo = heuristicMutation(x, bounds, 0.2, rng);
    ASSERT_EQ(xo[1], 5.0);
    ASSERT_NE(xo[0] != x[0], xo[2] != x[2]);  // exactly one of the free genes changed
  }
  const Bounds fixed{{1.0, 2.0}, {1.0, 2.0}};
  EXPECT_EQ(heuristicMutation(Genome{1.0, 2.0}, fixed, 0.2, rng), (Genome{1.0, 2.0}));
}

TEST(GeneticOperators, MutationAtTheUpperBoundIsClippedHalfTheTime) {
  Rng rng(41);
  const Bounds bounds{{0.0}, {1.0}};
  const Genome x{1.0};
  int clipped = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Genome xo = heuristicMutation(x, bounds, 0.2, rng);
    ASSERT_LE(xo[0], 1.0);
    ASSERT_GE(xo[0], 1.0 - 0.2 * 0.5);
    if (xo[0] == 1.0)
      ++clipped;
  }
  EXPECT_NEAR(clipped / static_cast<double>(kSamples), 0.5, 5.0 * 0.5 / std::sqrt(kSamples));
}

// Frequencies of each index as tournament winner over kSamples tournaments.
std::vector<double> winFrequencies(const std::vector<double>& fitness, std::size_t size,
                                   std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> freq(fitness.size(), 0.0);
  for (int k = 0; k < kSamples; ++k)
    freq[tournamentSelect(fitness, size, rng)] += 1.0 / kSamples;
  return freq;
}

TEST(GeneticOperators, TournamentWinProbabilitiesFollowTheRanks) {
  // n = 5 candidates, draws with replacement: P(rank j wins) = ((n - j)^s - (n - j - 1)^s) / n^s.
  const std::vector<double> fitness = {5.0, 1.0, 4.0, 2.0, 3.0};
  const std::array<std::size_t, 5> rank_of = {4, 0, 3, 1, 2};
  for (std::size_t size : {1U, 2U, 3U}) {
    const auto freq = winFrequencies(fitness, size, 43 + size);
    for (std::size_t i = 0; i < fitness.size(); ++i) {
      const double above = 5.0 - static_cast<double>(rank_of[i]);
      const double s = static_cast<double>(size);
      const double p = (std::pow(above, s) - std::pow(above - 1.0, s)) / std::pow(5.0, s);
      EXPECT_NEAR(freq[i], p, 5.0 * std::sqrt(p * (1.0 - p) / kSamples))
          << "size " << size << " index " << i;
    }
  }
}

TEST(GeneticOperators, TournamentTreatsNaNAsWorstAndHonoursTheExclusion) {
  // NaN loses to any number: index 0 wins only when both draws pick it (1/4).
  const auto freq = winFrequencies({kNaN, 7.0}, 2, 47);
  EXPECT_NEAR(freq[0], 0.25, 5.0 * std::sqrt(0.25 * 0.75 / kSamples));

  Rng rng(53);
  const std::vector<double> fitness = {1.0, 2.0, 3.0};
  std::array<int, 3> wins{};
  for (int k = 0; k < 10'000; ++k)
    ++wins[tournamentSelect(fitness, 2, rng, 0)];
  EXPECT_EQ(wins[0], 0);
  EXPECT_GT(wins[1], wins[2]);
  // An exclusion outside the range excludes nothing.
  EXPECT_LT(tournamentSelect(fitness, 3, rng, 7), 3U);
  EXPECT_THROW(tournamentSelect(fitness, 0, rng), std::invalid_argument);
  EXPECT_THROW(tournamentSelect(std::vector<double>{}, 2, rng), std::invalid_argument);
  EXPECT_THROW(tournamentSelect(std::vector<double>{1.0}, 2, rng, 0), std::invalid_argument);
}

}  // namespace

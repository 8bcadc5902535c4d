// A StudyRunner with a CandidateDistributor (candidate_distributor.hpp): the distributor is told
// of the run before the baseline, gets each batch's distinct designs that the cache lacks, and a
// run whose evaluations it spreads (here: evaluated last to first, some through the byte form a
// worker process sends) is bit-identical to one on the runner's own threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "rotorstudio/study/design_result_bytes.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

study::StudySpec smallStudy() {
  study::StudySpec s;
  s.name = "distributed";
  s.rotor = test::baselineRotor();
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.rotor.analysis.time_elements = 8;
  s.rotor.analysis.aero_stations = 10;
  s.rotor.analysis.modes = 6;
  s.variables = study::paperBounds(s.baseline());
  s.ga.population = 4;
  s.ga.generations = 1;  // the initial batch and one more: the cache serves the second
  s.ga.seed = 5;
  return s;
}

// Evaluates in reverse order, every other result through its bytes, and records what it saw.
class ReversingDistributor final : public study::CandidateDistributor {
 public:
  void prepare(const study::StudySpec& study, const std::string& model_key) override {
    prepared.push_back(study.name + " " + model_key);
  }
  std::vector<std::optional<study::DesignResult>> evaluate(
      const study::StudySpec&, const std::string&, std::span<const model::DesignVector> designs,
      const LocalEvaluation& local, std::stop_token) override {
    batches.emplace_back(designs.begin(), designs.end());
    std::vector<std::optional<study::DesignResult>> out(designs.size());
    for (std::size_t k = designs.size(); k-- > 0;) {
      out[k] = local(designs[k]);
      if (k % 2 == 0 && out[k]) {
        std::string bytes;
        study::appendBytes(bytes, *out[k]);
        std::string_view in = bytes;
        out[k] = study::readDesignResult(in);
      }
    }
    return out;
  }
  std::vector<std::string> prepared;
  std::vector<std::vector<model::DesignVector>> batches;
};

}  // namespace

TEST(CandidateDistributor, ADistributedRunEqualsTheRunOnThreads) {
  study::StudyRunner plain(smallStudy());
  const study::StudyResult expected = plain.run();

  study::StudyRunner runner(smallStudy());
  auto distributor = std::make_shared<ReversingDistributor>();
  runner.distributeWith(distributor);
  const study::StudyResult got = runner.run();

  ASSERT_EQ(distributor->prepared.size(), 1u);
  EXPECT_EQ(distributor->prepared[0], "distributed " + runner.modelKey());
  EXPECT_EQ(got.best.design, expected.best.design);
  EXPECT_EQ(got.best_objective, expected.best_objective);
  EXPECT_EQ(got.computed, expected.computed);
  EXPECT_EQ(got.ga.evaluations, expected.ga.evaluations);
  ASSERT_EQ(got.history.size(), expected.history.size());
  for (std::size_t g = 0; g < got.history.size(); ++g) {
    EXPECT_EQ(got.history[g].best_objective, expected.history[g].best_objective) << g;
    EXPECT_EQ(got.history[g].mean_objective, expected.history[g].mean_objective) << g;
    ASSERT_EQ(got.history[g].batch.size(), expected.history[g].batch.size()) << g;
    for (std::size_t i = 0; i < got.history[g].batch.size(); ++i)
      EXPECT_EQ(got.history[g].batch[i].normalized, expected.history[g].batch[i].normalized);
  }
  // Each batch sent holds distinct designs, none of them already evaluated.
  std::vector<model::DesignVector> seen = {runner.baseline().design};
  std::size_t sent = 0;
  for (const auto& batch : distributor->batches) {
    for (const model::DesignVector& x : batch) {
      EXPECT_EQ(std::count(seen.begin(), seen.end(), x), 0);
      seen.push_back(x);
      ++sent;
    }
  }
  EXPECT_EQ(sent, got.computed);
}

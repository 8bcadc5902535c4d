#pragma once
// Test helpers for runs that go on at once through one CandidateDistributor (`reproduce`'s
// independent runs): a small study of the coarse shipped rotor by seed, a run's result as text
// (everything that must not depend on where or beside what it ran), and runs started together.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotorstudio/study/candidate_distributor.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "support/coarse_rotor_json.hpp"

namespace rotorstudio::test {

// The coarse shipped rotor, two variables, population 4, three generations.
inline study::StudySpec smallStudy(std::uint64_t seed, int threads) {
  const nlohmann::json study = {
      {"format", "rotorstudio.study/1"},
      {"name", "concurrent runs"},
      {"rotor", coarseShippedRotorJson()},
      {"variables",
       {{{"name", "GJ"}, {"active", true}, {"lower", 0.004305}, {"upper", 0.007995}},
        {{"name", "mass"}, {"active", true}, {"lower", 0.8}, {"upper", 1.2}}}},
      {"objective", {{"kind", "minmax"}}},
      {"ga", {{"population", 4}, {"generations", 3}, {"seed", seed}, {"threads", threads}}}};
  return study::parseStudy(study.dump(), "the test's study",
                           [](const std::string&) { return study::RotorText{}; });
}

// The run's outcome and history, reals to 17 digits (wall times left out).
inline std::string resultText(const study::StudyResult& r) {
  std::string text;
  char number[40];
  const auto add = [&](double value) {
    std::snprintf(number, sizeof number, "%.17g ", value);
    text += number;
  };
  const auto addDesign = [&](const study::DesignResult& d) {
    for (const double x : d.design.asArray())
      add(x);
    text += d.converged ? "converged " : "failed " + d.failure + " ";
    for (const double f : d.normalized)
      add(f);
  };
  add(r.best_objective);
  addDesign(r.best);
  text += std::to_string(r.computed) + "\n";
  for (const study::StudyProgress& p : r.history) {
    text += std::to_string(p.generation) + ": ";
    add(p.best_objective);
    add(p.mean_objective);
    add(p.worst_objective);
    text += std::to_string(p.evaluations) + " " + std::to_string(p.computed) + " " +
            std::to_string(p.failed) + " |";
    for (const study::DesignResult& d : p.batch)
      addDesign(d);
    text += "\n";
  }
  return text;
}

// Each study run on its own thread, all at once, through `distributor`.
inline std::vector<std::string> runTogether(
    const std::vector<study::StudySpec>& studies,
    const std::shared_ptr<study::CandidateDistributor>& distributor) {
  std::vector<std::string> results(studies.size());
  {
    std::vector<std::jthread> threads;
    for (std::size_t k = 0; k < studies.size(); ++k) {
      threads.emplace_back([&, k] {
        study::StudyRunner runner(studies[k]);
        runner.distributeWith(distributor);
        results[k] = resultText(runner.run());
      });
    }
  }
  return results;
}

// Each study run alone, in this process, on its own threads.
inline std::vector<std::string> runAlone(const std::vector<study::StudySpec>& studies) {
  std::vector<std::string> results;
  for (const study::StudySpec& s : studies)
    results.push_back(resultText(study::StudyRunner(s).run()));
  return results;
}

}  // namespace rotorstudio::test

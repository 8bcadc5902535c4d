// Study files (docs/interfaces.md `rotorstudio.study/1`): the shipped cases, the round trip, rotor
// paths relative to the study file, and every kind of broken input refused with the file and
// the key named. Also the design space's genes and the evaluation cache's keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/study/design_space.hpp"
#include "rotorstudio/study/evaluation_cache.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;
using nlohmann::json;

namespace {

std::string readSource(const std::string& relative) {
  std::ifstream in(test::sourcePath(relative));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped resources, read from the source tree (the engine does not link the resources).
std::optional<std::string_view> findResource(std::string_view name) {
  static std::map<std::string, std::string, std::less<>> texts;
  const std::string path = "resources/" + std::string(name);
  if (!std::filesystem::exists(test::sourcePath(path)))
    return std::nullopt;
  auto [it, inserted] = texts.try_emplace(std::string(name), readSource(path));
  return std::string_view(it->second);
}

study::StudySpec parse(const json& document) {
  return study::parseStudy(document.dump(), "test.study.json", [](const std::string& path) {
    const auto text = findResource(path.substr(3));  // "../rotors/..." as in the shipped cases
    if (!text)
      throw InputError(path, "(file)", "no such rotor");
    return study::RotorText{std::string(*text), path};
  });
}

json caseTwo() {
  return json::parse(readSource("resources/studies/case2.study.json"));
}

// The message of the InputError that parsing `document` throws ("" if none).
std::string failure(const json& document) {
  try {
    parse(document);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StudyFile, ShippedCasesAreThePapers) {
  const auto base = model::baselineDesign(test::baselineRotor()).asArray();
  for (int c = 1; c <= 3; ++c) {
    const study::StudySpec s = study::presetStudy(c, findResource);
    EXPECT_EQ(s.objective.kind,
              c == 1 ? study::ObjectiveKind::Euclidean : study::ObjectiveKind::MinMax);
    EXPECT_EQ(s.rotor.analysis.inflow,
              c == 3 ? model::InflowKind::FreeWake : model::InflowKind::Linear);
    EXPECT_EQ(s.rotor.analysis.aerodynamics, model::Aerodynamics::Unsteady);
    EXPECT_EQ(s.ga.population, 20);
    EXPECT_EQ(s.ga.generations, 30);
    EXPECT_DOUBLE_EQ(s.ga.crossover_rate, 0.5);
    EXPECT_DOUBLE_EQ(s.ga.mutation_rate, 0.2);
    for (std::size_t k = 0; k < 4; ++k) {
      const double limit = k < 3 ? 0.3 : 0.2;  // the paper's move limits
      EXPECT_TRUE(s.variables[k].active);
      EXPECT_NEAR(s.variables[k].lower, base[k] * (1 - limit), 1e-12) << k;
      EXPECT_NEAR(s.variables[k].upper, base[k] * (1 + limit), 1e-12) << k;
    }
  }
  EXPECT_THROW(study::presetStudy(4, findResource), InputError);
}

TEST(StudyFile, RoundTripsThroughWriteStudy) {
  json d = caseTwo();
  d["objective"] = {{"kind", "weighted"}, {"weights", {1, 2, 0, 1, 1, 0.5}}};
  d["variables"][2]["active"] = false;
  d["ga"]["operators"] = {"averaging", "mutation"};
  d["ga"]["seed"] = 12345;
  const study::StudySpec s = parse(d);
  const std::string written = study::writeStudy(s);
  const study::StudySpec again =
      study::parseStudy(written, "written", [](const std::string&) -> study::RotorText {
        throw InputError("written", "rotor", "the rotor is inline");
      });
  EXPECT_EQ(study::writeStudy(again), written);
  EXPECT_EQ(again.objective.weights[1], 2.0);
  EXPECT_FALSE(again.variables[2].active);
  EXPECT_FALSE(again.ga.operators.heuristic_crossover);
  EXPECT_EQ(again.ga.seed, 12345u);
}

TEST(StudyFile, RotorPathIsRelativeToTheStudyFile) {
  const auto dir = std::filesystem::temp_directory_path() / "rotorstudio_study_file_test";
  std::filesystem::create_directories(dir / "rotors");
  std::ofstream(dir / "rotors" / "blade.rotor.json")
      << readSource("resources/rotors/bo105-like.rotor.json");
  json d = caseTwo();
  d["rotor"] = "rotors/blade.rotor.json";
  std::ofstream(dir / "my.study.json") << d.dump();
  const study::StudySpec s = study::readStudyFile(dir / "my.study.json");
  EXPECT_EQ(s.rotor.blades, 4);
  d["rotor"] = "rotors/missing.rotor.json";
  std::ofstream(dir / "bad.study.json") << d.dump();
  try {
    study::readStudyFile(dir / "bad.study.json");
    FAIL() << "a missing rotor file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.rotor.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(StudyFile, BrokenInputNamesTheKey) {
  const auto expectKey = [](const json& d, const std::string& key) {
    const std::string message = failure(d);
    EXPECT_NE(message.find("test.study.json"), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << "expected key " << key << ": " << message;
  };
  json d = caseTwo();
  d["format"] = "rotorstudio.study/9";
  expectKey(d, "format");
  d = caseTwo();
  d.erase("rotor");
  expectKey(d, "rotor");
  d = caseTwo();
  d["rotor"] = 42;
  expectKey(d, "rotor");
  d = caseTwo();
  d["variables"][0]["name"] = "EIx";
  expectKey(d, "name");
  d = caseTwo();
  d["variables"][1]["name"] = "EIy";
  expectKey(d, "listed twice");
  d = caseTwo();
  d["variables"][0]["lower"] = 0.02;
  expectKey(d, "lower");
  d = caseTwo();
  d["variables"][3]["upper"] = -1.0;
  expectKey(d, "upper");
  d = caseTwo();
  d["variables"][3]["upper"] = "1.2";
  expectKey(d, "upper");
  d = caseTwo();
  for (auto& v : d["variables"])
    v["active"] = false;
  expectKey(d, "variables");
  d = caseTwo();
  d["objective"]["kind"] = "maxmin";
  expectKey(d, "kind");
  d = caseTwo();
  d["objective"] = {{"kind", "weighted"}, {"weights", {1, 2}}};
  expectKey(d, "weights");
  d = caseTwo();
  d["objective"] = {{"kind", "weighted"}, {"weights", {0, 0, 0, 0, 0, 0}}};
  expectKey(d, "weights");
  d = caseTwo();
  d["ga"]["operators"] = {"averaging", "crossbreed"};
  expectKey(d, "operators");
  d = caseTwo();
  d["ga"]["operators"] = json::array();
  expectKey(d, "ga");
  d = caseTwo();
  d["ga"]["population"] = 1;
  expectKey(d, "population");
  d = caseTwo();
  d["ga"]["elitism"] = 20;
  expectKey(d, "elitism");
  d = caseTwo();
  d["ga"]["threads"] = 0;
  expectKey(d, "threads");
  d = caseTwo();
  d["model"]["inflow"] = "vortex";
  expectKey(d, "inflow");
}

TEST(StudyFile, NotJsonIsRefused) {
  EXPECT_THROW(study::parseStudy("{not json", "x.study.json", {}), InputError);
  EXPECT_THROW(study::parseStudy("[1, 2]", "x.study.json", {}), InputError);
  EXPECT_THROW(study::parseStudy("", "x.study.json", {}), InputError);
}

TEST(DesignSpace, GenesAreTheActiveVariables) {
  json d = caseTwo();
  d["variables"][1]["active"] = false;
  const study::StudySpec s = parse(d);
  const study::DesignSpace space(s);
  ASSERT_EQ(space.active(), (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(space.bounds().lower.size(), 3u);
  const model::DesignVector x = space.design({0.012, 0.007, 1.1});
  EXPECT_EQ(x, (model::DesignVector{0.012, s.baseline().EIz, 0.007, 1.1}));
  EXPECT_EQ(space.genome(x), (optim::Genome{0.012, 0.007, 1.1}));
  EXPECT_THROW(space.design({0.012}), std::invalid_argument);
}

TEST(EvaluationCache, KeysOnTheExactDesignAndTheModel) {
  auto rotor = test::baselineRotor();
  const std::string key = study::modelKey(rotor);
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(study::modelKey(rotor), key);
  rotor.analysis.aero_stations += 1;
  const std::string other = study::modelKey(rotor);
  EXPECT_NE(other, key);
  study::EvaluationCache cache;
  study::DesignResult r;
  r.design = {0.01, 0.02, 0.005, 1.0};
  r.converged = true;
  r.normalized = {1, 2, 3, 4, 5, 6};
  cache.insert(key, r);
  ASSERT_TRUE(cache.find(key, r.design).has_value());
  EXPECT_EQ(cache.find(key, r.design)->normalized[2], 3.0);
  EXPECT_FALSE(cache.find(other, r.design).has_value());
  EXPECT_FALSE(cache.find(key, {0.01, 0.02, 0.005, std::nextafter(1.0, 2.0)}).has_value());
  EXPECT_EQ(cache.hits(), 2u);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(DesignResult, FailedDesignsHaveAnInfiniteObjective) {
  study::DesignResult r;
  r.converged = false;
  const study::ObjectiveSpec minmax;
  EXPECT_EQ(study::objectiveOf(r, minmax, {1, 1, 1, 1, 1, 1}), study::kFailedObjective);
  r.converged = true;
  r.normalized = {0.5, 1, 1, 1, 1, 2};
  EXPECT_DOUBLE_EQ(study::objectiveOf(r, minmax, {1, 1, 1, 1, 1, 1}), 2.0);
  const auto reduction = study::reductionPercent(r.normalized, {1, 1, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(reduction[0], 50.0);
  EXPECT_DOUBLE_EQ(reduction[5], -100.0);
}

// A misspelled or unknown key of a study file is refused with the nearest known key; "x-..."
// keys and an "extensions" object hold notes.
TEST(StudyFile, UnknownKeysAreRefusedWithTheNearestKnownKey) {
  const auto expectRefused = [](const json& d, const std::string& key, const std::string& near) {
    const std::string message = failure(d);
    EXPECT_NE(message.find("test.study.json: " + key + ": unknown key"), std::string::npos)
        << message;
    EXPECT_NE(message.find("did you mean '" + near + "'?"), std::string::npos) << message;
  };
  json d = caseTwo();
  d["ga"]["populaton"] = 10;
  expectRefused(d, "ga.populaton", "population");
  d = caseTwo();
  d["objectve"] = {{"kind", "minmax"}};
  expectRefused(d, "objectve", "objective");
  d = caseTwo();
  d["variables"][2]["uper"] = 0.007;
  expectRefused(d, "variables[2].uper", "upper");
  d = caseTwo();
  d["model"]["inflw"] = "linear";
  expectRefused(d, "model.inflw", "inflow");
  d = caseTwo();
  d["x-note"] = "case II as in the paper";
  d["extensions"] = {{"owner", "a user"}};
  d["ga"]["x-why"] = "small";
  EXPECT_EQ(failure(d), "");
}

// Issue 35 item 5: the study's evaluation budget (docs/study.md): defaults, read and written,
// and refused with its key when negative or unknown.
TEST(StudyFile, TheEvaluationBudgetIsReadWrittenAndChecked) {
  json d = caseTwo();
  EXPECT_EQ(parse(d).budget, study::EvaluationBudgetSpec{});
  EXPECT_EQ(parse(d).budget.response_iterations, 1000);
  EXPECT_EQ(parse(d).budget.wall_s, 0.0);
  d["budget"] = {{"response_iterations", 250}, {"wall_s", 2.5}};
  const study::StudySpec s = parse(d);
  EXPECT_EQ(s.budget.response_iterations, 250);
  EXPECT_EQ(s.budget.wall_s, 2.5);
  const study::StudySpec again = study::parseStudy(
      study::writeStudy(s), "written", [](const std::string&) -> study::RotorText {
        throw InputError("written", "rotor", "the rotor is inline");
      });
  EXPECT_EQ(again.budget, s.budget);
  d["budget"] = {{"response_iterations", -1}};
  EXPECT_NE(failure(d).find("budget.response_iterations"), std::string::npos) << failure(d);
  d["budget"] = {{"wall_s", -1.0}};
  EXPECT_NE(failure(d).find("wall_s"), std::string::npos) << failure(d);
  d["budget"] = {{"wall_seconds", 1.0}};
  EXPECT_NE(failure(d).find("wall_seconds"), std::string::npos) << failure(d);
}

namespace {

// Case II with `optimizer` in place of its "ga".
json withOptimizer(const json& optimizer) {
  json d = caseTwo();
  d.erase("ga");
  d["optimizer"] = optimizer;
  return d;
}

}  // namespace

TEST(StudyFile, OptimizerNamesThePagmoOptimizersAndTheirSettings) {
  const study::StudySpec c = parse(withOptimizer(
      {{"kind", "cmaes"}, {"population", 12}, {"seed", 4}, {"threads", 2}, {"sigma0", 0.2}}));
  EXPECT_EQ(c.optimizer, optim::OptimizerKind::Cmaes);
  EXPECT_EQ(c.ga.population, 12);
  EXPECT_EQ(c.ga.generations, 90);  // the default budget: 20 x 91 = 1820 at population 20
  EXPECT_EQ(c.ga.seed, 4u);
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.pagmo.sigma0, 0.2);
  EXPECT_EQ(study::evaluationBudget(c), 12u * 91u);
  const study::StudySpec e = parse(withOptimizer({{"kind", "de"},
                                                  {"generations", 10},
                                                  {"variant", 5},
                                                  {"restart_tolerance", 0},
                                                  {"restart_growth", 1}}));
  EXPECT_EQ(e.optimizer, optim::OptimizerKind::De);
  EXPECT_EQ(e.ga.population, 20);
  EXPECT_EQ(e.pagmo.de_variant, 5);
  EXPECT_EQ(e.pagmo.restart_tolerance, 0.0);
  EXPECT_EQ(c.pagmo.restart_tolerance, 1e-4);
  EXPECT_EQ(e.pagmo.restart_growth, 1);
  EXPECT_EQ(c.pagmo.restart_growth, 2);  // IPOP restarts by default
  EXPECT_EQ(study::evaluationBudget(e), 220u);
  const study::StudySpec g =
      parse(withOptimizer({{"kind", "paper_ga"}, {"population", 10}, {"mutation_rate", 0.3}}));
  EXPECT_EQ(g.optimizer, optim::OptimizerKind::PaperGa);
  EXPECT_EQ(g.ga.population, 10);
  EXPECT_EQ(g.ga.generations, 30);
  EXPECT_EQ(g.ga.mutation_rate, 0.3);
  EXPECT_EQ(study::evaluationBudget(parse(caseTwo())), 1820u);
  for (const study::StudySpec& s : {c, e}) {
    const std::string written = study::writeStudy(s);
    const study::StudySpec again =
        study::parseStudy(written, "written", [](const std::string&) -> study::RotorText {
          throw InputError("written", "rotor", "the rotor is inline");
        });
    EXPECT_EQ(study::writeStudy(again), written);
    EXPECT_EQ(again.optimizer, s.optimizer);
    EXPECT_EQ(again.ga.generations, s.ga.generations);
    EXPECT_EQ(again.pagmo, s.pagmo);
  }
}

TEST(StudyFile, BrokenOptimizerSettingsNameTheKey) {
  const auto expectMessage = [](const json& d, const std::string& text) {
    const std::string message = failure(d);
    EXPECT_NE(message.find("test.study.json: " + text), std::string::npos) << message;
  };
  expectMessage(withOptimizer({{"kind", "cma"}}), "optimizer.kind");
  expectMessage(withOptimizer({{"population", 10}}), "optimizer.kind");
  expectMessage(withOptimizer({{"kind", "cmaes"}, {"sigma0", 0}}), "optimizer.sigma0");
  expectMessage(withOptimizer({{"kind", "cmaes"}, {"sigma0", 1.5}}), "optimizer.sigma0");
  expectMessage(withOptimizer({{"kind", "de"}, {"variant", 19}}), "optimizer.variant");
  expectMessage(withOptimizer({{"kind", "cmaes"}, {"restart_tolerance", -1}}),
                "optimizer.restart_tolerance");
  expectMessage(withOptimizer({{"kind", "cmaes"}, {"restart_growth", 9}}),
                "optimizer.restart_growth");
  expectMessage(withOptimizer({{"kind", "de"}, {"population", 6}}), "optimizer: ");
  // The GA's operator settings belong to the paper's GA only; sigma0 to CMA-ES only.
  expectMessage(withOptimizer({{"kind", "cmaes"}, {"mutation_rate", 0.2}}),
                "optimizer.mutation_rate: unknown key");
  expectMessage(withOptimizer({{"kind", "paper_ga"}, {"sigma0", 0.2}}),
                "optimizer.sigma0: unknown key");
  expectMessage(withOptimizer({{"kind", "de"}, {"sigma0", 0.2}}), "optimizer.sigma0: unknown key");
  json both = caseTwo();
  both["optimizer"] = {{"kind", "cmaes"}};
  expectMessage(both, "optimizer: give the optimizer's settings here or in \"ga\"");
  const std::string near = failure(withOptimizer({{"kind", "cmaes"}, {"sigma", 0.2}}));
  EXPECT_NE(near.find("did you mean 'sigma0'?"), std::string::npos) << near;
}

namespace {

json paretoStudy(const json& optimizer, const json& names) {
  json d = withOptimizer(optimizer);
  d["objective"] = {{"kind", "pareto"}, {"objectives", names}};
  return d;
}

}  // namespace

TEST(StudyFile, ParetoObjectivesRunByNsga2AreReadAndWritten) {
  const study::StudySpec s = parse(paretoStudy(
      {{"kind", "nsga2"}, {"population", 12}, {"generations", 3}, {"cr", 0.9}, {"eta_m", 20}},
      {"Fz", "My", "mass"}));
  EXPECT_EQ(s.optimizer, optim::OptimizerKind::Nsga2);
  EXPECT_EQ(s.objective.kind, study::ObjectiveKind::Pareto);
  EXPECT_EQ(s.objective.pareto, (std::vector<std::size_t>{2, 4, 8}));
  EXPECT_EQ(s.pagmo.nsga2.cr, 0.9);
  EXPECT_EQ(s.pagmo.nsga2.eta_c, 10.0);  // pagmo's defaults for what is not given
  EXPECT_EQ(s.pagmo.nsga2.m, 0.01);
  EXPECT_EQ(s.pagmo.nsga2.eta_m, 20.0);
  EXPECT_EQ(study::evaluationBudget(s), 48u);
  const std::string written = study::writeStudy(s);
  const study::StudySpec again =
      study::parseStudy(written, "written", [](const std::string&) -> study::RotorText {
        throw InputError("written", "rotor", "the rotor is inline");
      });
  EXPECT_EQ(study::writeStudy(again), written);
  EXPECT_EQ(again.objective.pareto, s.objective.pareto);
  EXPECT_EQ(again.pagmo, s.pagmo);
  EXPECT_EQ(study::settingsName(s),
            "pareto objective, linear (Drees) inflow, unsteady "
            "aerodynamics, NSGA-II");
}

TEST(StudyFile, BrokenParetoStudiesNameTheKey) {
  const auto expectMessage = [](const json& d, const std::string& text) {
    const std::string message = failure(d);
    EXPECT_NE(message.find(text), std::string::npos) << message;
  };
  const json nsga2 = {{"kind", "nsga2"}, {"population", 8}};
  expectMessage(paretoStudy({{"kind", "cmaes"}}, {"Fz", "My"}),
                "optimizer.kind: a pareto objective needs the multi-objective optimizer \"nsga2\"");
  expectMessage(withOptimizer(nsga2), "objective.kind: nsga2 is multi-objective");
  expectMessage(paretoStudy(nsga2, {"Fz", "Myy"}),
                "objective.objectives: unknown objective \"Myy\"; did you mean \"My\"?");
  expectMessage(paretoStudy(nsga2, {"Fz", "minmx"}), "did you mean \"minmax\"?");
  EXPECT_EQ(failure(paretoStudy(nsga2, {"Fz", "Myy"})).rfind("test.study.json: ", 0), 0u);
  expectMessage(paretoStudy(nsga2, {"Fz"}),
                "objective.objectives: expected two or three objectives, got 1");
  expectMessage(paretoStudy(nsga2, {"Fx", "Fy", "Fz", "Mx"}), "got 4");
  expectMessage(paretoStudy(nsga2, {"Fz", "Fz"}), "\"Fz\" is listed twice");
  expectMessage(paretoStudy({{"kind", "nsga2"}, {"population", 10}}, {"Fz", "My"}),
                "optimizer: optimizer settings: population: must be a multiple of 4 for nsga2");
  expectMessage(paretoStudy({{"kind", "nsga2"}, {"population", 4}}, {"Fz", "My"}),
                "population: must be at least 8");
  expectMessage(paretoStudy({{"kind", "nsga2"}, {"cr", 1.0}}, {"Fz", "My"}), "optimizer.cr");
  expectMessage(paretoStudy({{"kind", "nsga2"}, {"stall_generations", 3}}, {"Fz", "My"}),
                "optimizer.stall_generations: unknown key");
  json objectives_on_minmax = caseTwo();
  objectives_on_minmax["objective"] = {{"kind", "minmax"}, {"objectives", {"Fz", "My"}}};
  expectMessage(objectives_on_minmax, "objective.objectives: only a pareto objective");
  json missing = withOptimizer(nsga2);
  missing["objective"] = {{"kind", "pareto"}};
  expectMessage(missing, "objective.objectives: missing key");
}

TEST(StudyFile, ConstraintsAreReadWrittenAndChecked) {
  json d = caseTwo();
  EXPECT_FALSE(parse(d).constraints.any());
  // A study without constraints is written without the key, as before constraints existed.
  EXPECT_EQ(json::parse(study::writeStudy(parse(d))).count("constraints"), 0u);
  d["constraints"] = {
      {"frequency_placement",
       {{"margin_per_rev", 0.15}, {"speed_range", {0.95, 1.05}}, {"exclude", {"flap 1", "lag 1"}}}},
      {"rotational_inertia", {{"min_fraction", 0.95}}},
      {"blade_mass", {{"max_fraction", 1.1}}},
      {"collective", {{"lower_deg", 2.0}, {"upper_deg", 14.0}}},
      {"steady_hub_loads", {{"max_change", 0.1}}}};
  const study::StudySpec s = parse(d);
  ASSERT_TRUE(s.constraints.frequency_placement);
  EXPECT_EQ(s.constraints.frequency_placement->margin_per_rev, 0.15);
  EXPECT_EQ(s.constraints.frequency_placement->up_to_per_rev, 6.0);  // the default
  EXPECT_EQ(s.constraints.frequency_placement->speeds, 3);           // a range's default
  EXPECT_EQ(s.constraints.frequency_placement->exclude,
            (std::vector<std::string>{"flap 1", "lag 1"}));
  EXPECT_EQ(s.constraints.rotational_inertia->min_fraction, 0.95);
  EXPECT_EQ(s.constraints.blade_mass->min_fraction, 0.0);
  EXPECT_EQ(s.constraints.blade_mass->max_fraction, 1.1);
  EXPECT_EQ(s.constraints.collective->upper_deg, 14.0);
  EXPECT_EQ(s.constraints.steady_hub_loads->max_change, 0.1);
  const study::StudySpec again = study::parseStudy(
      study::writeStudy(s), "written", [](const std::string&) -> study::RotorText {
        throw InputError("written", "rotor", "the rotor is inline");
      });
  EXPECT_EQ(again.constraints, s.constraints);

  d["constraints"] = {{"frequency_placement", {{"margin_per_rev", 0.7}}}};
  EXPECT_NE(failure(d).find("constraints.frequency_placement.margin_per_rev"), std::string::npos)
      << failure(d);
  d["constraints"] = {{"frequency_placement", {{"exclude", {"pitch 1"}}}}};
  EXPECT_NE(failure(d).find("constraints.frequency_placement.exclude"), std::string::npos)
      << failure(d);
  d["constraints"] = {{"rotational_inertia", json::object()}};
  EXPECT_NE(failure(d).find("constraints.rotational_inertia.min_fraction"), std::string::npos)
      << failure(d);
  d["constraints"] = {{"mass", {{"min_fraction", 0.9}}}};
  EXPECT_NE(failure(d).find("blade_mass"), std::string::npos) << failure(d);  // the nearest key
}

TEST(StudyFile, ConditionsAreReadWrittenAndChecked) {
  json d = caseTwo();
  EXPECT_TRUE(parse(d).conditions.empty());
  EXPECT_EQ(json::parse(study::writeStudy(parse(d))).count("conditions"), 0u);
  d["conditions"] = {{{"advance_ratio", 0.15}, {"ct_over_sigma", 0.07}},
                     {{"advance_ratio", 0.35}, {"ct_over_sigma", 0.08}, {"weight", 2.0}}};
  d["objective"]["over_conditions"] = "worst";
  const study::StudySpec s = parse(d);
  ASSERT_EQ(s.conditions.size(), 2u);
  EXPECT_EQ(s.conditions[0], (study::ConditionSpec{0.15, 0.07, 1.0}));  // weight 1 by default
  EXPECT_EQ(s.conditions[1], (study::ConditionSpec{0.35, 0.08, 2.0}));
  EXPECT_EQ(s.combine, study::ConditionCombination::Worst);
  EXPECT_EQ(study::settingsName(s),
            "min-max objective (worst of 2 flight conditions), linear (Drees) inflow, unsteady "
            "aerodynamics");
  const study::StudySpec again = study::parseStudy(
      study::writeStudy(s), "written", [](const std::string&) -> study::RotorText {
        throw InputError("written", "rotor", "the rotor is inline");
      });
  EXPECT_EQ(again.conditions, s.conditions);
  EXPECT_EQ(again.combine, s.combine);
  // The condition's study: the rotor at that condition, alone.
  const study::StudySpec second = study::conditionStudy(s, 1);
  EXPECT_EQ(second.rotor.flight.advance_ratio, 0.35);
  EXPECT_EQ(second.rotor.flight.ct_over_sigma, 0.08);
  EXPECT_TRUE(second.conditions.empty());

  d["conditions"][1]["advance_ratio"] = 0.7;
  EXPECT_NE(failure(d).find("conditions[1].advance_ratio"), std::string::npos) << failure(d);
  d["conditions"][1]["advance_ratio"] = 0.35;
  d["conditions"][0]["weight"] = 0.0;
  d["conditions"][1]["weight"] = 0.0;
  EXPECT_NE(failure(d).find("every weight is zero"), std::string::npos) << failure(d);
  d["conditions"] = json::array();
  EXPECT_NE(failure(d).find("conditions"), std::string::npos) << failure(d);
  d["conditions"] = {{{"advance_ratio", 0.15}, {"ct_over_sigma", 0.07}, {"mu", 0.1}}};
  EXPECT_NE(failure(d).find("mu"), std::string::npos) << failure(d);
  d = caseTwo();
  d["objective"]["over_conditions"] = "best";
  EXPECT_NE(failure(d).find("over_conditions"), std::string::npos) << failure(d);
}

TEST(StudySpec, ConditionsCombineAsAWeightedSumOrTheWorstEachOverItsBaseline) {
  study::StudySpec s;
  EXPECT_EQ(study::combineConditions(s, {0.8}, {1.0}), 0.8);  // no conditions: J itself
  s.conditions = {{0.3, 0.07, 1.0}};
  EXPECT_EQ(study::combineConditions(s, {0.03}, {0.04}), 0.03);  // one: unscaled, the study's own
  s.conditions = {{0.3, 0.07, 0.5}, {0.15, 0.07, 2.0}};
  EXPECT_DOUBLE_EQ(study::combineConditions(s, {0.9, 0.03}, {1.0, 0.04}), 0.5 * 0.9 + 2.0 * 0.75);
  s.combine = study::ConditionCombination::Worst;
  EXPECT_DOUBLE_EQ(study::combineConditions(s, {0.9, 0.03}, {1.0, 0.04}), 0.9);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(study::combineConditions(s, {0.9, inf}, {1.0, 0.04}), inf);
}

// Study file reading and writing (docs/interfaces.md, `rotorstudio.study/1`).
#include "rotorstudio/study/study_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/json_reader.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "study_file_keys.hpp"

namespace rotorstudio::study {

namespace {

using model::Bound;
using model::JsonReader;
using nlohmann::json;

constexpr std::initializer_list<const char*> kVariables = {"EIy", "EIz", "GJ", "mass"};
constexpr std::initializer_list<const char*> kObjectives = {"euclidean", "minmax", "weighted",
                                                            "pareto"};
constexpr std::array<const char*, 3> kOperators = {"averaging", "heuristic", "mutation"};
constexpr std::initializer_list<const char*> kOptimizers = {"paper_ga", "cmaes", "de", "nsga2"};
constexpr int kPagmoGenerations = 90;

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "(file)", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A JSON array of exactly `count` finite numbers (count 0: any length >= 1).
std::vector<double> numbers(const JsonReader& r, const std::string& key, std::size_t count) {
  const json& a = r.array(key);
  if (count != 0 && a.size() != count)
    r.fail(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(a.size()));
  std::vector<double> out;
  for (const auto& v : a) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      r.fail(key, "expected finite numbers only");
    out.push_back(v.get<double>());
  }
  return out;
}

model::RotorSpec readRotor(const JsonReader& top, const json& document, const std::string& source,
                           const RotorResolver& resolve) {
  if (!document.contains("rotor"))
    top.fail("rotor", "missing key");
  const json& rotor = document.at("rotor");
  if (rotor.is_string()) {
    const RotorText t = resolve(rotor.get<std::string>());
    return model::parseRotor(t.text, t.source);
  }
  if (!rotor.is_object())
    top.fail("rotor", "expected a rotor object or a path to a rotor file");
  return model::parseRotor(rotor.dump(), source + " (rotor)");
}

void readModel(const JsonReader& r, model::AnalysisSettings& a) {
  r.refuseUnknownKeys(keys::kModel);
  a.inflow = static_cast<model::InflowKind>(
      r.choice("inflow", model::kInflowNames, static_cast<int>(a.inflow)));
  a.aerodynamics = static_cast<model::Aerodynamics>(
      r.choice("aerodynamics", model::kAerodynamicsNames, static_cast<int>(a.aerodynamics)));
}

void readVariables(const JsonReader& top, StudySpec& s) {
  const json& list = top.array("variables");
  std::array<bool, 4> seen{};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonReader v = top.element("variables", i);
    v.refuseUnknownKeys(keys::kVariable);
    const auto k = static_cast<std::size_t>(v.choice("name", kVariables));
    if (seen[k])
      v.fail("name", std::string("\"") + kVariables.begin()[k] + "\" is listed twice");
    seen[k] = true;
    VariableSpec& spec = s.variables[k];
    spec.active = v.boolean("active", true);
    spec.lower = v.number("lower", Bound::Positive);
    spec.upper = v.number("upper", Bound::Positive);
    if (spec.lower > spec.upper)
      v.fail("lower", "must not exceed upper");
  }
}

// A pareto objective's "objectives": two or three of kParetoObjectiveNames (an unknown one
// refused naming the nearest name; the count and repeats are validateStudy's).
void readParetoNames(const JsonReader& r, ObjectiveSpec& o) {
  if (!r.has("objectives"))
    r.fail("objectives", "missing key (a pareto objective lists two or three objectives)");
  for (const auto& v : r.array("objectives")) {
    if (!v.is_string())
      r.fail("objectives", "expected names only, got " + v.dump());
    const std::string name = v.get<std::string>();
    const auto& names = kParetoObjectiveNames;
    const auto found = std::find_if(names.begin(), names.end(),
                                    [&name](const char* known) { return name == known; });
    if (found == names.end())
      r.fail("objectives", "unknown objective \"" + name + "\"; did you mean \"" +
                               model::nearestName(name, names) + "\"?");
    o.pareto.push_back(static_cast<std::size_t>(found - names.begin()));
  }
}

ObjectiveSpec readObjective(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kObjective);
  ObjectiveSpec o;
  o.kind = static_cast<ObjectiveKind>(r.choice("kind", kObjectives));
  if (o.kind == ObjectiveKind::Euclidean) {
    if (r.has("weights")) {
      const auto w = numbers(r, "weights", 2);
      o.euclidean.force_weight = w[0];
      o.euclidean.moment_weight = w[1];
    }
    if (r.has("utopia")) {
      const auto u = numbers(r, "utopia", 6);
      std::copy(u.begin(), u.end(), o.euclidean.utopia.begin());
    }
  } else if (o.kind == ObjectiveKind::Weighted && r.has("weights")) {
    const auto w = numbers(r, "weights", 6);
    std::copy(w.begin(), w.end(), o.weights.begin());
  } else if (o.kind == ObjectiveKind::Pareto) {
    readParetoNames(r, o);
  }
  if (o.kind != ObjectiveKind::Pareto && r.has("objectives"))
    r.fail("objectives", "only a pareto objective lists objectives");
  return o;
}

EvaluationBudgetSpec readBudget(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kBudget);
  EvaluationBudgetSpec b;
  b.response_iterations = r.integer("response_iterations", 0, INT_MAX, b.response_iterations);
  b.wall_s = r.number("wall_s", Bound::NonNegative, b.wall_s);
  return b;
}

// "conditions": an array of {advance_ratio, ct_over_sigma, weight}, at least one (checked by
// validateStudy once the study is read).
std::vector<ConditionSpec> readConditions(const JsonReader& top) {
  const json& list = top.array("conditions");
  if (list.empty())
    top.fail("conditions", "give at least one condition, or leave the key out");
  std::vector<ConditionSpec> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonReader c = top.element("conditions", i);
    c.refuseUnknownKeys(keys::kCondition);
    ConditionSpec k;
    k.advance_ratio = c.number("advance_ratio", Bound::NonNegative);
    k.ct_over_sigma = c.number("ct_over_sigma", Bound::Positive);
    k.weight = c.number("weight", Bound::NonNegative, k.weight);
    out.push_back(k);
  }
  return out;
}

// "constraints": the entries present switched on, with their settings (checked by
// validateConstraints once the study is read).
ConstraintsSpec readConstraints(const JsonReader& r) {
  r.refuseUnknownKeys(keys::kConstraints);
  ConstraintsSpec c;
  if (r.has(kFrequencyPlacement)) {
    const JsonReader f = r.object(kFrequencyPlacement);
    f.refuseUnknownKeys(keys::kFrequencyPlacement);
    FrequencyPlacementSpec p;
    p.margin_per_rev = f.number("margin_per_rev", Bound::Positive, p.margin_per_rev);
    p.up_to_per_rev = f.number("up_to_per_rev", Bound::Positive, p.up_to_per_rev);
    p.highest_harmonic = f.integer("highest_harmonic", 0, 50, p.highest_harmonic);
    if (f.has("speed_range")) {
      const auto range = numbers(f, "speed_range", 2);
      p.speed_min = range[0];
      p.speed_max = range[1];
      p.speeds = 3;
    }
    p.speeds = f.integer("speeds", 1, 21, p.speeds);
    if (f.has("exclude")) {
      p.exclude.clear();
      for (const auto& name : f.array("exclude")) {
        if (!name.is_string())
          f.fail("exclude", "expected mode names such as \"flap 1\"");
        p.exclude.push_back(name.get<std::string>());
      }
    }
    c.frequency_placement = p;
  }
  if (r.has(kRotationalInertia)) {
    const JsonReader i = r.object(kRotationalInertia);
    i.refuseUnknownKeys(keys::kInertia);
    c.rotational_inertia = FractionBoundsSpec{i.number("min_fraction", Bound::Positive), 0.0};
  }
  if (r.has(kBladeMass)) {
    const JsonReader m = r.object(kBladeMass);
    m.refuseUnknownKeys(keys::kMass);
    c.blade_mass = FractionBoundsSpec{m.number("min_fraction", Bound::NonNegative, 0.0),
                                      m.number("max_fraction", Bound::NonNegative, 0.0)};
  }
  if (r.has(kCollective)) {
    const JsonReader t = r.object(kCollective);
    t.refuseUnknownKeys(keys::kCollective);
    c.collective = CollectiveBoundsSpec{t.number("lower_deg"), t.number("upper_deg")};
  }
  if (r.has(kSteadyHubLoads)) {
    const JsonReader l = r.object(kSteadyHubLoads);
    l.refuseUnknownKeys(keys::kSteadyLoads);
    c.steady_hub_loads = SteadyLoadsSpec{l.number("max_change", Bound::Positive)};
  }
  return c;
}

json writeConstraints(const ConstraintsSpec& c) {
  json out = json::object();
  if (const auto& f = c.frequency_placement) {
    out[kFrequencyPlacement] = {{"margin_per_rev", f->margin_per_rev},
                                {"up_to_per_rev", f->up_to_per_rev},
                                {"highest_harmonic", f->highest_harmonic},
                                {"speed_range", {f->speed_min, f->speed_max}},
                                {"speeds", f->speeds},
                                {"exclude", f->exclude}};
  }
  if (c.rotational_inertia)
    out[kRotationalInertia] = {{"min_fraction", c.rotational_inertia->min_fraction}};
  if (c.blade_mass) {
    out[kBladeMass] = {{"min_fraction", c.blade_mass->min_fraction},
                       {"max_fraction", c.blade_mass->max_fraction}};
  }
  if (c.collective) {
    out[kCollective] = {{"lower_deg", c.collective->lower_deg},
                        {"upper_deg", c.collective->upper_deg}};
  }
  if (c.steady_hub_loads)
    out[kSteadyHubLoads] = {{"max_change", c.steady_hub_loads->max_change}};
  return out;
}

// The GA's settings of `r`, whose keys must be among `known` (a key of "ga" absent: its default).
optim::GaSettings readGa(const JsonReader& r, int& threads,
                         std::initializer_list<const char*> known = keys::kGa) {
  r.refuseUnknownKeys(known);
  optim::GaSettings g;
  g.population = r.integer("population", 2, 100000, g.population);
  g.generations = r.integer("generations", 0, 100000, g.generations);
  g.crossover_rate = r.number("crossover_rate", Bound::Positive, g.crossover_rate);
  g.mutation_rate = r.number("mutation_rate", Bound::Positive, g.mutation_rate);
  if (r.has("operators")) {
    g.operators = {false, false, false};
    const json& ops = r.array("operators");
    for (const auto& op : ops) {
      const std::string name = op.is_string() ? op.get<std::string>() : "";
      if (name == kOperators[0])
        g.operators.averaging_crossover = true;
      else if (name == kOperators[1])
        g.operators.heuristic_crossover = true;
      else if (name == kOperators[2])
        g.operators.heuristic_mutation = true;
      else
        r.fail("operators", "unknown operator " + op.dump() +
                                " (expected \"averaging\", \"heuristic\" or \"mutation\")");
    }
  }
  g.tournament_size = r.integer("tournament", 1, 100000, g.tournament_size);
  g.elitism = r.integer("elitism", 0, 100000, g.elitism);
  g.stall_generations = r.integer("stall_generations", 0, 100000, g.stall_generations);
  g.seed = static_cast<std::uint64_t>(r.integer("seed", 0, INT_MAX, 0));
  threads = r.integer("threads", 1, 256, threads);
  return g;
}

// "optimizer": the kind, then the settings of that kind (a pagmo optimizer's budget defaults to
// the paper's GA's: population 20 and 90 generations of 20 make 1820 evaluations).
void readOptimizer(const JsonReader& r, StudySpec& s) {
  s.optimizer = static_cast<optim::OptimizerKind>(r.choice("kind", kOptimizers));
  switch (s.optimizer) {
    case optim::OptimizerKind::PaperGa:
      s.ga = readGa(r, s.threads, keys::kOptimizerPaperGa);
      return;
    case optim::OptimizerKind::Cmaes:
      s.ga = readGa(r, s.threads, keys::kOptimizerCmaes);
      s.pagmo.sigma0 = r.numberIn("sigma0", 0.0, 1.0, true, s.pagmo.sigma0);
      if (!(s.pagmo.sigma0 > 0.0))
        r.fail("sigma0", "must be positive");
      break;
    case optim::OptimizerKind::De:
      s.ga = readGa(r, s.threads, keys::kOptimizerDe);
      s.pagmo.de_variant = r.integer("variant", 1, 18, s.pagmo.de_variant);
      break;
    case optim::OptimizerKind::Nsga2: {
      s.ga = readGa(r, s.threads, keys::kOptimizerNsga2);
      optim::Nsga2Settings& n = s.pagmo.nsga2;
      n.cr = r.numberIn("cr", 0.0, 1.0, false, n.cr);
      n.eta_c = r.numberIn("eta_c", 1.0, 100.0, true, n.eta_c);
      n.m = r.numberIn("m", 0.0, 1.0, true, n.m);
      n.eta_m = r.numberIn("eta_m", 1.0, 100.0, true, n.eta_m);
      break;  // no restart_tolerance key: it keeps its default, unused by NSGA-II
    }
  }
  s.ga.generations = r.integer("generations", 0, 100000, kPagmoGenerations);
  s.pagmo.restart_tolerance =
      r.number("restart_tolerance", Bound::NonNegative, s.pagmo.restart_tolerance);
  if (s.optimizer != optim::OptimizerKind::Nsga2)
    s.pagmo.restart_growth = r.integer("restart_growth", 1, 8, s.pagmo.restart_growth);
}

json numberArray(const auto& values) {
  json a = json::array();
  for (const double v : values)
    a.push_back(v);
  return a;
}

// "optimizer" of a pagmo optimizer's study.
json writeOptimizer(const StudySpec& s) {
  json optimizer = {{"kind", optim::kOptimizerNames[static_cast<std::size_t>(s.optimizer)]},
                    {"population", s.ga.population},
                    {"generations", s.ga.generations},
                    {"seed", s.ga.seed},
                    {"threads", s.threads}};
  if (s.optimizer == optim::OptimizerKind::Nsga2) {
    optimizer["cr"] = s.pagmo.nsga2.cr;
    optimizer["eta_c"] = s.pagmo.nsga2.eta_c;
    optimizer["m"] = s.pagmo.nsga2.m;
    optimizer["eta_m"] = s.pagmo.nsga2.eta_m;
    return optimizer;
  }
  optimizer["stall_generations"] = s.ga.stall_generations;
  optimizer["restart_tolerance"] = s.pagmo.restart_tolerance;
  optimizer["restart_growth"] = s.pagmo.restart_growth;
  if (s.optimizer == optim::OptimizerKind::Cmaes)
    optimizer["sigma0"] = s.pagmo.sigma0;
  else
    optimizer["variant"] = s.pagmo.de_variant;
  return optimizer;
}

}  // namespace

StudySpec parseStudy(std::string_view text, const std::string& source,
                     const RotorResolver& resolve) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source, "(file)", std::string("not valid JSON: ") + e.what());
  }
  if (!document.is_object())
    throw InputError(source, "(file)", "expected a JSON object");
  const JsonReader top(document, source, "");
  if (top.text("format") != kStudyFormat) {
    top.fail("format",
             "unknown format \"" + top.text("format") + "\" (expected \"" + kStudyFormat + "\")");
  }
  top.refuseUnknownKeys(keys::kStudy);
  StudySpec s;
  s.name = top.has("name") ? top.text("name") : "";
  s.rotor = readRotor(top, document, source, resolve);
  if (top.has("model"))
    readModel(top.object("model"), s.rotor.analysis);
  s.variables = paperBounds(s.baseline());
  if (top.has("variables"))
    readVariables(top, s);
  if (top.has("objective")) {
    const JsonReader objective = top.object("objective");
    s.objective = readObjective(objective);
    s.combine = static_cast<ConditionCombination>(
        objective.choice("over_conditions", {"weighted_sum", "worst"}, 0));
  }
  if (top.has("conditions"))
    s.conditions = readConditions(top);
  if (top.has("ga") && top.has("optimizer"))
    top.fail("optimizer", "give the optimizer's settings here or in \"ga\", not both");
  if (top.has("ga"))
    s.ga = readGa(top.object("ga"), s.threads);
  if (top.has("budget"))
    s.budget = readBudget(top.object("budget"));
  if (top.has("optimizer"))
    readOptimizer(top.object("optimizer"), s);
  if (top.has("constraints"))
    s.constraints = readConstraints(top.object("constraints"));
  validateStudy(s, source);
  return s;
}

StudySpec readStudyFile(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.parent_path();
  return parseStudy(readText(path), path.string(), [&folder](const std::string& rotor) {
    const std::filesystem::path p = folder / rotor;
    return RotorText{readText(p), p.string()};
  });
}

StudySpec presetStudy(
    int case_number, const std::function<std::optional<std::string_view>(std::string_view)>& find) {
  if (case_number < 1 || case_number > 3)
    throw InputError("--case", "", "must be 1, 2 or 3 (the paper's cases)");
  return presetStudy("case" + std::to_string(case_number), find);
}

StudySpec presetStudy(
    std::string_view preset,
    const std::function<std::optional<std::string_view>(std::string_view)>& find) {
  const std::string name = "studies/" + std::string(preset) + ".study.json";
  const auto text = find(name);
  if (!text)
    throw InputError("--preset", std::string(preset), "not among the shipped studies");
  return parseStudy(*text, name, [&find](const std::string& rotor) {
    // Shipped studies name shipped rotors as "../rotors/NAME" (relative to studies/).
    const std::string key = rotor.starts_with("../") ? rotor.substr(3) : rotor;
    const auto found = find(key);
    if (!found)
      throw InputError(rotor, "(file)", "not among the shipped resources");
    return RotorText{std::string(*found), key};
  });
}

std::string writeStudy(const StudySpec& s) {
  json variables = json::array();
  for (std::size_t k = 0; k < 4; ++k) {
    variables.push_back({{"name", model::kDesignVariableNames[k]},
                         {"active", s.variables[k].active},
                         {"lower", s.variables[k].lower},
                         {"upper", s.variables[k].upper}});
  }
  json objective = {{"kind", kObjectiveNames[static_cast<std::size_t>(s.objective.kind)]}};
  if (s.objective.kind == ObjectiveKind::Euclidean) {
    objective["weights"] = {s.objective.euclidean.force_weight,
                            s.objective.euclidean.moment_weight};
    objective["utopia"] = numberArray(s.objective.euclidean.utopia);
  } else if (s.objective.kind == ObjectiveKind::Weighted) {
    objective["weights"] = numberArray(s.objective.weights);
  } else if (s.objective.kind == ObjectiveKind::Pareto) {
    objective["objectives"] = json::array();
    for (const std::size_t name : s.objective.pareto)
      objective["objectives"].push_back(kParetoObjectiveNames.at(name));
  }
  json operators = json::array();
  if (s.ga.operators.averaging_crossover)
    operators.push_back(kOperators[0]);
  if (s.ga.operators.heuristic_crossover)
    operators.push_back(kOperators[1]);
  if (s.ga.operators.heuristic_mutation)
    operators.push_back(kOperators[2]);
  const json ga = {{"population", s.ga.population},
                   {"generations", s.ga.generations},
                   {"crossover_rate", s.ga.crossover_rate},
                   {"mutation_rate", s.ga.mutation_rate},
                   {"operators", operators},
                   {"tournament", s.ga.tournament_size},
                   {"elitism", s.ga.elitism},
                   {"stall_generations", s.ga.stall_generations},
                   {"seed", s.ga.seed},
                   {"threads", s.threads}};
  json document = {{"format", kStudyFormat},
                   {"name", s.name},
                   {"rotor", json::parse(model::writeRotor(s.rotor))},
                   {"variables", variables},
                   {"objective", objective}};
  if (s.optimizer == optim::OptimizerKind::PaperGa) {
    document["ga"] = ga;  // as studies were written before "optimizer" existed
  } else {
    document["optimizer"] = writeOptimizer(s);
  }
  document["budget"] = {{"response_iterations", s.budget.response_iterations},
                        {"wall_s", s.budget.wall_s}};
  if (s.constraints.any())  // a study without constraints is written as before they existed
    document["constraints"] = writeConstraints(s.constraints);
  if (!s.conditions.empty()) {  // likewise a study at the rotor's own condition
    document["objective"]["over_conditions"] =
        kConditionCombinationNames[static_cast<std::size_t>(s.combine)];
    document["conditions"] = json::array();
    for (const ConditionSpec& c : s.conditions) {
      document["conditions"].push_back({{"advance_ratio", c.advance_ratio},
                                        {"ct_over_sigma", c.ct_over_sigma},
                                        {"weight", c.weight}});
    }
  }
  return document.dump(2) + "\n";
}

}  // namespace rotorstudio::study

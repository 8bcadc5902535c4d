#include "results_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "evaluation_json.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/version.hpp"

namespace rotorstudio::cli {

namespace {

// docs/model.md section 10: the paper's reported numbers, as the paper states them.
struct PaperCase {
  const char* title;
  std::array<double, 4> design;
  const char* objective_reduction;
  std::array<const char*, 6> reductions;  // Fx Fy Fz Mx My Mz, percent
};
constexpr std::array<PaperCase, 3> kPaper = {{
    {"Case I: Euclidean norm, linear inflow",
     {0.0122, 0.0189, 0.00689, 1.09},
     "18",
     {"~20", "~20", "~20", "~20", "~20", "~60"}},
    {"Case II: min-max, linear inflow",
     {0.0120, 0.0206, 0.005965, 1.15},
     "15-30",
     {"15-30", "15-30", "15-30", "15-30", "15-30", "~50"}},
    {"Case III: min-max, free wake",
     {0.0124, 0.0306, 0.00633, 1.16},
     "8-15",
     {"8-15", "8-15", "8-15", "8-15", "8-15", "not given"}},
}};

// value with `decimals` digits after the point ('f'), or `decimals` significant digits ('g').
std::string number(double value, int decimals, char style = 'f') {
  std::ostringstream out;
  if (style == 'f')
    out << std::fixed;
  out.precision(decimals);
  out << value;
  return out.str();
}

double spreadOf(const std::array<double, 6>& reduction) {
  const auto [lo, hi] = std::minmax_element(reduction.begin(), reduction.end());
  return *hi - *lo;
}

double meanOf(const std::array<double, 6>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / 6.0;
}

// Objective reduction in percent: 100 (1 - J / J_baseline).
double objectiveReduction(const CaseRun& run) {
  return 100.0 * (1.0 - run.best_objective / run.baseline_objective);
}

// The share, in percent, of `best`'s objective reduction that `run` reached (100 when best made
// none).
double achieved(const CaseRun& run, const CaseRun& best) {
  const double possible = objectiveReduction(best);
  return possible > 0.0 ? 100.0 * objectiveReduction(run) / possible : 100.0;
}

bool byPaperGa(const CaseRun& run) {
  return run.optimizer == "paper_ga";
}

// The paper's GA's runs of the case, one per seed.
std::vector<const CaseRun*> runsOf(const Reproduction& r, int case_number) {
  std::vector<const CaseRun*> out;
  for (const CaseRun& run : r.runs) {
    if (run.case_number == case_number && byPaperGa(run))
      out.push_back(&run);
  }
  return out;
}

double meanSpread(const std::vector<const CaseRun*>& runs) {
  double sum = 0.0;
  for (const CaseRun* run : runs)
    sum += spreadOf(run->reduction);
  return runs.empty() ? 0.0 : sum / static_cast<double>(runs.size());
}

// What one list of verdicts is computed from: a run per case, the runs whose spread of
// reductions conclusion 1 averages, and the cross-evaluations of the case II and III designs.
struct Basis {
  const CaseRun *one, *two, *three;
  std::vector<const CaseRun*> ones, twos;
  const CrossEvaluation *two_free_wake, *three_linear;
  std::string which;  // "seed 2" or "the best of all runs"
};

Basis basisOf(const Reproduction& r, ConclusionBasis b) {
  Basis out{};
  if (b == ConclusionBasis::PaperGa) {
    out.one = &r.primary(1);
    out.two = &r.primary(2);
    out.three = &r.primary(3);
    out.ones = runsOf(r, 1);
    out.twos = runsOf(r, 2);
  } else {
    out.one = &r.best(1);
    out.two = &r.best(2);
    out.three = &r.best(3);
    out.ones = {out.one};
    out.twos = {out.two};
  }
  out.two_free_wake = &r.crossOf(*out.two, "free_wake");
  out.three_linear = &r.crossOf(*out.three, "linear");
  return out;
}

std::string reductionsText(const std::array<double, 6>& reduction) {
  std::ostringstream s;
  for (std::size_t i = 0; i < 6; ++i)
    s << (i ? ", " : "") << loads::kLoadNames[i] << ' ' << number(reduction[i], 1);
  s << " %";
  return s.str();
}

std::string designText(const model::DesignVector& x) {
  std::ostringstream s;
  s << '[' << number(x.EIy, 5, 'g') << ", " << number(x.EIz, 5, 'g') << ", " << number(x.GJ, 5, 'g')
    << ", " << number(x.mass, 4, 'g') << ']';
  return s.str();
}

Conclusion minMaxIsEven(const Basis& b) {
  const CaseRun &one = *b.one, &two = *b.two;
  const bool all_down =
      std::all_of(two.reduction.begin(), two.reduction.end(), [](double v) { return v > 0.0; });
  const double s1 = meanSpread(b.ones), s2 = meanSpread(b.twos);
  Conclusion c;
  c.claim =
      "1. The min-max formulation reduces all six hub loads, and more evenly than the Euclidean "
      "norm.";
  c.holds = all_down && s2 < s1;
  c.evidence =
      "Case II (min-max, " + two.name() + ") reductions: " + reductionsText(two.reduction) +
      (all_down ? " (all six down)" : " (not all down)") + "; case I (Euclidean, " + one.name() +
      "): " + reductionsText(one.reduction) + ". Spread (largest minus smallest reduction)" +
      (b.ones.size() > 1 ? ", mean over seeds" : "") + ": case I " + number(s1, 1) +
      " points, case II " + number(s2, 1) + " points.";
  return c;
}

Conclusion freeWakeChangesTheDesign(const Basis& basis) {
  const CaseRun &two = *basis.two, &three = *basis.three;
  const auto x2 = two.best_design.asArray(), x3 = three.best_design.asArray(),
             b = two.baseline_design.asArray();
  double largest = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    largest = std::max(largest, std::abs(x3[i] / x2[i] - 1.0));
  const bool lag_as_paper = x3[1] > b[1] && x2[1] < b[1];
  Conclusion c;
  c.claim =
      "2a. With the free wake the optimal design is quite different from the linear-inflow one; "
      "notably the lag stiffness rises (case III) where it falls with linear inflow (case II).";
  c.holds = largest > 0.10 && lag_as_paper;
  c.evidence = "Case II optimum " + designText(two.best_design) + ", case III optimum " +
               designText(three.best_design) + ": the largest difference is " +
               number(100.0 * largest, 0) + " %. Lag stiffness EIz over the baseline: case II " +
               number(x2[1] / b[1], 3) + ", case III " + number(x3[1] / b[1], 3) +
               (lag_as_paper ? " (as the paper)" : " (not the paper's pattern)") + ".";
  return c;
}

Conclusion freeWakeReducesLess(const Basis& b) {
  const CaseRun &two = *b.two, &three = *b.three;
  Conclusion c;
  c.claim =
      "2b. The vibration reduction of the min-max optimization (15-30 % with linear inflow) is "
      "smaller with the free wake (8-15 %).";
  const double d2 = objectiveReduction(two), d3 = objectiveReduction(three);
  c.holds = d3 < d2;
  c.evidence = "Min-max objective reduction (the largest load ratio's): case II " + number(d2, 1) +
               " %, case III " + number(d3, 1) +
               " %. Case III reductions: " + reductionsText(three.reduction) + ".";
  return c;
}

// A claim about a cross-evaluation that did not trim is not shown: says so in c.
bool untrimmed(const CrossEvaluation& x, Conclusion& c) {
  if (x.converged)
    return false;
  c.evidence = "The cross-evaluation did not trim: " + x.failure;
  return true;
}

Conclusion caseTwoOptimumWithTheWake(const Basis& b) {
  const CrossEvaluation& x = *b.two_free_wake;
  Conclusion c;
  c.claim =
      "2c. The case-II optimum evaluated with the free wake raises Fz and Mz above the "
      "baseline (Fig. 3): the linear-inflow optimum does not carry over.";
  if (untrimmed(x, c))
    return c;
  c.holds = x.reduction[loads::kFz] < 0.0 && x.reduction[loads::kMz] < 0.0;
  c.evidence = "Against the free-wake baseline: " + reductionsText(x.reduction) +
               " (negative: above the baseline); min-max " + number(x.minmax, 3) + ".";
  return c;
}

Conclusion linearOverPredicts(const Basis& b) {
  const CrossEvaluation& x = *b.three_linear;
  const CaseRun& three = *b.three;
  Conclusion c;
  c.claim =
      "2d. The case-III optimum shows larger reductions with linear inflow than with the "
      "free wake (Fig. 5): low-fidelity inflow over-predicts the achievable reduction.";
  if (untrimmed(x, c))
    return c;
  const double linear = meanOf(x.reduction), wake = meanOf(three.reduction);
  c.holds = linear > wake;
  c.evidence = "Mean of the six reductions: " + number(linear, 1) + " % with linear inflow (" +
               reductionsText(x.reduction) + ") against " + number(wake, 1) +
               " % with the free wake.";
  return c;
}

// Judged on the paper's GA's run of case III whatever the basis: the claim is about the GA.
Conclusion gaIsEfficient(const Reproduction& r) {
  const CaseRun& three = r.primary(3);
  const CaseRun& best = r.best(3);
  Conclusion c;
  c.claim = "3. The real-coded GA is efficient for aeroelastic optimization with the free wake.";
  c.holds = three.best_objective < three.baseline_objective;
  const std::string against =
      &best == &three ? std::string(" No other run of case III found a better design.")
                      : " The best case-III design found (" + best.name() + ") reaches " +
                            number(best.best_objective, 4) + ": the GA reached " +
                            number(achieved(three, best), 0) + " % of that reduction.";
  c.evidence = "Case III (study seed) improved the min-max objective to " +
               number(three.best_objective, 4) + " in " + std::to_string(three.generations) +
               " generations, " + std::to_string(three.evaluations) + " candidates of which " +
               std::to_string(three.computed) + " were computed (the rest from the cache) and " +
               std::to_string(three.failed) + " did not converge; " + number(three.wall_s, 0) +
               " s of wall time when it was computed, beside the other runs" +
               ". Whether that is efficient is a judgement, not a measurement: the verdict only "
               "says that the run improved on the baseline." +
               against;
  return c;
}

void runsTable(std::ostream& md, const Reproduction& r) {
  md << "| case | optimizer | seed | objective | inflow | population | generations | candidates "
        "| computed | failed | baseline J | best J | best design [EIy, EIz, GJ, m] | wall (s) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseRun& run : r.runs) {
    md << "| " << run.case_number << " | " << run.optimizer << " | " << run.seed << " | "
       << run.objective << " | " << run.inflow << " | " << run.population << " | "
       << run.generations << " | " << run.evaluations << " | " << run.computed << " | "
       << run.failed << " | " << number(run.baseline_objective, 5) << " | "
       << number(run.best_objective, 5) << " | " << designText(run.best_design) << " | "
       << number(run.wall_s, 0) << " |\n";
  }
}

void paperTable(std::ostream& md, const Reproduction& r, int case_number) {
  const PaperCase& paper = kPaper[static_cast<std::size_t>(case_number - 1)];
  const auto runs = runsOf(r, case_number);
  const CaseRun& primary = r.primary(case_number);
  md << "\n### " << paper.title << "\n\n| | paper | ours (seed " << primary.seed << ")";
  if (runs.size() > 1)
    md << " | ours, " << runs.size() << " seeds: mean [min, max]";
  md << " |\n|---|---|---|" << (runs.size() > 1 ? "---|" : "") << '\n';
  const auto spread = [&](auto value) {
    double lo = 1e300, hi = -1e300, sum = 0.0;
    for (const CaseRun* run : runs) {
      const double v = value(*run);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
    return number(sum / static_cast<double>(runs.size()), 4, 'g') + " [" + number(lo, 4, 'g') +
           ", " + number(hi, 4, 'g') + "]";
  };
  for (std::size_t i = 0; i < 4; ++i) {
    md << "| " << model::kDesignVariableNames[i] << " | " << number(paper.design[i], 5, 'g')
       << " | " << number(primary.best_design.asArray()[i], 5, 'g');
    if (runs.size() > 1)
      md << " | " << spread([i](const CaseRun& run) { return run.best_design.asArray()[i]; });
    md << " |\n";
  }
  md << "| objective reduction (%) | " << paper.objective_reduction << " | "
     << number(objectiveReduction(primary), 1);
  if (runs.size() > 1)
    md << " | " << spread([](const CaseRun& run) { return objectiveReduction(run); });
  md << " |\n";
  for (std::size_t i = 0; i < 6; ++i) {
    md << "| " << loads::kLoadNames[i] << " reduction (%) | " << paper.reductions[i] << " | "
       << number(primary.reduction[i], 1);
    if (runs.size() > 1)
      md << " | " << spread([i](const CaseRun& run) { return run.reduction[i]; });
    md << " |\n";
  }
}

void crossTable(std::ostream& md, const Reproduction& r) {
  md << "| evaluation | design | trimmed | min-max | reductions against the baseline with the "
        "same inflow |\n|---|---|---|---|---|\n";
  for (const CrossEvaluation& c : r.cross) {
    md << "| " << c.label << " | " << designText(c.design) << " | "
       << (c.converged ? "yes" : "no: " + c.failure) << " | "
       << (c.converged ? number(c.minmax, 3) : "-") << " | "
       << (c.converged ? reductionsText(c.reduction) : "-") << " |\n";
  }
}

void verdictList(std::ostream& md, const std::vector<Conclusion>& verdicts) {
  for (const Conclusion& c : verdicts) {
    md << "- **" << c.claim << "** " << (c.holds ? "Holds." : "Does not hold.") << ' ' << c.evidence
       << '\n';
  }
}

// Per case: the best run and, for each run, its objective reduction as a share of the best's.
void achievedTable(std::ostream& md, const Reproduction& r) {
  md << "| case | best J found (run) | run | best J | objective reduction (%) | share of the best "
        "reduction (%) |\n|---|---|---|---|---|---|\n";
  for (int c = 1; c <= 3; ++c) {
    const CaseRun& best = r.best(c);
    for (const CaseRun& run : r.runs) {
      if (run.case_number != c)
        continue;
      md << "| " << c << " | " << number(best.best_objective, 5) << " (" << best.name() << ") | "
         << run.name() << " | " << number(run.best_objective, 5) << " | "
         << number(objectiveReduction(run), 1) << " | " << number(achieved(run, best), 0) << " |\n";
    }
  }
  md << "\nThe reference optimizer ("
     << optim::kOptimizerNames[static_cast<std::size_t>(kReferenceOptimizer)]
     << ", docs/optimizers.md) runs each case once with the study's seed and the same budget of "
        "evaluations as the paper's GA.\n";
}

// What makes our numbers differ from the paper's: the model, not the optimizer.
// What makes our numbers differ from the paper's, each figure this reproduction's own (its
// baseline's free wake, its models' modes, its runs' population and generations), so that the
// text cannot go stale.
std::string modellingDifferences(const Reproduction& r) {
  const CaseRun& ga = r.primary(3);
  std::ostringstream text;
  text << "## Modelling differences that explain the gaps\n\n"
       << "- **Blade data.** The paper gives the design variables but not the full BO-105-like "
          "blade\n  (section properties along the span, precone, twist, airfoil, fuselage drag). "
          "Ours are assumed\n  values (resources/rotors/bo105-like.rotor.json, \"assumed\" "
          "block); the baseline's 4/rev loads\n  and their sensitivities to the four design "
          "variables are therefore not the paper's.\n"
       << "- **Free wake.** Ours (docs/free_wake.md): every blade's trailed near wake over its\n"
          "  first 30 deg on its own lifting line, the blade's own included and solved "
          "implicitly\n  with the blade elements (no Prandtl factor), then a free tip vortex per "
          "blade, a\n  prescribed, lumped inboard sheet and a far wake of vortex cylinders. At "
          "this\n  reproduction's baseline (mu = 0.3) its induced power factor is "
       << number(r.free_wake_ipf, 2)
       << " (Munk's minimum is 1) and its time-mean inflow between the\n  blades "
       << number(r.free_wake_inflow_ratio, 2)
       << " of Glauert's. Its hover figures against momentum theory are docs/validation.md\n"
          "  item 12's. Free-wake conclusions rest on this model and on the engine version the "
          "report\n  names.\n"
       << "- **Structure and aerodynamics.** Modal reduction (" << r.modes
       << " modes), finite elements in time, quasi-\n  steady or Leishman-Beddoes aerodynamics "
          "as docs/evaluation.md describes; how the 4/rev\n  loads move with the time elements, "
          "the aerodynamic stations and the modes kept is\n  docs/validation.md's. With unsteady "
          "aerodynamics the indicial model's dynamic terms hand\n  over to its static "
          "(Kirchhoff) coefficients between 30 and 50 deg of airfoil angle\n  "
          "(docs/aerodynamics.md); the 4/rev yawing moment depends on that choice (the root of "
          "the\n  retreating blade, near reverse flow, carries much of it).\n"
       << "- **Optimizer.** The paper's operators and settings (here population " << ga.population
       << ", " << ga.generations
       << " generations), but the\n  paper does not give its seeds, selection details or how "
          "many runs it made (\"the GA needed more\n  runs\" for case III); we report every "
          "seed run, and a reference optimizer's run per case\n  that shows how far from the "
          "best design found each seed of the GA stopped.\n";
  return text.str();
}

}  // namespace

std::vector<Conclusion> testConclusions(const Reproduction& r, ConclusionBasis basis) {
  const Basis b = basisOf(r, basis);
  return {minMaxIsEven(b),        freeWakeChangesTheDesign(b),
          freeWakeReducesLess(b), caseTwoOptimumWithTheWake(b),
          linearOverPredicts(b),  gaIsEfficient(r)};
}

nlohmann::json resultsJson(const Reproduction& r) {
  using nlohmann::json;
  const auto design = [](const model::DesignVector& x) { return json{x.EIy, x.EIz, x.GJ, x.mass}; };
  json runs = json::array(), cross = json::array();
  for (const CaseRun& run : r.runs) {
    runs.push_back({{"case", run.case_number},
                    {"seed", run.seed},
                    {"optimizer", run.optimizer},
                    {"primary", run.primary},
                    {"run_id", run.run_id},
                    {"status", run.status},
                    {"objective", run.objective},
                    {"inflow", run.inflow},
                    {"generations", run.generations},
                    {"evaluations", run.evaluations},
                    {"computed", run.computed},
                    {"failed", run.failed},
                    {"baseline_objective", run.baseline_objective},
                    {"best_objective", run.best_objective},
                    {"best_design", design(run.best_design)},
                    {"baseline_normalized", loadsJson(run.baseline_normalized)},
                    {"best_normalized", loadsJson(run.best_normalized)},
                    {"reduction_percent", loadsJson(run.reduction)},
                    {"wall_s", run.wall_s}});
  }
  for (const CrossEvaluation& c : r.cross) {
    cross.push_back({{"label", c.label},
                     {"from_case", c.from_case},
                     {"from_run", c.from_run},
                     {"inflow", c.inflow},
                     {"design", design(c.design)},
                     {"converged", c.converged},
                     {"failure", c.failure},
                     {"normalized", loadsJson(c.normalized)},
                     {"baseline_normalized", loadsJson(c.baseline_normalized)},
                     {"reduction_percent", loadsJson(c.reduction)},
                     {"minmax", c.minmax}});
  }
  const auto verdicts = [&r](ConclusionBasis basis) {
    json out = json::array();
    for (const Conclusion& c : testConclusions(r, basis))
      out.push_back({{"claim", c.claim}, {"holds", c.holds}, {"evidence", c.evidence}});
    return out;
  };
  const json doc = {{"engine", kVersion},
                    {"quick", r.quick},
                    {"wall_s", r.wall_s},
                    {"free_wake_baseline",
                     {{"induced_power_factor", r.free_wake_ipf},
                      {"inflow_over_glauert", r.free_wake_inflow_ratio}}},
                    {"runs", runs},
                    {"cross", cross},
                    {"conclusions", verdicts(ConclusionBasis::PaperGa)},
                    {"conclusions_best", verdicts(ConclusionBasis::BestFound)}};
  return doc;
}

void writeResultsJson(const Reproduction& r, const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "results.json";
  std::ofstream out(file);
  out << resultsJson(r).dump(2) << '\n';
  if (!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}

void writeResultsMarkdown(const Reproduction& r, const std::vector<Figure>& figures,
                          const ReportContext& context, const std::filesystem::path& dir) {
  std::ostringstream md;
  md << "# Reproduction of Murugan & Ganguli: results\n\n"
     << "Generated by `" << context.command << "` on " << context.date << " (engine " << kVersion
     << ")"
     << (r.quick ? ", **quick mode** (population " + std::to_string(kQuickPopulation) + ", " +
                       std::to_string(kQuickGenerations) +
                       " generations, one seed: a smoke test, not the reproduction)"
                 : std::string())
     << ". Wall time " << number(r.wall_s, 0)
     << " s (runs already in the session are replayed from it, not recomputed; the wall time "
        "of each run when it was computed is in the table: its span, the reproduction's runs "
        "going on at once). Session: `"
     << r.db.filename().string() << "`.\n\n";
  const std::size_t seeds = runsOf(r, 1).size();
  if (!r.quick && seeds < 3) {
    md << "**" << seeds << " seed" << (seeds == 1 ? "" : "s")
       << " per case only:** the spread over seeds is not shown, and no conclusion below is "
          "checked against another seed. `rotorstudio-cli reproduce` (three seeds) adds it.\n\n";
  }
  md << "## Runs\n\n";
  runsTable(md, r);
  md << "\nJ is the study's objective (Euclidean norm for case I, min-max load ratio for cases II "
        "and III, where the baseline is 1). A failed candidate (its trim, response or wake did not "
        "converge) gets an infinite objective; `failed` counts the candidates sent, a design the "
        "GA proposed again counted again.\n";
  md << "\n## The paper's numbers beside ours\n\nThe paper's values are those of docs/model.md "
        "section 10 (read from its text and figures: approximate where marked ~ or given as "
        "ranges).\n";
  for (int c = 1; c <= 3; ++c)
    paperTable(md, r, c);
  md << "\n## Cross-evaluations\n\n";
  crossTable(md, r);
  md << "\n## How much of the achievable reduction the paper's GA reached\n\n";
  achievedTable(md, r);
  md << "\n## The paper's conclusions, tested\n\nEach verdict is computed from the numbers "
        "above; none is tuned into agreement. First on the paper's GA with each study's own seed "
        "(the paper's method), then on the best design any run found per case.\n\n"
        "### On the paper's GA (study seeds)\n\n";
  verdictList(md, testConclusions(r, ConclusionBasis::PaperGa));
  md << "\n### On the best design found\n\n";
  verdictList(md, testConclusions(r, ConclusionBasis::BestFound));
  md << '\n' << modellingDifferences(r);
  md << "\n## Figures\n\n";
  for (const Figure& f : figures) {
    md << f.caption << " Data: [" << f.stem << ".csv](" << f.stem << ".csv).\n\n";
    if (context.png)
      md << "![" << f.stem << "](" << f.stem << ".png)\n\n";
  }
  if (!context.png)
    md << "(This build has no Qt: the figures were not rendered, only their data written.)\n";
  const std::filesystem::path file = dir / "results.md";
  std::ofstream out(file);
  out << md.str();
  if (!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace rotorstudio::cli

#include "front_output.hpp"

#include <string>

#include "rotorstudio/study/pareto_objectives.hpp"

namespace rotorstudio::cli {

nlohmann::json frontObjectiveNames(const study::ObjectiveSpec& objective) {
  nlohmann::json names = nlohmann::json::array();
  for (const std::size_t name : objective.pareto)
    names.push_back(study::kParetoObjectiveNames.at(name));
  return names;
}

nlohmann::json frontJson(const std::vector<study::FrontPoint>& front) {
  nlohmann::json points = nlohmann::json::array();
  for (const study::FrontPoint& p : front) {
    const model::DesignVector& x = p.design;
    points.push_back({{"design", {x.EIy, x.EIz, x.GJ, x.mass}}, {"objectives", p.objectives}});
  }
  return points;
}

void printFront(std::FILE* out, const study::ObjectiveSpec& objective,
                const std::vector<study::FrontPoint>& front) {
  std::fprintf(out,
               "front of %zu designs (objectives over the baseline's; EIy, EIz, GJ in "
               "m0 Omega^2 R^4, mass in m0):\n",
               front.size());
  for (const std::size_t name : objective.pareto)
    std::fprintf(out, " %22s", study::paretoObjectiveLabel(name).c_str());
  std::fprintf(out, " %11s %11s %11s %9s\n", "EIy", "EIz", "GJ", "mass");
  for (const study::FrontPoint& p : front) {
    for (const double f : p.objectives)
      std::fprintf(out, " %22.5f", f);
    const model::DesignVector& x = p.design;
    std::fprintf(out, " %11.5g %11.5g %11.5g %9.4g\n", x.EIy, x.EIz, x.GJ, x.mass);
  }
}

}  // namespace rotorstudio::cli

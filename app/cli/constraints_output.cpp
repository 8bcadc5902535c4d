#include "constraints_output.hpp"

#include <algorithm>
#include <string>

namespace rotorstudio::cli {

namespace {

nlohmann::json bound(const std::optional<double>& b) {
  return b ? nlohmann::json(*b) : nlohmann::json(nullptr);
}

std::string boundsText(const study::ConstraintValue& v) {
  char text[96];
  if (v.lower && v.upper)
    std::snprintf(text, sizeof text, "in [%.4g, %.4g]", *v.lower, *v.upper);
  else if (v.lower)
    std::snprintf(text, sizeof text, ">= %.4g", *v.lower);
  else
    std::snprintf(text, sizeof text, "<= %.4g", v.upper.value_or(0.0));
  return text;
}

}  // namespace

nlohmann::json constraintsJson(const std::vector<study::ConstraintValue>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const study::ConstraintValue& v : values) {
    out.push_back({{"name", v.name},
                   {"unit", v.unit},
                   {"value", v.value},
                   {"lower", bound(v.lower)},
                   {"upper", bound(v.upper)},
                   {"margin", v.margin},
                   {"violation", v.violation},
                   {"detail", v.detail}});
  }
  return out;
}

void printConstraints(std::FILE* out, const std::vector<study::ConstraintValue>& values) {
  if (values.empty())
    return;
  const bool feasible =
      std::all_of(values.begin(), values.end(),
                  [](const study::ConstraintValue& v) { return v.violation == 0.0; });
  std::fprintf(out, "constraints: %s\n", feasible ? "feasible" : "infeasible");
  for (const study::ConstraintValue& v : values) {
    std::fprintf(out, "  %-20s %.4g %s (%s, margin %+.4g)%s  %s\n", v.name.c_str(), v.value,
                 v.unit.c_str(), boundsText(v).c_str(), v.margin,
                 v.violation > 0.0 ? " VIOLATED" : "", v.detail.c_str());
  }
}

}  // namespace rotorstudio::cli

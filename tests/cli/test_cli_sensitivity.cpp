// rotorstudio-cli sensitivity: the derivatives of the 4/rev loads and the objectives
// by design variable, named, as text and JSON; a bad step or design refused with exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "run_cli.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;

namespace {

TEST(CliSensitivity, EachLoadAndObjectiveByDesignVariable) {
  const auto r = runCli("sensitivity --aerodynamics quasi_steady --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["relative_step"].get<double>(), std::cbrt(1e-8));
  ASSERT_EQ(j["variables"].size(), 4u);
  const char* const names[] = {"EIy", "EIz", "GJ", "mass"};
  for (std::size_t i = 0; i < 4; ++i) {
    const json& v = j["variables"][i];
    EXPECT_EQ(v["name"], names[i]);
    EXPECT_NEAR(v["step"].get<double>(),
                j["relative_step"].get<double>() * v["value"].get<double>(), 1e-15);
    for (const char* load : {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "euclidean", "minmax"}) {
      ASSERT_TRUE(v.contains(load)) << names[i] << " " << load;
      EXPECT_TRUE(v[load]["derivative"].is_number());
      EXPECT_TRUE(v[load]["derivative_half_step"].is_number());
      EXPECT_TRUE(v[load]["elasticity"].is_number());
    }
  }
  // The mass raises the 4/rev vertical force (every blade's inertia load grows with it).
  EXPECT_GT(j["variables"][3]["Fz"]["elasticity"].get<double>(), 0.0);
  const auto text = runCli("sensitivity --aerodynamics quasi_steady");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* name : names)
    EXPECT_NE(text.out.find(std::string("\n") + name + " "), std::string::npos) << text.out;
}

TEST(CliSensitivity, ABadStepOrDesignIsRefused) {
  const auto step = runCli("sensitivity --step 0.6");
  EXPECT_EQ(step.exit_code, 2);
  EXPECT_NE(step.err.find("--step"), std::string::npos) << step.err;
  const auto design = runCli("sensitivity --design 0,0.0268,0.00615,1");
  EXPECT_EQ(design.exit_code, 2) << design.err;
}

}  // namespace

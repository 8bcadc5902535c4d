// Rotor files: the shipped preset, the round trip, and every kind of bad input named by the
// issue (missing key, wrong type, non-positive stiffness or mass, stations not increasing from 0
// to 1, NaN or non-finite, unknown enum value), each reported with the file and the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;
using nlohmann::json;

namespace {

json baselineJson() {
  std::ifstream in(test::sourcePath("resources/rotors/bo105-like.rotor.json"));
  return json::parse(in);
}

// Parses the baseline JSON after `edit` and returns the InputError it must raise.
InputError errorAfter(const std::function<void(json&)>& edit) {
  json j = baselineJson();
  edit(j);
  try {
    model::parseRotor(j.dump(), "broken.rotor.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << j.dump().substr(0, 80);
  return InputError("", "", "");
}

}  // namespace

TEST(RotorFile, BaselinePresetHasThePaperValues) {
  const auto r = test::baselineRotor();
  EXPECT_EQ(r.blades, 4);
  EXPECT_DOUBLE_EQ(r.radius_m, 4.94);
  EXPECT_DOUBLE_EQ(r.omega_rad_s, 40.1);
  EXPECT_DOUBLE_EQ(r.lock_number, 5.2);
  EXPECT_DOUBLE_EQ(r.solidity, 0.07);
  EXPECT_DOUBLE_EQ(r.flight.advance_ratio, 0.3);
  EXPECT_DOUBLE_EQ(r.flight.ct_over_sigma, 0.07);
  EXPECT_NEAR(r.precone, 2.5 * std::numbers::pi / 180.0, 1e-15);
  const auto x = model::baselineDesign(r);
  EXPECT_DOUBLE_EQ(x.EIy, 0.0108);
  EXPECT_DOUBLE_EQ(x.EIz, 0.0268);
  EXPECT_DOUBLE_EQ(x.GJ, 0.00615);
  EXPECT_DOUBLE_EQ(x.mass, 1.0);
  // Every value the paper does not give is marked as assumed in the file.
  const json j = baselineJson();
  for (const char* key : {"precone_deg", "pretwist_deg", "root_cutout", "root", "sections",
                          "airfoil.lift_slope", "flight.tail_rotor_arm"}) {
    EXPECT_TRUE(j["assumed"]["keys"].contains(key)) << key;
  }
}

TEST(RotorFile, WriteThenParseRoundTrips) {
  auto r = test::baselineRotor();
  r.root.type = model::RootType::FlapLagHinge;
  r.root.offset = 0.05;
  r.root.flap_spring = 0.2;
  r.analysis.inflow = model::InflowKind::FreeWake;
  r.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  r.flight.trim = model::TrimKind::WindTunnel;
  r.sections.insert(r.sections.begin() + 1,
                    model::SectionProperties::lerp(r.sections[0], r.sections[1], 0.4));
  r.sections[1].cg_offset = 0.013;
  r.analysis.free_wake.aero_stations = 21;
  r.analysis.free_wake.aero_root_stations = 0;
  const auto back = model::parseRotor(model::writeRotor(r), "roundtrip");
  EXPECT_EQ(model::writeRotor(back),
            model::writeRotor(model::parseRotor(model::writeRotor(back), "again")));
  EXPECT_EQ(back.root.type, model::RootType::FlapLagHinge);
  EXPECT_EQ(back.analysis.inflow, model::InflowKind::FreeWake);
  EXPECT_EQ(back.analysis.free_wake.aero_stations, 21);
  EXPECT_EQ(back.analysis.free_wake.aero_root_stations, 0);
  EXPECT_EQ(back.flight.trim, model::TrimKind::WindTunnel);
  ASSERT_EQ(back.sections.size(), 3u);
  EXPECT_DOUBLE_EQ(back.sections[1].cg_offset, 0.013);
  EXPECT_NEAR(back.precone, r.precone, 1e-16);
  EXPECT_NEAR(back.airfoil.alpha1, r.airfoil.alpha1, 1e-16);
}

// Fixed controls (trim "none"): flight.controls round-trip in degrees, are required with that
// trim and range-checked with the key named.
TEST(RotorFile, FixedControlsRoundTripAndAreRequiredWithoutTrim) {
  auto r = test::baselineRotor();
  r.flight.trim = model::TrimKind::None;
  r.flight.controls = {0.21, -0.01, 0.03};
  const auto back = model::parseRotor(model::writeRotor(r), "roundtrip");
  EXPECT_EQ(back.flight.trim, model::TrimKind::None);
  EXPECT_NEAR(back.flight.controls.theta0, 0.21, 1e-15);
  EXPECT_NEAR(back.flight.controls.theta1c, -0.01, 1e-15);
  EXPECT_NEAR(back.flight.controls.theta1s, 0.03, 1e-15);
  const auto missing = errorAfter([](json& j) {
    j["flight"]["trim"] = "none";
    j["flight"].erase("controls");
  });
  EXPECT_EQ(missing.key(), "flight.controls");
  EXPECT_EQ(errorAfter([](json& j) {
              j["flight"]["controls"] = {{"theta0_deg", 90.0}};
            }).key(),
            "flight.controls.theta0_deg");
  EXPECT_EQ(errorAfter([](json& j) {
              j["flight"]["controls"] = {{"theta_0_deg", 9.0}};
            }).key(),
            "flight.controls.theta_0_deg");
}

TEST(RotorFile, MissingKeyIsNamed) {
  const auto e = errorAfter([](json& j) { j.erase("lock_number"); });
  EXPECT_EQ(e.source(), "broken.rotor.json");
  EXPECT_EQ(e.key(), "lock_number");
  EXPECT_EQ(e.problem(), "missing key");
  EXPECT_EQ(errorAfter([](json& j) { j["sections"][1].erase("GJ"); }).key(), "sections[1].GJ");
  EXPECT_EQ(errorAfter([](json& j) { j["flight"].erase("trim"); }).key(), "flight.trim");
}

TEST(RotorFile, WrongTypeIsNamed) {
  const auto e = errorAfter([](json& j) { j["radius_m"] = "4.94"; });
  EXPECT_EQ(e.key(), "radius_m");
  EXPECT_NE(e.problem().find("expected a number"), std::string::npos);
  EXPECT_EQ(errorAfter([](json& j) { j["blades"] = 4.5; }).key(), "blades");
  EXPECT_EQ(errorAfter([](json& j) { j["sections"] = json::object(); }).key(), "sections");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["tip_loss"] = 1; }).key(), "analysis.tip_loss");
  EXPECT_EQ(errorAfter([](json& j) { j["root"] = 3; }).key(), "root");
}

TEST(RotorFile, NonPositiveStiffnessOrMassIsRefused) {
  for (const char* key : {"EIy", "EIz", "GJ", "EA", "mass"}) {
    const auto e = errorAfter([key](json& j) { j["sections"][0][key] = 0.0; });
    EXPECT_EQ(e.key(), std::string("sections[0].") + key);
    EXPECT_NE(e.problem().find("must be positive"), std::string::npos);
    EXPECT_EQ(errorAfter([key](json& j) { j["sections"][1][key] = -1.0; }).key(),
              std::string("sections[1].") + key);
  }
  EXPECT_EQ(errorAfter([](json& j) { j["reference_mass_kg_per_m"] = 0; }).key(),
            "reference_mass_kg_per_m");
}

TEST(RotorFile, StationsMustIncreaseFromZeroToOne) {
  EXPECT_EQ(errorAfter([](json& j) { j["sections"][0]["x"] = 0.1; }).key(), "sections[0].x");
  EXPECT_EQ(errorAfter([](json& j) { j["sections"][1]["x"] = 0.9; }).key(), "sections[1].x");
  const auto e = errorAfter([](json& j) {
    j["sections"].insert(j["sections"].begin() + 1, j["sections"][0]);  // x = 0 twice
  });
  EXPECT_EQ(e.key(), "sections[1].x");
  EXPECT_NE(e.problem().find("increase"), std::string::npos);
  EXPECT_EQ(errorAfter([](json& j) { j["sections"].erase(1); }).key(), "sections");
}

TEST(RotorFile, NonFiniteNumbersAreRefused) {
  // JSON has no NaN literal: a NaN can only arrive as text ("NaN") or overflow (1e999).
  const auto bad = errorAfter([](json& j) { j["sections"][0]["EIy"] = "NaN"; });
  EXPECT_EQ(bad.key(), "sections[0].EIy");
  std::string text = baselineJson().dump();
  const auto at = text.find("\"solidity\":0.07");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("\"solidity\":0.07").size(), "\"solidity\":1e999");
  try {
    model::parseRotor(text, "overflow.rotor.json");
    FAIL() << "1e999 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "overflow.rotor.json");
  }
  model::RotorSpec r = test::baselineRotor();
  r.sections[0].EIz = std::nan("");
  try {
    model::validateRotor(r, "edited rotor");
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "edited rotor");
  }
}

TEST(RotorFile, UnknownEnumValueListsTheChoices) {
  const auto e = errorAfter([](json& j) { j["root"]["type"] = "bearingless"; });
  EXPECT_EQ(e.key(), "root.type");
  EXPECT_NE(e.problem().find("\"bearingless\""), std::string::npos);
  EXPECT_NE(e.problem().find("\"flap_lag_hinge\""), std::string::npos);
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["inflow"] = "vortex"; }).key(),
            "analysis.inflow");
  EXPECT_EQ(errorAfter([](json& j) { j["flight"]["trim"] = "free"; }).key(), "flight.trim");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["aerodynamics"] = "cfd"; }).key(),
            "analysis.aerodynamics");
}

TEST(RotorFile, RangesAndRootRulesAreChecked) {
  EXPECT_EQ(errorAfter([](json& j) { j["format"] = "rotorstudio.rotor/9"; }).key(), "format");
  EXPECT_EQ(errorAfter([](json& j) { j["root"]["offset"] = 1.0; }).key(), "root.offset");
  EXPECT_EQ(errorAfter([](json& j) { j["root"]["flap_spring"] = 0.5; }).key(), "root.flap_spring");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["elements"] = 0; }).key(), "analysis.elements");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["free_wake"]["relaxation"] = 2.0; }).key(),
            "analysis.free_wake.relaxation");
  EXPECT_EQ(errorAfter([](json& j) { j["flight"]["advance_ratio"] = -0.1; }).key(),
            "flight.advance_ratio");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["aero_root_stations"] = -1; }).key(),
            "analysis.aero_root_stations");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["aero_root_stations"] = 2.5; }).key(),
            "analysis.aero_root_stations");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["free_wake"]["aero_stations"] = 0; }).key(),
            "analysis.free_wake.aero_stations");
  EXPECT_EQ(
      errorAfter([](json& j) { j["analysis"]["free_wake"]["aero_root_stations"] = 101; }).key(),
      "analysis.free_wake.aero_root_stations");
  EXPECT_EQ(
      errorAfter([](json& j) { j["analysis"]["free_wake"]["aero_stations"] = "thirty"; }).key(),
      "analysis.free_wake.aero_stations");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["aero_root_segment_end"] = 1.0; }).key(),
            "analysis.aero_root_segment_end");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["indicial_fade_start_deg"] = -5; }).key(),
            "analysis.indicial_fade_start_deg");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["indicial_fade_end_deg"] = 95; }).key(),
            "analysis.indicial_fade_end_deg");
  const InputError inverted = errorAfter([](json& j) {
    j["analysis"]["indicial_fade_start_deg"] = 40;
    j["analysis"]["indicial_fade_end_deg"] = 20;
  });
  EXPECT_EQ(inverted.key(), "analysis.indicial_fade_end_deg");
  EXPECT_NE(inverted.problem().find("indicial_fade_start_deg"), std::string::npos);
  EXPECT_EQ(errorAfter([](json& j) {
              j["sections"][0]["km1"] = 0.0;
              j["sections"][0]["km2"] = 0.0;
            }).key(),
            "sections[0].km2");
}

TEST(RotorFile, NotJsonAndMissingFilesNameTheFile) {
  try {
    model::parseRotor("{ \"format\": ", "truncated.rotor.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "truncated.rotor.json");
    EXPECT_NE(e.problem().find("not valid JSON"), std::string::npos);
  }
  try {
    model::readRotorFile("/nonexistent/x.rotor.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/x.rotor.json");
  }
}

TEST(DesignVector, ScalesTheBaselineDistribution) {
  auto r = test::baselineRotor();
  r.sections[1].EIy = 0.0054;  // tapered flap stiffness: mean 0.0081
  const auto base = model::baselineDesign(r);
  EXPECT_NEAR(base.EIy, 0.0081, 1e-15);
  const auto scaled = model::applyDesign(r, {0.0162, 0.0268, 0.00615, 1.2}, "test");
  EXPECT_NEAR(scaled.sections[0].EIy, 0.0216, 1e-15);
  EXPECT_NEAR(scaled.sections[1].EIy, 0.0108, 1e-15);
  EXPECT_NEAR(scaled.sections[0].mass, 1.2, 1e-15);
  EXPECT_NEAR(model::baselineDesign(scaled).EIy, 0.0162, 1e-15);
  EXPECT_THROW(model::applyDesign(r, {0.01, -1.0, 0.006, 1.0}, "test"), InputError);
}

TEST(DesignVector, ParsesFourPositiveNumbers) {
  const auto x = model::parseDesign("0.0122,0.0189,0.00689,1.09", "--design");
  EXPECT_DOUBLE_EQ(x.EIz, 0.0189);
  EXPECT_DOUBLE_EQ(x.mass, 1.09);
  for (const char* bad :
       {"", "1,2,3", "1,2,3,4,5", "1,2,x,4", "1,2,3,-4", "1,2,3,nan", "1,2,3,4x"}) {
    EXPECT_THROW(model::parseDesign(bad, "--design"), InputError) << bad;
  }
  try {
    model::parseDesign("0.01,0.02,abc,1", "--design");
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "GJ");
  }
}

// A misspelled or unknown key is refused with its path and the nearest known key, in every
// object of the file; "x-..." keys and an "extensions" object hold notes.
TEST(RotorFile, UnknownKeysAreRefusedWithTheNearestKnownKey) {
  const InputError typo = errorAfter([](json& j) { j["analysis"]["structural_dampng"] = 0.01; });
  EXPECT_EQ(typo.source(), "broken.rotor.json");
  EXPECT_EQ(typo.key(), "analysis.structural_dampng");
  EXPECT_NE(typo.problem().find("did you mean 'structural_damping'?"), std::string::npos)
      << typo.what();
  EXPECT_EQ(errorAfter([](json& j) { j["sections"][1]["EIY"] = 0.01; }).key(), "sections[1].EIY");
  EXPECT_EQ(errorAfter([](json& j) { j["radius"] = 4.9; }).key(), "radius");
  EXPECT_NE(std::string(errorAfter([](json& j) { j["radius"] = 4.9; }).what()).find("radius_m"),
            std::string::npos);
  EXPECT_EQ(errorAfter([](json& j) { j["flight"]["fuselage"]["cg_below"] = 0.2; }).key(),
            "flight.fuselage.cg_below");
  EXPECT_EQ(errorAfter([](json& j) { j["analysis"]["free_wake"]["wake_turn"] = 3; }).key(),
            "analysis.free_wake.wake_turn");
  EXPECT_EQ(errorAfter([](json& j) { j["root"]["hinge"] = 0.1; }).key(), "root.hinge");
  EXPECT_EQ(errorAfter([](json& j) { j["airfoil"]["cl_alpha"] = 6.0; }).key(), "airfoil.cl_alpha");
  EXPECT_EQ(errorAfter([](json& j) { j["extensions"] = "a note"; }).key(), "extensions");

  json notes = baselineJson();
  notes["x-author"] = "a user";
  notes["extensions"] = {{"project", "rotor A"}, {"anything", {1, 2, 3}}};
  notes["sections"][0]["x-source"] = "measured";
  notes["analysis"]["free_wake"]["x-why"] = "default";
  EXPECT_NO_THROW(model::parseRotor(notes.dump(), "notes.rotor.json"));
}

// Values beyond any rotor's range are refused by the reader with the key named: a flap
// stiffness of 1e300 would give mode frequencies of -2.7e145 /rev, and a radius of 1e308 fail
// later as "tip_mach ... (got inf)".
TEST(RotorFile, ValuesBeyondAnyRotorsRangeAreRefused) {
  const auto expectRefused = [](const std::function<void(json&)>& edit, const std::string& key) {
    const InputError e = errorAfter(edit);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find("beyond any rotor's range"), std::string::npos) << e.what();
  };
  expectRefused([](json& j) { j["sections"][0]["EIy"] = 1e300; }, "sections[0].EIy");
  expectRefused([](json& j) { j["sections"][1]["EIz"] = 2e4; }, "sections[1].EIz");
  expectRefused([](json& j) { j["sections"][0]["GJ"] = 1e5; }, "sections[0].GJ");
  expectRefused([](json& j) { j["sections"][0]["EA"] = 1e9; }, "sections[0].EA");
  expectRefused([](json& j) { j["sections"][1]["mass"] = 1e6; }, "sections[1].mass");
  expectRefused([](json& j) { j["radius_m"] = 1e308; }, "radius_m");
  expectRefused([](json& j) { j["omega_rad_s"] = 1e6; }, "omega_rad_s");
  expectRefused([](json& j) { j["reference_mass_kg_per_m"] = 1e7; }, "reference_mass_kg_per_m");
  // The largest values allowed still read.
  json stiff = baselineJson();
  for (auto& s : stiff["sections"]) {
    s["EIy"] = 1e4;
    s["EA"] = 1e7;
  }
  EXPECT_NO_THROW(model::parseRotor(stiff.dump(), "stiff.rotor.json"));
}

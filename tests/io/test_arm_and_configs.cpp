// Arm descriptions (JSON) and configuration tables (CSV): every validation rule and its message.
#include "cdecom/io/arm_description.h"
#include "cdecom/io/configuration_table.h"
#include "test_helpers.h"

using namespace cdecom;
using cdecom::testing::expect_input_error;
using cdecom::testing::write_file;

namespace {
const char* kArm3 = R"({"name": "octarm", "sections": [{"radius": 0.045, "length_min": 0.2, "length_max": 0.4,
  "curvature_max": 6}, {"radius": 0.035}, {"radius": 0.025}]})";
ArmDescription arm3() { return parse_arm_description(kArm3, "arm.json"); }
const std::string kHeader = "kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3\n";
}  // namespace

TEST(ArmDescription, ParsesRadiiAndRanges) {
  const ArmDescription a = arm3();
  EXPECT_EQ(a.name, "octarm");
  ASSERT_EQ(a.sections.size(), 3u);
  EXPECT_EQ(a.sections[0].radius, 0.045);
  EXPECT_EQ(a.sections[2].radius, 0.025);
  EXPECT_EQ(*a.sections[0].length_max, 0.4);
  EXPECT_EQ(*a.sections[0].curvature_max, 6);
  EXPECT_FALSE(a.sections[1].length_min.has_value());
  EXPECT_EQ(load_arm_description(write_file("arm.json", kArm3)).sections.size(), 3u);
}

TEST(ArmDescription, EveryRuleHasAMessage) {
  auto bad = [](const std::string& json, std::initializer_list<std::string> parts) {
    expect_input_error([&] { parse_arm_description(json, "arm.json"); }, parts);
  };
  bad("{\"sections\": [{\"radius\": 0.1}", {"arm.json", "not valid JSON"});
  bad("[1, 2]", {"arm.json", "top level"});
  bad("{}", {"\"sections\" must be a non-empty array"});
  bad("{\"sections\": []}", {"\"sections\" must be a non-empty array"});
  bad("{\"sections\": [{\"radius\": 0.1}], \"section\": 1}", {"unknown key \"section\""});
  bad("{\"sections\": [{\"radius\": 0.1}, {}]}", {"sections[1]", "\"radius\" is required"});
  bad("{\"sections\": [{\"radius\": -0.1}]}", {"sections[0].radius", "> 0", "-0.1"});
  bad("{\"sections\": [{\"radius\": 0}]}", {"sections[0].radius", "> 0"});
  bad("{\"sections\": [{\"radius\": \"0.1\"}]}", {"sections[0].radius", "must be a number"});
  bad("{\"sections\": [{\"radius\": 1e999}]}", {"arm.json"});  // overflows to inf: rejected either way
  bad("{\"sections\": [{\"radius\": 0.1, \"raduis\": 2}]}", {"sections[0]", "unknown key \"raduis\""});
  bad("{\"sections\": [{\"radius\": 0.1, \"length_min\": 0.3}]}", {"sections[0]", "both length_min and length_max"});
  bad("{\"sections\": [{\"radius\": 0.1, \"length_min\": 0.3, \"length_max\": 0.2}]}", {"length_min must be <="});
  bad("{\"sections\": [{\"radius\": 0.1, \"curvature_max\": -1}]}", {"curvature_max", ">= 0"});
  bad("{\"sections\": [3]}", {"sections[0]", "must be an object"});
  expect_input_error([] { load_arm_description(write_file("blank.json", "  \n")); }, {"blank.json", "empty"});
  expect_input_error([] { load_arm_description("/nonexistent/arm.json"); }, {"/nonexistent/arm.json", "cannot be opened"});
}

TEST(ConfigurationTable, ParsesRowsAndAttachesRadii) {
  const std::string csv = kHeader + "1.5,0.3,0,-2,0.25,1.57,0,0.2,3.14\n\n0,0.1,0,0,0.1,0,0,0.1,0\n";
  const auto rows = parse_configuration_table(csv, "c.csv", arm3(), CapModel::flat);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 2u);
  EXPECT_EQ(rows[1].line, 4u);
  EXPECT_EQ(rows[0].sections[1].kappa, -2);
  EXPECT_EQ(rows[0].sections[1].phi, 1.57);
  EXPECT_EQ(rows[0].sections[2].w, 0.025);
  EXPECT_EQ(configuration_header(1), "kappa1,s1,phi1");
  // Windows line endings and spaces around cells are tolerated.
  EXPECT_EQ(parse_configuration_table("kappa1, s1, phi1\r\n1, 2, 3\r\n", "c.csv",
                                      parse_arm_description("{\"sections\":[{\"radius\":0.1}]}", "a"), CapModel::flat)
                .size(),
            1u);
}

TEST(ConfigurationTable, EveryRuleHasAMessage) {
  const ArmDescription arm = arm3();
  auto bad = [&](const std::string& csv, std::initializer_list<std::string> parts, CapModel caps = CapModel::flat) {
    expect_input_error([&] { parse_configuration_table(csv, "c.csv", arm, caps); }, parts);
  };
  bad("", {"c.csv", "file is empty", "kappa1,s1,phi1"});
  bad(kHeader, {"c.csv", "no configurations"});
  bad("kappa1,s1,phi1,kappa2,s2,phi2\n1,1,1,1,1,1\n",
      {"c.csv: line 1", "header must be 'kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3'", "2 sections but the arm has 3"});
  bad("k1,s1,p1,k2,s2,p2,k3,s3,p3\n", {"line 1", "header must be"});
  bad(kHeader + "1,0.3,0,1,0.3,0\n", {"line 2 (config 1)", "expected 9 values, got 6"});
  bad(kHeader + "1,0.3,0,1,0.3,0,1,abc,0\n", {"line 2 (config 1), column s3", "not a number"});
  bad(kHeader + "1,0.3,0,1,0.3,0,1,,0\n", {"column s3", "not a number"});
  bad(kHeader + "0,0.3,0,0,0.3,0,0,0.3,0\nnan,0.3,0,1,0.3,0,1,0.3,0\n", {"line 3 (config 2), column kappa1", "finite"});
  bad(kHeader + "1,0.3,inf,1,0.3,0,1,0.3,0\n", {"column phi1", "finite"});
  bad(kHeader + "1,0.3,0,1,0.3,0,1,1e999,0\n", {"column s3", "finite"});
  bad(kHeader + "1,0.3,0,1,-0.3,0,1,0.3,0\n", {"line 2 (config 1)", "section 2", "length s must be > 0"});
  bad(kHeader + "1,0,0,1,0.3,0,1,0.3,0\n", {"section 1", "length s must be > 0"});
  // |kappa| w >= 1 with flat caps: section 3 has w = 0.025, so kappa = 40 is exactly the limit.
  bad(kHeader + "1,0.3,0,1,0.3,0,40,0.3,0\n", {"line 2 (config 1)", "section 3", "|kappa|*w < 1"});
  bad(kHeader + "1,0.3,0,1,0.3,0,-50,0.3,0\n", {"section 3", "|kappa|*w < 1"});
  // ... which round caps accept (design note §2: the swept sphere stays well defined).
  EXPECT_EQ(parse_configuration_table(kHeader + "1,0.3,0,1,0.3,0,-50,0.3,0\n", "c.csv", arm, CapModel::round).size(), 1u);
  expect_input_error([&] { load_configuration_table("/nonexistent/c.csv", arm, CapModel::flat); },
                     {"/nonexistent/c.csv", "cannot be opened"});
}

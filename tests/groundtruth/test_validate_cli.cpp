// `cdecom validate` as a program: the files it writes (names, headers, one row per configuration
// or method, provenance keys), its agreement numbers for exact, and exit status 2 on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <vector>

#include "run_command.h"

namespace cdecom::testing {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

TEST(ValidateCli, WritesTablesAndProvenance) {
  const std::string dir = (scratch_dir() / "validation").string();
  const CommandResult r = run_command(cdecom_bin() + " validate --scene sphere --set random:30 --methods exact,paper" +
                                      " --caps flat --threads 2 --seed 4 --out-dir " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("validate: oracle 30/30"), std::string::npos) << r.err;  // progress on stderr
  const std::string stem = dir + "/validation-sphere-random30-flat";
  for (const char* ext : {".csv", "-summary.csv", "-summary.md", "-summary.meta.json"})
    EXPECT_TRUE(std::filesystem::exists(stem + ext)) << stem + ext;

  const std::vector<std::string> rows = lines(slurp(stem + ".csv"));
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_EQ(rows[0], "config,oracle,lo,hi,contained,samples,exact.collision,exact.distance,paper.collision,paper.distance");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = fields(rows[k]);
    ASSERT_EQ(f.size(), 10u) << rows[k];
    EXPECT_EQ(f[0], std::to_string(k));
    EXPECT_TRUE(f[1] == "collide" || f[1] == "free" || f[1] == "unresolved") << rows[k];
    EXPECT_LE(std::stod(f[2]), std::stod(f[3])) << rows[k];
    EXPECT_EQ(f[6], f[1] == "collide" ? "1" : "0") << rows[k];  // exact agrees
    EXPECT_EQ(f[9], "") << rows[k];                            // paper has no distance
  }

  const std::vector<std::string> summary = lines(slurp(stem + "-summary.csv"));
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(summary[0],
            "method,configs,oracle_collide,oracle_free,oracle_unresolved,agree,false_positive,false_negative,"
            "false_negative_rate,false_positive_rate,distance_configs,max_distance_error,median_distance_error,seconds");
  const std::vector<std::string> ex = fields(summary[1]);
  ASSERT_EQ(ex.size(), 14u);
  EXPECT_EQ(ex[0], "exact");
  EXPECT_EQ(ex[1], "30");
  EXPECT_EQ(ex[5], "30");  // agree
  EXPECT_EQ(ex[6], "0");
  EXPECT_EQ(ex[7], "0");
  EXPECT_EQ(ex[10], "30");
  EXPECT_EQ(fields(summary[2])[0], "paper");

  const std::string md = slurp(stem + "-summary.md");
  EXPECT_NE(md.find("| exact | 30 | 0 | 0 |"), std::string::npos) << md;
  const std::string meta = slurp(stem + "-summary.meta.json");
  for (const char* key : {"\"git_revision\"", "\"date\"", "\"cpu\"", "\"seed\": 4", "\"configs\": 30",
                          "\"object_triangles\"", "\"cgal_version\"", "\"caps\": \"flat\""})
    EXPECT_NE(meta.find(key), std::string::npos) << key << "\n" << meta;
}

TEST(ValidateCli, NearContactSetAndScenePath) {
  const std::string dir = (scratch_dir() / "validation-near").string();
  const CommandResult r = run_command(cdecom_bin() + " validate --scene " + CDECOM_SCENE_DIR +
                                      "/sphere.json --set near:4:1e-3 --methods exact --caps round --threads 1 --out-dir " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> rows = lines(slurp(dir + "/validation-sphere-near4-1e-3-round.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(fields(rows[1])[1], "free");
  EXPECT_EQ(fields(rows[2])[1], "free");
  EXPECT_EQ(fields(rows[3])[1], "collide");
  EXPECT_EQ(fields(rows[4])[1], "collide");
}

TEST(ValidateCli, BadInputExitsWithStatus2) {
  const std::string dir = (scratch_dir() / "validation-bad").string();
  const std::string base = cdecom_bin() + " validate --out-dir " + dir + " ";
  for (const std::string& args :
       {std::string("--scene sphere --set random:10 --methods nosuch"), std::string("--scene sphere --set grid:10 --methods exact"),
        std::string("--scene nosuchscene --set random:10 --methods exact"),
        std::string("--scene sphere --set random:10 --methods paper --caps round"),
        std::string("--scene sphere --set random:10 --methods exact --threads 0"),
        std::string("--scene sphere --set near:10:5 --methods exact"), std::string("--set random:10 --methods exact"),
        std::string("--scene sphere --set random:10 --methods exact,exact")}) {
    const CommandResult r = run_command(base + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << args;
  }
  EXPECT_FALSE(std::filesystem::exists(dir)) << "bad input must not write anything";
}

}  // namespace
}  // namespace cdecom::testing

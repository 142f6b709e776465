// `cdecom validate --self-collision`: the files, one row per configuration, exact agreeing with
// the self oracle on a random and a near-contact set (round caps: no misclassification, nothing
// unresolved), the baselines' self versions scored beside it, and exit status 2 on bad input.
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

const std::string kArm = std::string(CDECOM_SCENE_DIR) + "/../arms/octarm.json";

TEST(ValidateSelfCli, RandomAndNearContactAgree) {
  const std::string dir = (scratch_dir() / "validation-self").string();
  for (const std::string set : {"random:600", "near:60:1e-6"}) {
    const CommandResult r = run_command(cdecom_bin() + " validate --self-collision --arm " + kArm + " --set " + set +
                                        " --caps round --threads 2 --seed 5 --out-dir " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string name = set == "random:600" ? "random600" : "near60-1e-6";
    const std::string stem = dir + "/validation-self-octarm-like-" + name + "-round";
    for (const char* ext : {".csv", "-summary.csv", "-summary.md", "-summary.meta.json"})
      EXPECT_TRUE(std::filesystem::exists(stem + ext)) << stem + ext;
    const auto summary = lines(slurp(stem + "-summary.csv"));
    ASSERT_EQ(summary.size(), 2u);
    EXPECT_EQ(summary[0],
              "method,configs,oracle_collide,oracle_free,unresolved,agree,false_positives,false_negatives,"
              "conservative_flat,bracket_misses,seconds,median_us");
    std::stringstream ss(summary[1]);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 10u);
    EXPECT_EQ(f[4], "0") << "unresolved";
    EXPECT_EQ(f[1], f[5]) << "agree = configs";
    EXPECT_EQ(f[6], "0");
    EXPECT_EQ(f[7], "0");
    EXPECT_EQ(f[9], "0") << "bracket misses";
    EXPECT_EQ(lines(slurp(stem + ".csv")).size(), std::stoul(f[1]) + 1);
    if (name != "random600") {
      EXPECT_NE(f[2], "0");  // the near set has colliding configurations
    }
  }
}

TEST(ValidateSelfCli, BaselinesScoredBesideExact) {
  const std::string dir = (scratch_dir() / "validation-self-methods").string();
  const CommandResult r = run_command(cdecom_bin() + " validate --self-collision --arm " + kArm +
                                      " --set near:40:1e-3 --caps round --seed 5 --methods exact,fcl-capsules:4,fcl-mesh:500"
                                      " --out-dir " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string stem = dir + "/validation-self-octarm-like-near40-1e-3-round";
  const auto summary = lines(slurp(stem + "-summary.csv"));
  ASSERT_EQ(summary.size(), 4u);
  const auto fields = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  const auto exact = fields(summary[1]), capsules = fields(summary[2]), mesh = fields(summary[3]);
  EXPECT_EQ(exact[0], "exact");
  EXPECT_EQ(capsules[0], "fcl-capsules:4");
  EXPECT_EQ(mesh[0], "fcl-mesh:500");
  EXPECT_EQ(exact[1], exact[5]) << "exact agrees on every configuration";
  // agree + FP + FN covers every resolved configuration, for each method.
  for (const auto& f : {capsules, mesh}) {
    ASSERT_EQ(f.size(), 12u);
    EXPECT_EQ(std::stoul(f[5]) + std::stoul(f[6]) + std::stoul(f[7]), std::stoul(f[1]) - std::stoul(f[4])) << f[0];
    EXPECT_GT(std::stod(f[11]), 0) << f[0];  // a median time
  }
  // The inscribed tessellation misses the near set's shallow contacts (depth ≤ 1e-3·w).
  EXPECT_GT(std::stoul(mesh[7]), 0u);
  // One verdict column per baseline after the exact ones.
  const auto rows = lines(slurp(stem + ".csv"));
  EXPECT_NE(rows[0].find(",outcome,fcl-capsules:4,fcl-mesh:500"), std::string::npos) << rows[0];
  EXPECT_EQ(rows.size(), std::stoul(exact[1]) + 1);  // near sets keep the configurations they reach
}

TEST(ValidateSelfCli, BadInputExitsWithStatus2) {
  auto expect_error = [](const std::string& args, const std::string& part) {
    const CommandResult r = run_command(cdecom_bin() + " validate " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  };
  expect_error("--self-collision --arm " + kArm + " --set random:5 --methods bullet-gimpact:2000",
               "'bullet-gimpact:2000' has no self-collision version");
  expect_error("--self-collision --arm " + kArm + " --set random:5 --methods exact,exact", "given twice");
  expect_error("--self-collision --set random:5", "--arm");
  expect_error("--self-collision --arm " + kArm + " --scene sphere --set random:5", "exactly one");
  expect_error("--arm " + kArm + " --scene sphere --set random:5 --methods exact", "--arm is only");
  expect_error("--self-collision --arm /nonexistent.json --set random:5", "nonexistent");
}

}  // namespace
}  // namespace cdecom::testing

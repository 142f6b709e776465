// cdecom check / check-motion with --self-collision: the appended columns, the optional --mesh,
// the environment columns unchanged, the motion verdict, and bad input (exit status 2, one line).
// Expected values are the analytic gaps of tests/core/test_self_collision.cpp (U-turn arms).
#include <cmath>
#include <sstream>
#include <vector>

#include "run_command.h"

using namespace cdecom::testing;

namespace {

const double kPi = std::acos(-1.0);

std::vector<std::vector<std::string>> parse_csv(const std::string& csv, std::string& header) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// Radii 0.02, 0.01, 0.01. Row 1: straight, U-turn R = 0.06, straight (parallel gap 0.09 between
// sections 1 and 3). Row 2: U-turn R = 0.014 (2R < w1 + w3: collision). Row 3: all straight.
// A one-section arm (no pair) writes self_distance "inf".
std::string self_files() {
  const std::string arm =
      write_file("self-arm.json", R"({"sections": [{"radius": 0.02}, {"radius": 0.01}, {"radius": 0.01}]})");
  const std::string rows = "kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3\n0,0.3,0," + num(1 / 0.06) + "," +
                           num(kPi * 0.06) + ",0,0,0.2,0\n0,0.3,0," + num(1 / 0.014) + "," + num(kPi * 0.014) +
                           ",0,0,0.2,0\n0,0.3,0,0,0.2,0,0,0.2,0\n";
  const std::string cfg = write_file("self-configs.csv", rows);
  return cdecom_bin() + " check --arm " + arm + " --configs " + cfg;
}

// A closed box far from the arm (x ∈ [1, 1.1]).
std::string far_box() {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "v " + std::string(i & 1 ? "1.1" : "1") + " " + (i & 2 ? "0.1" : "0") + " " + (i & 4 ? "0.1" : "0") + "\n";
  s += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return write_file("self-box.obj", s);
}

}  // namespace

TEST(CheckSelfCommand, ColumnsWithoutMesh) {
  for (const std::string caps : {"flat", "round"}) {
    const CommandResult r = run_command(self_files() + " --self-collision --caps " + caps);
    ASSERT_EQ(r.status, 0) << r.err;
    std::string header;
    const auto rows = parse_csv(r.out, header);
    EXPECT_EQ(header, "config,collision,distance,seconds,self_collision,self_distance");
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& f : rows) {
      ASSERT_EQ(f.size(), 6u);
      EXPECT_EQ(f[1], "");  // no object: the environment columns stay empty
      EXPECT_EQ(f[2], "");
      EXPECT_GE(std::stod(f[3]), 0.0);
    }
    EXPECT_EQ(rows[0][4], "0");
    // Flat: the adjacent pairs are exempt (bends ≤ π), so the parallel gap; round: the U's point at
    // e = 2(w2 + w3) before its end against section 3's start, chord 2R·sin(e/2R) − (w2 + w3).
    const double expect0 = caps == "flat" ? 0.09 : 0.12 * std::sin(0.04 / 0.12) - 0.02;
    EXPECT_NEAR(std::stod(rows[0][5]), expect0, 1e-13) << caps;
    EXPECT_EQ(rows[1][4], "1");
    EXPECT_EQ(std::stod(rows[1][5]), 0.0);
    EXPECT_EQ(rows[2][4], "0");
    if (caps == "flat") {
      EXPECT_NEAR(std::stod(rows[2][5]), 0.2 - 0.02 - 0.01, 1e-15);  // sections 1 and 3, across section 2
    } else {
      EXPECT_NEAR(std::stod(rows[2][5]), 0.02, 1e-15);  // e − W = W for the (2, 3) joint
    }
  }
}

TEST(CheckSelfCommand, OneSectionWritesInf) {
  const std::string arm = write_file("self-one.json", R"({"sections": [{"radius": 0.02}]})");
  const std::string cfg = write_file("self-one.csv", "kappa1,s1,phi1\n3,0.3,0\n");
  const CommandResult r = run_command(cdecom_bin() + " check --arm " + arm + " --configs " + cfg + " --self-collision");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string header;
  const auto rows = parse_csv(r.out, header);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][4], "0");
  EXPECT_EQ(rows[0][5], "inf");
}

TEST(CheckSelfCommand, EnvironmentColumnsUnchanged) {
  const std::string base = self_files() + " --mesh " + far_box();
  const CommandResult plain = run_command(base);
  const CommandResult self = run_command(base + " --self-collision");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(self.status, 0) << self.err;
  std::string h1, h2;
  const auto a = parse_csv(plain.out, h1), b = parse_csv(self.out, h2);
  EXPECT_EQ(h1, "config,collision,distance,seconds");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k][1], b[k][1]);
    EXPECT_EQ(a[k][2], b[k][2]);
    EXPECT_EQ(b[k][1], "0");
  }
  EXPECT_EQ(b[1][4], "1");
}

TEST(CheckSelfCommand, MotionVerdictIncludesSelfCollision) {
  // Section 3 bent by π/2 (R = 0.05) after a U-turn of R = 0.06: pointing at section 1 (φ3 = 0)
  // the tip overlaps it (0.07 < 0.045 + 0.03); sideways (φ3 = ±π/2) it is free. The sweep passes 0.
  const std::string arm =
      write_file("self-marm.json", R"({"sections": [{"radius": 0.045}, {"radius": 0.03}, {"radius": 0.03}]})");
  const std::string head = "kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3\n";
  const std::string prefix = "0,0.3,0," + num(1 / 0.06) + "," + num(kPi * 0.06) + ",0,20," + num(0.05 * kPi / 2) + ",";
  const std::string from = write_file("self-from.csv", head + prefix + num(kPi / 2) + "\n" + prefix + num(kPi / 2) + "\n");
  const std::string to = write_file("self-to.csv", head + prefix + num(-kPi / 2) + "\n" + prefix + num(2 * kPi / 3) + "\n");
  const std::string cmd = cdecom_bin() + " check-motion --arm " + arm + " --from " + from + " --to " + to;
  for (const std::string method : {"certified", "discrete:0.01"}) {
    const CommandResult r = run_command(cmd + " --self-collision --method " + method);
    ASSERT_EQ(r.status, 0) << r.err;
    std::string header;
    const auto rows = parse_csv(r.out, header);
    EXPECT_EQ(header, "motion,collision,witness_tau,clearance_bound,queries,seconds");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0][1], "1") << method;
    EXPECT_GT(std::stod(rows[0][2]), 0.0);
    EXPECT_LT(std::stod(rows[0][2]), 1.0);
    EXPECT_EQ(rows[1][1], "0") << method;
    // Without --self-collision the same motions against a far object are free.
    const CommandResult env = run_command(cmd + " --mesh " + far_box() + " --method " + method);
    ASSERT_EQ(env.status, 0) << env.err;
    const auto erows = parse_csv(env.out, header);
    EXPECT_EQ(erows[0][1], "0") << method;
  }
}

TEST(CheckSelfCommand, BadInputExitsWithStatus2) {
  auto expect_error = [](const std::string& cmd, const std::string& part) {
    const CommandResult r = run_command(cmd);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.out, "");
  };
  expect_error(self_files(), "--mesh");  // without --self-collision the object is required
  const std::string arm = write_file("self-bad-arm.json", R"({"sections": [{"radius": 0.02}, {"radius": 0.02}]})");
  const std::string bad = write_file("self-bad.csv", "kappa1,s1,phi1,kappa2,s2,phi2\n0,0.3,0,60,0.05,0\n");
  expect_error(cdecom_bin() + " check --arm " + arm + " --configs " + bad + " --self-collision", "self-bad.csv");
  const std::string nan = write_file("self-nan.csv", "kappa1,s1,phi1,kappa2,s2,phi2\n0,0.3,0,nan,0.05,0\n");
  expect_error(cdecom_bin() + " check --arm " + arm + " --configs " + nan + " --self-collision --caps round",
               "self-nan.csv");
  expect_error(cdecom_bin() + " check --arm " + arm + " --configs " + bad + " --self-collision=1", "self-collision");
}

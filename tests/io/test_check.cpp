// cdecom check on a hand-made case file: documented answers for both methods and both cap models,
// the output contract, and bad input.
#include <cmath>
#include <sstream>
#include <vector>

#include "run_command.h"

using namespace cdecom::testing;

namespace {

// Two disjoint closed boxes: B = [0.3125,0.625]×[−0.25,0.25]×[0.25,0.75] beside a straight arm along z,
// and B2 = [−0.25,0.25]²×[1.0625,1.3125] just above the tip of a 1 m straight arm. Coordinates and
// radius are dyadic because assimp stores coordinates as 32-bit floats (see mesh_loader.h).
std::string two_boxes_obj() {
  std::string s;
  int base = 0;
  auto box = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    for (int i = 0; i < 8; ++i)
      s += "v " + std::to_string(i & 1 ? x1 : x0) + " " + std::to_string(i & 2 ? y1 : y0) + " " +
           std::to_string(i & 4 ? z1 : z0) + "\n";
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : q)
      s += "f " + std::to_string(base + f[0] + 1) + " " + std::to_string(base + f[1] + 1) + " " +
           std::to_string(base + f[2] + 1) + " " + std::to_string(base + f[3] + 1) + "\n";
    base += 8;
  };
  box(0.3125, -0.25, 0.25, 0.625, 0.25, 0.75);
  box(-0.25, -0.25, 1.0625, 0.25, 0.25, 1.3125);
  return s;
}

struct Row {
  int config, collision;
  std::string distance;
};

std::vector<Row> parse_output(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "config,collision,distance,seconds");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string a, b, c, d;
    std::getline(ls, a, ',');
    std::getline(ls, b, ',');
    std::getline(ls, c, ',');
    std::getline(ls, d, ',');
    EXPECT_GE(std::stod(d), 0.0);
    rows.push_back({std::stoi(a), std::stoi(b), c});
  }
  return rows;
}

std::string case_files() {
  const std::string arm = write_file("check-arm.json", R"({"sections": [{"radius": 0.125}]})");
  const std::string mesh = write_file("check-boxes.obj", two_boxes_obj());
  // A: straight, 1 m (tip disc 0.0625 below B2).  B: κ = −1 quarter circle bending into B.
  // C: straight, 0.5 m (0.1875 beside B).
  const std::string configs = write_file("check-configs.csv",
                                         "kappa1,s1,phi1\n0,1,0\n-1,1.5707963267948966,0\n0,0.5,0\n");
  return cdecom_bin() + " check --arm " + arm + " --mesh " + mesh + " --configs " + configs;
}

}  // namespace

TEST(CheckCommand, ExactFlatCaps) {
  const CommandResult r = run_command(case_files() + " --method exact --caps flat");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_output(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].config, 1);
  EXPECT_EQ(rows[0].collision, 0);  // the flat tip disc stops 0.0625 short of B2
  EXPECT_NEAR(std::stod(rows[0].distance), 0.0625, 1e-12);
  EXPECT_EQ(rows[1].collision, 1);  // the backbone enters B at θ ≈ 46.6°
  EXPECT_EQ(std::stod(rows[1].distance), 0.0);
  EXPECT_EQ(rows[2].collision, 0);
  EXPECT_NEAR(std::stod(rows[2].distance), 0.1875, 1e-12);
}

TEST(CheckCommand, ExactRoundCapsReachFurther) {
  const CommandResult r = run_command(case_files() + " --caps round --out " +
                                      (scratch_dir() / "check-out.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto rows = parse_output(slurp((scratch_dir() / "check-out.csv").string()));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].collision, 1);  // the tip hemisphere reaches z = 1.125 > 1.0625
  EXPECT_EQ(std::stod(rows[0].distance), 0.0);
  EXPECT_EQ(rows[1].collision, 1);
  EXPECT_NEAR(std::stod(rows[2].distance), 0.1875, 1e-12);
}

TEST(CheckCommand, PaperMethodAsPublished) {
  const CommandResult r = run_command(case_files() + " --method paper");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_output(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].collision, 0);
  EXPECT_EQ(rows[1].collision, 1);
  EXPECT_EQ(rows[2].collision, 0);
  for (const Row& row : rows) EXPECT_EQ(row.distance, "");  // the paper's algorithm has no distance
}

TEST(CheckCommand, BadInputIsExitStatusTwo) {
  const std::string base = case_files();
  CommandResult r = run_command(base + " --method nonsense");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown method"), std::string::npos) << r.err;
  r = run_command(base + " --caps square");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'flat' or 'round'"), std::string::npos) << r.err;
  r = run_command(base + " --method paper --caps round");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("flat caps only"), std::string::npos) << r.err;
  const std::string arm = write_file("check-arm2.json", R"({"sections": [{"radius": 0.5}]})");
  const std::string cfg = write_file("check-bend.csv", "kappa1,s1,phi1\n3,1,0\n");
  r = run_command(cdecom_bin() + " check --arm " + arm + " --mesh " + write_file("check-b.obj", two_boxes_obj()) +
                  " --configs " + cfg);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("check-bend.csv: line 2 (config 1): section 1: flat caps need |kappa|*w < 1"), std::string::npos)
      << r.err;
  r = run_command(cdecom_bin() + " check --arm " + arm + " --configs " + cfg);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--mesh: this option is required"), std::string::npos) << r.err;
  // Nothing is written when the input is bad.
  const std::string out = (scratch_dir() / "never.csv").string();
  r = run_command(base + " --method nonsense --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(slurp(out).empty());
}

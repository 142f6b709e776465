// cdecom check-motion on hand-made motions with known answers (a tip crossing a thin plate, a free
// sweep, a colliding start), the output contract, and bad input (exit status 2, one line).
#include <sstream>
#include <vector>

#include "run_command.h"

using namespace cdecom::testing;

namespace {

// A closed plate 1/1024 m thick: x ∈ [0.296875, 0.2978515625], y ∈ [0.1875, 0.625], z ∈ [0.5, 1]
// (dyadic: assimp stores 32-bit floats).
std::string plate_obj() {
  const double lo[3] = {0.296875, 0.1875, 0.5}, hi[3] = {0.2978515625, 0.625, 1.0};
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string(i & 1 ? hi[0] : lo[0]) + " " + std::to_string(i & 2 ? hi[1] : lo[1]) + " " +
         std::to_string(i & 4 ? hi[2] : lo[2]) + "\n";
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q)
    s += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + " " +
         std::to_string(f[3] + 1) + "\n";
  return s;
}

struct Row {
  int motion, collision;
  std::string witness, bound;
  long queries;
};

std::vector<Row> parse_output(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "motion,collision,witness_tau,clearance_bound,queries,seconds");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string f[6];
    for (auto& x : f) std::getline(ls, x, ',');
    EXPECT_GE(std::stod(f[5]), 0.0);
    rows.push_back({std::stoi(f[0]), std::stoi(f[1]), f[2], f[3], std::stol(f[4])});
  }
  return rows;
}

// Section κ = −1, s = 1, w = 1/16: the tip circles the z axis at radius 1 − cos 1 ≈ 0.46 as φ turns.
// Motion 1: φ 0 → π crosses the plate near φ ≈ 50° (clear at φ = 0, π/2, π). Motion 2: φ π → 3π/2
// stays on the far side. Motion 3: φ = 0.8 → 0.9 starts inside the plate (backbone at σ ≈ 0.96).
std::string motion_files(const std::string& from_rows = "-1,1,0\n-1,1,3.141592653589793\n-1,1,0.8\n",
                         const std::string& to_rows = "-1,1,3.141592653589793\n-1,1,4.71238898038469\n-1,1,0.9\n") {
  const std::string arm = write_file("motion-arm.json", R"({"sections": [{"radius": 0.0625}]})");
  const std::string mesh = write_file("motion-plate.obj", plate_obj());
  const std::string from = write_file("motion-from.csv", "kappa1,s1,phi1\n" + from_rows);
  const std::string to = write_file("motion-to.csv", "kappa1,s1,phi1\n" + to_rows);
  return cdecom_bin() + " check-motion --arm " + arm + " --mesh " + mesh + " --from " + from + " --to " + to;
}

}  // namespace

TEST(CheckMotionCommand, CertifiedFindsTheThinPlateBothCaps) {
  for (const std::string caps : {"flat", "round"}) {
    const CommandResult r = run_command(motion_files() + " --caps " + caps);  // certified is the default
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parse_output(r.out);
    ASSERT_EQ(rows.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(rows[k].motion, k + 1);
    EXPECT_EQ(rows[0].collision, 1);
    EXPECT_GT(std::stod(rows[0].witness), 0.0);
    EXPECT_LT(std::stod(rows[0].witness), 0.5);
    EXPECT_EQ(rows[0].bound, "");
    EXPECT_EQ(rows[1].collision, 0);
    EXPECT_EQ(rows[1].witness, "");
    EXPECT_GT(std::stod(rows[1].bound), 0.0);
    EXPECT_EQ(rows[2].collision, 1);
    EXPECT_EQ(std::stod(rows[2].witness), 0.0);  // the start state collides
    EXPECT_EQ(rows[2].queries, 1);
  }
}

TEST(CheckMotionCommand, DiscreteMissesThePlateAtCoarseResolution) {
  const CommandResult coarse = run_command(motion_files() + " --method discrete:0.5");
  ASSERT_EQ(coarse.status, 0) << coarse.err;
  const auto c = parse_output(coarse.out);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].collision, 0);  // states τ = 0, 1/2, 1 only
  EXPECT_EQ(c[0].queries, 3);
  EXPECT_EQ(c[0].bound, "");    // discrete certifies nothing
  const CommandResult fine = run_command(motion_files() + " --method discrete:0.01:exact");
  ASSERT_EQ(fine.status, 0) << fine.err;
  const auto f = parse_output(fine.out);
  EXPECT_EQ(f[0].collision, 1);
  EXPECT_LT(f[0].queries, 101);  // stops at the first colliding state
  EXPECT_EQ(f[1].collision, 0);
  EXPECT_EQ(f[1].queries, 101);  // ⌈1/R⌉ + 1 states, endpoints included
  EXPECT_EQ(f[2].collision, 1);
  EXPECT_EQ(std::stod(f[2].witness), 0.0);
}

TEST(CheckMotionCommand, WritesOutFileAtomically) {
  const std::string out = (scratch_dir() / "motion-out.csv").string();
  const CommandResult r = run_command(motion_files() + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(parse_output(slurp(out)).size(), 3u);
}

TEST(CheckMotionCommand, BadInputExitsWithStatus2) {
  auto expect_error = [](const std::string& cmd, const std::string& part) {
    const CommandResult r = run_command(cmd);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.out, "");
  };
  expect_error(motion_files("-1,1,0\n", "-1,1,1\n-1,1,2\n"), "motion-to.csv");           // row counts differ
  expect_error(motion_files("-1,-1,0\n", "-1,1,1\n"), "motion-from.csv");                // s ≤ 0
  expect_error(motion_files("-1,1,0\n", "20,1,1\n"), "motion-to.csv");                   // |κ|·w ≥ 1, flat
  expect_error(motion_files("-1,1,nan\n", "-1,1,1\n"), "motion-from.csv");
  expect_error(motion_files() + " --method nope", "nope");
  expect_error(motion_files() + " --method discrete:0", "discrete:0");
  expect_error(motion_files() + " --method discrete:2", "discrete:2");
  expect_error(motion_files() + " --method discrete:0.1:nope", "nope");
  expect_error(motion_files() + " --method discrete:0.1:certified", "configuration method");
  expect_error(motion_files() + " --caps square", "square");
  expect_error(motion_files() + " --configs x.csv", "--configs");
  const CommandResult round = run_command(motion_files("-1,1,0\n", "20,1,1\n") + " --caps round");
  EXPECT_EQ(round.status, 0) << round.err;  // round caps stay well defined at |κ|·w ≥ 1
}

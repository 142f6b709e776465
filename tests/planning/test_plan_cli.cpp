// cdecom plan's contract (issue 12 item 7): the path table is the check format, starts at the start
// and ends at the goal, is the same on a rerun with the same seed, and `cdecom check-motion` on its
// edges (--edges-out, --scene-out) gives the verdict plan printed, for a correct and for a wrong
// path. Bad input: exit status 2 and one line naming the file or option.
#include <fstream>
#include <sstream>
#include <vector>

#include "run_command.h"

using namespace cdecom::testing;

namespace {

const std::string kData = CDECOM_DATASETS;
const std::string kProblem = kData + "/problems/thin.across-plate";

std::string plan_cmd(const std::string& extra, const std::string& out, const std::string& row = "1") {
  return cdecom_bin() + " plan --scene " + kData + "/scenes/thin.json --start " + kProblem + ".start.csv --goal " +
         kProblem + ".goal.csv --row " + row + " --out " + out + " " + extra;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) out.push_back(l);
  return out;
}

// check-motion's collision column, one entry per edge.
std::vector<int> check_edges(const std::string& prefix, const std::string& obj) {
  const CommandResult r = run_command(cdecom_bin() + " check-motion --arm " + kData + "/arms/octarm.json --mesh " + obj +
                                      " --from " + prefix + ".from.csv --to " + prefix + ".to.csv");
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<int> out;
  const auto ls = lines(r.out);
  for (std::size_t k = 1; k < ls.size(); ++k) out.push_back(ls[k].substr(ls[k].find(',') + 1, 1) == "1");
  return out;
}

}  // namespace

TEST(PlanCli, PathTableIsReproducibleAndVerifiedByCheckMotion) {
  const std::string out = (scratch_dir() / "p1.csv").string(), again = (scratch_dir() / "p2.csv").string();
  const std::string prefix = (scratch_dir() / "p1").string(), obj = (scratch_dir() / "thin.obj").string();
  // RRTConnect returns at its first solution: the long limit only matters for slow (sanitizer) builds.
  const std::string args = "--planner RRTConnect --method exact --time 300 --seed 3";
  const CommandResult r = run_command(plan_cmd(args + " --edges-out " + prefix + " --scene-out " + obj, out));
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("certified: correct"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("self_collision off"), std::string::npos) << r.out;
  const auto path = lines(slurp(out)), start = lines(slurp(kProblem + ".start.csv")),
             goal = lines(slurp(kProblem + ".goal.csv"));
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], "kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3");
  EXPECT_EQ(path[1], start[1]);  // %.17g both ways: the same text
  EXPECT_EQ(path.back(), goal[1]);
  // Same seed, same binary: the same path, byte for byte.
  ASSERT_EQ(run_command(plan_cmd(args, again)).status, 0);
  EXPECT_EQ(slurp(out), slurp(again));
  // check-motion on the written edges and scene: every edge free.
  const std::vector<int> edges = check_edges(prefix, obj);
  EXPECT_EQ(edges.size(), path.size() - 2);
  for (int e : edges) EXPECT_EQ(e, 0);
}

// A method that misses thin obstacles between coarse samples returns a path plan certifies as not
// correct; check-motion finds the same edge colliding.
TEST(PlanCli, WrongPathIsReportedAndCheckMotionAgrees) {
  const std::string out = (scratch_dir() / "w.csv").string(), prefix = (scratch_dir() / "w").string(),
                    obj = (scratch_dir() / "w.obj").string();
  bool found = false;
  for (int seed = 1; seed <= 20 && !found; ++seed) {
    const CommandResult r = run_command(plan_cmd("--planner RRTConnect --method fcl-capsules:16 --motion ompl-discrete:0.05 "
                                                 "--time 60 --seed " + std::to_string(seed) + " --edges-out " + prefix +
                                                 " --scene-out " + obj, out));
    if (r.status != 0 || r.out.find("certified: NOT correct") == std::string::npos) continue;
    found = true;
    const std::size_t at = r.out.find("first: edge ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const int first = std::stoi(r.out.substr(at + 12));
    const std::vector<int> edges = check_edges(prefix, obj);
    ASSERT_GE(edges.size(), static_cast<std::size_t>(first));
    EXPECT_EQ(edges[first - 1], 1) << r.out;
    for (int k = 0; k + 1 < first; ++k) EXPECT_EQ(edges[k], 0) << "edge " << k + 1 << " before the first colliding one";
  }
  EXPECT_TRUE(found) << "no wrong path in 20 seeds with fcl-capsules:16 at ompl-discrete:0.05";
}

TEST(PlanCli, BadInputExitsTwoWithOneLine) {
  const std::string out = (scratch_dir() / "bad.csv").string();
  auto bad = [&](const std::string& cmd, const std::string& part) {
    const CommandResult r = run_command(cmd);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_FALSE(std::ifstream(out).good()) << "no path is written on bad input";
  };
  bad(plan_cmd("--planner RRT --time 1", out), "unknown planner 'RRT'");
  bad(plan_cmd("--planner PRM --method fcl-capsules:16 --motion certified --time 1", out), "certified needs --method exact");
  bad(plan_cmd("--planner PRM --motion ompl-discrete:3 --time 1", out), "R must be a number in (0, 1]");
  bad(plan_cmd("--planner PRM", out), "--time");
  bad(plan_cmd("--planner PRM --time 1", out, "99"), "--row 99");
  bad(plan_cmd("--planner PRM --time 1 --method nonsense", out), "nonsense");
  bad(cdecom_bin() + " plan --scene " + kData + "/scenes/thin.json --start " + kProblem + ".start.csv --goal " + kProblem +
          ".goal.csv --planner PRM --time 1 --out " + out,
      "takes one (or give --row K)");
  const std::string hit = write_file("hit.csv", "kappa1,s1,phi1,kappa2,s2,phi2,kappa3,s3,phi3\n5,0.3,0,0,0.25,0,0,0.2,0\n");
  bad(cdecom_bin() + " plan --scene " + kData + "/scenes/thin.json --start " + hit + " --goal " + kProblem +
          ".goal.csv --row 1 --planner PRM --time 1 --out " + out,
      "start: collides");
  bad(cdecom_bin() + " plan --scene " + kData + "/scenes/nowhere.json --start " + hit + " --goal " + hit +
          " --planner PRM --time 1 --out " + out,
      "nowhere.json");
}

// A goal that is free by the exact reference but inside the 10 mm octree's conservative model
// (shelf reach-low row 2): no plan, exit 1 like an unsolved query, and the output says why.
TEST(PlanCli, MethodRejectingTheGoalIsNoPlanNotBadInput) {
  const std::string out = (scratch_dir() / "rejected.csv").string();
  const std::string shelf = kData + "/problems/shelf.reach-low";
  const CommandResult r = run_command(cdecom_bin() + " plan --scene " + kData + "/scenes/shelf.json --start " + shelf +
                                      ".start.csv --goal " + shelf + ".goal.csv --row 2 --planner RRTConnect --method " +
                                      "fcl-octree:10:16 --time 1 --out " + out);
  EXPECT_EQ(r.status, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("rejects the goal"), std::string::npos) << r.out;
  EXPECT_FALSE(std::ifstream(out).good()) << "no path is written";
}

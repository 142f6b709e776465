// cdecom: exact collision detection for continuum arms, and the tools around it.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cdecom/error.h"
#include "commands.h"

namespace {

const char* kHelp = R"(cdecom — exact collision detection for multi-section constant-curvature arms

Usage:
  cdecom mesh-info FILE [--scale S] [--translate X,Y,Z] [--rotate-rpy R,P,Y]
      Load a mesh (PLY, OBJ, STL, OFF, Collada, glTF, ...) and print triangles read, zero-area
      triangles dropped, triangles kept, vertices, whether it is closed, and its bounding box.
  cdecom check --arm ARM.json --mesh MESHFILE [--scale S] [--translate X,Y,Z] [--rotate-rpy R,P,Y]
               --configs CONFIGS.csv [--method NAME] [--caps flat|round] [--self-collision] [--out OUT.csv]
      Check every configuration of CONFIGS.csv (header kappa1,s1,phi1,kappa2,...) against the mesh.
      Writes config,collision,distance,seconds (to OUT.csv, or stdout). Methods: exact (default),
      exact-nobvh, paper, fcl-mesh:N, fcl-capsules:K, fcl-octree:R[:K], bullet-gimpact:N, ode-opcode:N, cgal-points:N.
      --self-collision appends self_collision,self_distance (the exact self query between sections);
      --mesh may then be left out (collision and distance stay empty).
  cdecom check-motion --arm ARM.json --mesh MESHFILE [--scale S] [--translate X,Y,Z] [--rotate-rpy R,P,Y]
                      --from FROM.csv --to TO.csv [--method certified|discrete:R[:METHOD]]
                      [--caps flat|round] [--self-collision] [--out OUT.csv]
      Check the straight motion (kappa, s, phi per section, phi not wrapped) from row k of FROM.csv
      to row k of TO.csv. Writes motion,collision,witness_tau,clearance_bound,queries,seconds.
      certified (default) never misses a collision; discrete:R checks states R of the motion's
      length apart with METHOD (default exact), endpoints included. --self-collision: the verdict
      also counts self-collision between sections (then --mesh may be left out).
  cdecom plan --scene SCENE.json --start START.csv --goal GOAL.csv [--row K] --planner P
              [--method M] [--motion certified|ompl-discrete:R] --time T --out PATH.csv [--seed S]
              [--caps flat|round] [--edges-out PREFIX] [--scene-out SCENE.obj]
      One planning query (OMPL): planners RRTConnect, RRTstar, PRM, BITstar, KPIECE1; method any
      --method name (default exact); motions certified (default with exact) or OMPL's discrete
      validator at resolution R (default 0.01 otherwise). Writes the path (the check format) and
      prints whether every edge is certified free. Exit 1 when no path was found in T seconds.
      --edges-out writes PREFIX.from.csv and PREFIX.to.csv and --scene-out the scene as one OBJ,
      for `cdecom check-motion --mesh SCENE.obj --from PREFIX.from.csv --to PREFIX.to.csv`.
  cdecom validate --scene NAME|SCENE.json --set random:N|near:N:BAND --methods M1,M2,...
                  [--caps flat|round] [--seed S] [--threads T] [--out-dir DIR]
      Compare methods with the certified CGAL ground-truth oracle on a configuration set; writes
      per-configuration and summary tables under results/validation/ (cdecom validate --help).
  cdecom --help | --version

Mesh pose: scale first, then roll-pitch-yaw about fixed x, y, z (radians), then translate (metres).
Exit status: 0 on success, 2 on bad input (one line on stderr naming the file, element and rule).
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("cdecom %s\n", CDECOM_VERSION);
    return 0;
  }
  const std::string cmd = argv[1];
  try {
    if (cmd == "mesh-info") return cdecom::cli::mesh_info(argc, argv);
    if (cmd == "check") return cdecom::cli::check(argc, argv);
    if (cmd == "check-motion") return cdecom::cli::check_motion(argc, argv);
    if (cmd == "plan") return cdecom::cli::plan(argc, argv);
    if (cmd == "validate") return cdecom::cli::validate(argc, argv);
    throw cdecom::InputError("'" + cmd + "': unknown command (see cdecom --help)");
  } catch (const cdecom::InputError& e) {
    std::fprintf(stderr, "cdecom: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cdecom: internal error: %s\n", e.what());
    return 1;
  }
}

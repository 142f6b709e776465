// The cdecom program as a user meets it: --help, --version, mesh-info, and exit status 2 with a
// one-line message for every kind of bad input.
#include "run_command.h"

using namespace cdecom::testing;

namespace {
void expect_bad_input(const CommandResult& r, std::initializer_list<std::string> parts) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << "nothing on stdout for bad input: " << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "exactly one line: " << r.err;
  for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err << " lacks " << p;
}
}  // namespace

TEST(Cli, HelpAndVersion) {
  CommandResult r = run_command(cdecom_bin() + " --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("cdecom mesh-info FILE"), std::string::npos);
  EXPECT_NE(r.out.find("cdecom check --arm ARM.json"), std::string::npos);
  r = run_command(cdecom_bin() + " --version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("cdecom ", 0), 0u);
  r = run_command(cdecom_bin());
  EXPECT_EQ(r.status, 2);  // no command: usage on stderr
  EXPECT_NE(r.err.find("Usage"), std::string::npos);
}

TEST(Cli, MeshInfoOnTheTeapotAndBunny) {
  CommandResult r = run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("triangles read:     1024\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("zero-area dropped:  32\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("triangles kept:     992\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed:             no"), std::string::npos) << r.out;
  r = run_command(cdecom_bin() + " mesh-info " + dataset("bunny.ply"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("triangles read:     3851\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed:             no"), std::string::npos) << r.out;
  // The pose moves the bounding box: scale 0.0254 (inches to metres) then translate.
  r = run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --scale 0.0254 --translate 1,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("size:               3.55411"), std::string::npos) << r.out;
}

TEST(Cli, MeshInfoOnAClosedBox) {
  const std::string box = write_file("cli-box.obj",
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const CommandResult r = run_command(cdecom_bin() + " mesh-info " + box + " --rotate-rpy 0,0,1.5707963267948966");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("closed:             yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bounding box min:   -1 0 0"), std::string::npos) << r.out;
}

TEST(Cli, BadInputIsExitStatusTwoWithOneLine) {
  expect_bad_input(run_command(cdecom_bin() + " frobnicate"), {"unknown command"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info"), {"exactly one mesh file"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info /nonexistent.ply"), {"/nonexistent.ply", "no such file"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("assimp-invalid/empty.ply")), {"empty.ply", "empty"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("assimp-invalid/malformed.obj")), {"malformed.obj"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --scale -2"), {"--scale", "> 0"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --scale nan"), {"--scale", "finite"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --translate 1,2"),
                   {"--translate", "three comma-separated numbers"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --rotate-rpy 1,x,2"),
                   {"--rotate-rpy", "not a number"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --colour red"),
                   {"--colour", "unknown option"});
  expect_bad_input(run_command(cdecom_bin() + " mesh-info " + dataset("teapot.dae") + " --scale"), {"--scale", "needs a value"});
}

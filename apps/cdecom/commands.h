#pragma once
// The subcommands of the `cdecom` program; each returns the exit status and throws InputError on
// bad input (main turns that into one line on stderr and exit status 2).
namespace cdecom::cli {

int mesh_info(int argc, char** argv);
int check(int argc, char** argv);
int check_motion(int argc, char** argv);
int validate(int argc, char** argv);
int plan(int argc, char** argv);

}  // namespace cdecom::cli

// cdecom check: the stable scripting interface (architecture.md "The command-line contract").
#include "cdecom/error.h"
#include "commands.h"

namespace cdecom::cli {

int check(int, char**) { throw InputError("check: not available yet"); }

}  // namespace cdecom::cli

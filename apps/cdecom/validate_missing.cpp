#include "cdecom/error.h"
#include "commands.h"

namespace cdecom::cli {
int validate(int, char**) { throw InputError("validate: not built in this version"); }
}  // namespace cdecom::cli

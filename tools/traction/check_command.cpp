// `traction check LEVEL.json…` (placeholder until the level loader lands).
#include <cstdio>

#include "commands.hpp"

namespace traction::cli {

int checkCommand(const Args&) {
    std::fprintf(stderr, "traction check: not implemented yet\n");
    return 2;
}

}  // namespace traction::cli

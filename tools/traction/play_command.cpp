// `traction play` (placeholder until the renderer lands).
#include <cstdio>

#include "commands.hpp"

namespace traction::cli {

int playCommand(const Args&) {
    std::fprintf(stderr, "traction play: not implemented yet\n");
    return 2;
}

}  // namespace traction::cli

// `traction render` (placeholder until the renderer lands).
#include <cstdio>

#include "commands.hpp"

namespace traction::cli {

int renderCommand(const Args&) {
    std::fprintf(stderr, "traction render: not implemented yet\n");
    return 2;
}

}  // namespace traction::cli

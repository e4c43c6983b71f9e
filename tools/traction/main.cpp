// traction: the command-line face of the library.
#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.hpp"

namespace {

void usage(std::FILE* out) {
    std::fputs(
        "usage: traction <command> [args]\n"
        "commands:\n"
        "  demo [VEHICLE...]   print gear table, top speeds and stopping distances\n"
        "                      (default: the bundled buggy, buggy_v8 and boxster_s)\n"
        "  check LEVEL.json... summarise a level or print its errors (exit 2)\n"
        "  help                this text\n",
        out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const std::string cmd = argv[1];
    const traction::cli::Args args(argv + 2, argv + argc);
    try {
        if (cmd == "demo") return traction::cli::demoCommand(args);
        if (cmd == "check") return traction::cli::checkCommand(args);
        if (cmd == "help" || cmd == "--help" || cmd == "-h") {
            usage(stdout);
            return 0;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traction %s: %s\n", cmd.c_str(), e.what());
        return 2;
    }
    std::fprintf(stderr, "traction: unknown command \"%s\"\n", cmd.c_str());
    usage(stderr);
    return 2;
}

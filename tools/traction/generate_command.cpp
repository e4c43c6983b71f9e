// `traction generate --seed S [--style circuit|rally|city] [--length M] --out FILE`:
// a new raceable level from a seed (traction/level_generate.hpp), written as a
// level file. The same arguments give the same bytes on every machine.
#include <cstdio>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/level_generate.hpp"
#include "traction/level_io.hpp"

namespace traction::cli {

const char* const kGenerateUsage =
    "usage: traction generate --seed S [--style STYLE] [--length M] --out FILE\n"
    "  a closed, raceable level made from the seed: a random centreline, its road,\n"
    "  verges, walls, checkpoints, a grid of 8 spawns and a driving line; the same\n"
    "  arguments give the same file on every machine\n"
    "  --seed S       a whole number, 0 .. 18446744073709551615 (2^64 - 1)\n"
    "  --style STYLE  circuit (asphalt, grass verges; the default), rally (dirt with\n"
    "                 gravel, mud and ice stretches, narrow) or city (streets at right\n"
    "                 angles, kerbs, building walls by the road)\n"
    "  --length M     the centreline's length, m, 400..5000 (default: circuit 1000,\n"
    "                 rally 1200, city 900)\n"
    "  --out FILE     where to write the level (\"-\": standard output)\n";

namespace {

std::uint64_t parseSeed(const std::string& text) {
    if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
        throw UsageError("--seed must be a whole number 0 .. 18446744073709551615, got \"" + text + "\"");
    std::uint64_t v = 0;
    for (char c : text) {
        const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
        if (v > (UINT64_MAX - d) / 10) throw UsageError("--seed must be below 2^64, got \"" + text + "\"");
        v = v * 10 + d;
    }
    return v;
}

}  // namespace

int generateCommand(const Args& args) {
    GenerateOptions options;
    bool seeded = false;
    std::string out;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--seed") {
            options.seed = parseSeed(arg.value());
            seeded = true;
        } else if (a == "--style") {
            const std::string name = arg.value();
            const auto style = trackStyleFromName(name);
            if (!style) throw UsageError("--style must be circuit, rally or city, got \"" + name + "\"");
            options.style = *style;
        } else if (a == "--length") {
            options.length_m = parseNumber(a, arg.value(), kMinGeneratedLength, kMaxGeneratedLength);
        } else if (a == "--out") {
            out = arg.value();
        } else if (arg.isOption()) {
            throw UsageError("unknown option \"" + a + "\"");
        } else {
            throw UsageError("generate takes no file argument (\"" + a + "\"): --out FILE");
        }
    }
    if (!seeded) throw UsageError("generate needs --seed S");
    if (out.empty()) throw UsageError("generate needs --out FILE");
    const LevelDef level = generateLevel(options);
    const std::string text = saveLevelText(level);
    if (out == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
    }
    std::string error;
    if (!writeFileAtomically(out, text, error)) throw std::runtime_error(error);
    std::printf("wrote %s: %s, %zu checkpoints, %zu spawns\n", out.c_str(), level.name.c_str(), level.checkpoints.size(),
                level.spawns.size());
    return 0;
}

}  // namespace traction::cli

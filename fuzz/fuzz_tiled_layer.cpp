// Tiled tile layers (issue 24), structure-aware: the input is not map text
// but a layer's description, which the target turns into a .tmj (the test
// map tests/tiled/data/tiles.tmj with its tile layer replaced) and imports:
//
//   byte 0, 1   width, height in tiles (1..32), or with flag 1 the 16-bit
//               values of bytes 4..7 (up to 65535 × 65535: the cell budget
//               must refuse before decoding)
//   byte 2      encoding: 0 a JSON array, 1 Base64, 2 Base64 + zlib,
//               3 Base64 + gzip
//   byte 3      flags: 1 large declared size, 2 data one cell short,
//               4 a compressed stream cut in half, 8 a cell past 2^32 (array)
//   the rest    gids, 4 bytes each little-endian, repeated to fill the layer
//               (flip flags in the top bits; 0 is an empty cell)
//
// LLVMFuzzerCustomMutator edits that description (a size, an encoding, a
// run of one gid, an interesting gid, alternate tiles) as well as its bytes,
// so most inputs are layers the importer reads as far as its budgets. The
// import must end in a LoadError or a level that validates and saves and
// reads back equal, within the run's -rss_limit_mb and -timeout.
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "fuzz_common.hpp"
#include "traction/level_io.hpp"
#include "traction/tiled.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

const nlohmann::json& templateMap() {
    static const nlohmann::json map = [] {
        std::ifstream in(TRACTION_FUZZ_TILED_MAP);
        return nlohmann::json::parse(in);
    }();
    return map;
}

std::string base64(const std::string& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
        out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
    }
    return out;
}

// zlib (window 15) or gzip (window 31) at the fastest level.
std::string deflate(const std::string& raw, bool gzip) {
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, gzip ? 31 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return {};
    std::string out(deflateBound(&z, static_cast<uLong>(raw.size())) + 32, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
    z.avail_in = static_cast<uInt>(raw.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

constexpr std::size_t kHeader = 8;
// Cells actually written, whatever is declared: the declared size is for the
// budgets; a large one gets a layer of this many cells at most. 32 × 32
// alternating tiles (1,024 regions) import, validate and read back in about
// 0.7 s sanitized (64 × 64: 3 s, too near the 5-s limit an input).
constexpr std::size_t kMaxWrittenCells = 32 * 32;

std::string mapText(const std::uint8_t* data, std::size_t size) {
    std::uint8_t h[kHeader] = {};
    std::memcpy(h, data, std::min(size, kHeader));
    const unsigned flags = h[3];
    std::uint64_t width = h[0] % 32 + 1, height = h[1] % 32 + 1;
    if (flags & 1) {
        width = (h[4] | (h[5] << 8)) + 1u;
        height = (h[6] | (h[7] << 8)) + 1u;
    }
    std::vector<std::uint32_t> gids;
    for (std::size_t i = kHeader; i + 4 <= size; i += 4)
        gids.push_back(static_cast<std::uint32_t>(data[i]) | (static_cast<std::uint32_t>(data[i + 1]) << 8) |
                       (static_cast<std::uint32_t>(data[i + 2]) << 16) | (static_cast<std::uint32_t>(data[i + 3]) << 24));
    if (gids.empty()) gids.push_back(1);
    std::size_t cells = static_cast<std::size_t>(std::min<std::uint64_t>(width * height, kMaxWrittenCells));
    if ((flags & 2) && cells > 0) --cells;

    nlohmann::json map = templateMap();
    map["width"] = width;
    map["height"] = height;
    nlohmann::json& layer = map["layers"][0];
    layer["width"] = width;
    layer["height"] = height;
    layer.erase("encoding");
    layer.erase("compression");
    const unsigned encoding = h[2] % 4;
    if (encoding == 0) {
        nlohmann::json a = nlohmann::json::array();
        for (std::size_t i = 0; i < cells; ++i) a.push_back(gids[i % gids.size()]);
        if (flags & 8) a.push_back(std::uint64_t{1} << 32 | 1u);
        layer["data"] = a;
    } else {
        std::string raw;
        raw.reserve(4 * cells);
        for (std::size_t i = 0; i < cells; ++i) {
            const std::uint32_t g = gids[i % gids.size()];
            raw += {static_cast<char>(g & 255), static_cast<char>((g >> 8) & 255), static_cast<char>((g >> 16) & 255),
                    static_cast<char>(g >> 24)};
        }
        if (encoding >= 2) {
            raw = deflate(raw, encoding == 3);
            if (flags & 4) raw.resize(raw.size() / 2);
            layer["compression"] = encoding == 3 ? "gzip" : "zlib";
        }
        layer["encoding"] = "base64";
        layer["data"] = base64(raw);
    }
    return map.dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = mapText(data, size);
    return traction::fuzz::run([&] {
        const traction::LevelDef level = traction::importTiledMap(text, "fuzz.tmj");
        traction::fuzz::require(traction::levelProblems(level, "fuzz.tmj").empty());
        traction::fuzz::require(traction::loadLevelText(traction::saveLevelText(level), "saved.json") == level);
    });
}

// Edits of the description, one at a time, and libFuzzer's own byte edits.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
    std::minstd_rand rng(seed);
    if (size < kHeader + 4) {
        if (max_size < kHeader + 4) return LLVMFuzzerMutate(data, size, max_size);
        std::memset(data + size, 1, kHeader + 4 - size);
        size = kHeader + 4;
    }
    const std::size_t n_gids = (size - kHeader) / 4;
    auto setGid = [&](std::size_t i, std::uint32_t g) { std::memcpy(data + kHeader + 4 * (i % n_gids), &g, 4); };
    static const std::uint32_t interesting[] = {0u, 1u, 2u, 3u, 4u, 5u, 0x80000001u, 0x40000002u, 0x20000003u,
                                                0xE0000001u, 0x1FFFFFFFu, 0xFFFFFFFFu};
    switch (rng() % 8) {
        case 0: data[0] = static_cast<std::uint8_t>(rng()); data[1] = static_cast<std::uint8_t>(rng()); break;
        case 1: data[2] = static_cast<std::uint8_t>(rng() % 4); break;
        case 2: data[3] ^= static_cast<std::uint8_t>(1u << (rng() % 4)); break;
        case 3: for (int k = 4; k < 8; ++k) data[k] = static_cast<std::uint8_t>(rng()); break;
        case 4: {  // a run of one gid
            const std::size_t from = rng() % n_gids, len = 1 + rng() % n_gids;
            const std::uint32_t g = interesting[rng() % 6];
            for (std::size_t i = 0; i < len; ++i) setGid(from + i, g);
            break;
        }
        case 5: {  // alternating tiles: the most regions a layer can make
            const std::uint32_t a = 1 + rng() % 3, b = 1 + rng() % 3;
            for (std::size_t i = 0; i < n_gids; ++i) setGid(i, i % 2 ? a : b);
            break;
        }
        case 6: setGid(rng() % n_gids, interesting[rng() % (sizeof interesting / sizeof *interesting)]); break;
        default: return LLVMFuzzerMutate(data, size, max_size);
    }
    return size;
}

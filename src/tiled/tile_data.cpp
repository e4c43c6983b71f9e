#include "tiled/tile_data.hpp"

#include <zlib.h>

#include "traction/load_error.hpp"

namespace traction::tiled {

namespace {

// Base64 (RFC 4648) to bytes; whitespace skipped; false on anything else.
bool fromBase64(const std::string& text, std::vector<unsigned char>& out) {
    static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned bits = 0;
    int count = 0;
    for (char c : text) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        if (c == '=') break;
        const std::size_t v = alphabet.find(c);
        if (v == std::string::npos) return false;
        bits = (bits << 6) | static_cast<unsigned>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<unsigned char>((bits >> count) & 0xFFu));
        }
    }
    return true;
}

// zlib or gzip (told apart by their headers) to `size` bytes.
bool inflateAll(const std::vector<unsigned char>& in, std::size_t size, std::vector<unsigned char>& out) {
    out.assign(size, 0);
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) return false;
    zs.next_in = const_cast<unsigned char*>(in.data());
    zs.avail_in = static_cast<uInt>(in.size());
    zs.next_out = out.data();
    zs.avail_out = static_cast<uInt>(out.size());
    const int rc = inflate(&zs, Z_FINISH);
    const bool ok = rc == Z_STREAM_END && zs.total_out == size;
    inflateEnd(&zs);
    return ok;
}

}  // namespace

std::vector<std::uint32_t> decodeTileData(const nlohmann::json& data, const std::string& encoding,
                                          const std::string& compression, std::size_t cells,
                                          const std::string& file, const std::string& pointer,
                                          const std::string& what) {
    auto fail = [&](const std::string& detail) { throw LoadError(file, pointer, what + ": " + detail); };
    std::vector<std::uint32_t> gids;
    if (data.is_array()) {
        for (const nlohmann::json& g : data) {
            if (!g.is_number_unsigned() && !(g.is_number_integer() && g.get<long long>() >= 0))
                fail("expected tile ids (whole numbers >= 0), got " + g.dump());
            // A gid is 32 bits, its flip flags included (Tiled's format): a
            // larger one wrapped onto a real tile (2^32 + 1 painted tile 1).
            if (g.get<unsigned long long>() > 0xFFFFFFFFull)
                fail("tile id " + g.dump() + " is past 32 bits (4294967295, the flip flags included)");
            gids.push_back(static_cast<std::uint32_t>(g.get<unsigned long long>()));
        }
    } else if (data.is_string() && encoding == "base64") {
        std::vector<unsigned char> bytes;
        if (!fromBase64(data.get<std::string>(), bytes)) fail("is not Base64");
        if (!compression.empty()) {
            if (compression != "zlib" && compression != "gzip")
                fail(compression + "-compressed tile data is not read: choose CSV or Base64 (zlib) as the Tile "
                                   "Layer Format in Map > Map Properties");
            std::vector<unsigned char> raw;
            if (!inflateAll(bytes, cells * 4, raw)) fail("its " + compression + " data does not inflate to " +
                                                        std::to_string(cells) + " tiles");
            bytes.swap(raw);
        }
        for (std::size_t i = 0; i + 3 < bytes.size(); i += 4)
            gids.push_back(static_cast<std::uint32_t>(bytes[i]) | static_cast<std::uint32_t>(bytes[i + 1]) << 8 |
                           static_cast<std::uint32_t>(bytes[i + 2]) << 16 |
                           static_cast<std::uint32_t>(bytes[i + 3]) << 24);
    } else {
        fail("expected an array of tile ids or a Base64 string (\"encoding\": \"base64\")");
    }
    if (gids.size() != cells)
        fail("has " + std::to_string(gids.size()) + " tiles for its " + std::to_string(cells) + " cells");
    return gids;
}

}  // namespace traction::tiled

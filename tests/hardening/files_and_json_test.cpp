// Reading files and the strict JSON reader on hostile input: folders and
// devices, files past the size cap, numbers past a double, integers past
// 2^63, repeated keys, deep nesting, huge keys. Each message to the letter.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "load_errors.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

using test::levelError;

template <typename Load>
std::string errorOf(Load load) {
    return test::loadErrorOf(load);
}

const std::string kLevelHead =
    R"({"format": "traction-level", "version": 1, "spawns": [{"position": [0, 0]}]})";

std::string workDir() {
    const fs::path d = TRACTION_HARDENING_WORK_DIR;
    fs::create_directories(d);
    return d.string();
}

}  // namespace

TEST(Files, AFolderOrADeviceIsNotAFile) {
    EXPECT_EQ(errorOf([] { loadLevelFile(TRACTION_HARDENING_DIR); }),
              std::string(TRACTION_HARDENING_DIR) + ": is a folder, not a file");
    EXPECT_EQ(errorOf([] { loadVehicleFile("/dev/zero"); }),
              "/dev/zero: is not a regular file (a device, a pipe or a socket); give a file");
    EXPECT_EQ(errorOf([] { loadEngineFile("/dev/zero"); }),
              "/dev/zero: is not a regular file (a device, a pipe or a socket); give a file");
    EXPECT_EQ(errorOf([] { loadReplayFile("/dev/null"); }),
              "/dev/null: is not a regular file (a device, a pipe or a socket); give a file");
}

TEST(Files, SizeCap) {
    // A sparse file one byte past the cap: refused before it is read.
    const std::string path = workDir() + "/too_big.json";
    {
        std::ofstream out(path, std::ios::binary);
        out << "{}";
    }
    fs::resize_file(path, limits::kMaxFileBytes + 1);
    EXPECT_EQ(errorOf([&] { loadLevelFile(path); }),
              path + ": is 67108865 bytes; files are limited to 64 MiB");
    fs::remove(path);
}

TEST(Json, NumberPastADouble) {
    EXPECT_EQ(levelError("{\n  \"format\": 1e400}"), "bad.json: 2:17: not valid JSON: number overflow parsing '1e400'");
    EXPECT_EQ(errorOf([] { loadVehicleText(R"({"body": {"mass_kg": -1e999}})", "v.json"); }),
              "v.json: 1:27: not valid JSON: number overflow parsing '-1e999'");
}

TEST(Json, IntegersNeverWrap) {
    // 2^64 - 1 is an unsigned integer to nlohmann; it used to read as -1.
    EXPECT_EQ(levelError(R"({"format": "traction-level", "version": 18446744073709551615})"),
              "bad.json: /version: unsupported version 18446744073709551615 (this build reads 1..1)");
    EXPECT_EQ(levelError(R"({"format": "traction-level", "version": 9223372036854775808})"),
              "bad.json: /version: unsupported version 9223372036854775808 (this build reads 1..1)");
    EXPECT_EQ(levelError(kLevelHead.substr(0, kLevelHead.size() - 1) +
                         R"(, "surfaces": {"mud": {"color": [9223372036854775808, 0, 0]}}})"),
              "bad.json: /surfaces/mud/color/0: must be within [0, 255], got 9223372036854775808");
    EXPECT_EQ(levelError(kLevelHead.substr(0, kLevelHead.size() - 1) +
                         R"(, "surfaces": {"mud": {"color": [-1, 0, 0]}}})"),
              "bad.json: /surfaces/mud/color/0: must be within [0, 255], got -1");
}

TEST(Json, DuplicateKeysWithBothPositions) {
    EXPECT_EQ(levelError("{\"format\": \"traction-level\",\n \"version\": 1,\n \"version\": 1}"),
              "bad.json: 3:2: duplicate key \"version\" (first at 2:2); each key may appear once in an object");
    // In a nested object; the same key in two objects is fine.
    EXPECT_EQ(levelError(kLevelHead.substr(0, kLevelHead.size() - 1) +
                         R"(, "walls": [{"loop": true, "points": [], "loop": false}]})"),
              "bad.json: 1:117: duplicate key \"loop\" (first at 1:89); each key may appear once in an object");
    // Escapes are compared decoded: "\u0061" is "a".
    EXPECT_EQ(levelError(R"({"a": 1, "\u0061": 2})"),
              "bad.json: 1:10: duplicate key \"a\" (first at 1:2); each key may appear once in an object");
}

TEST(Json, NestingDepth) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_EQ(levelError(R"({"_note": )" + deep + "}"),
              "bad.json: arrays and objects nested deeper than 64 levels");
}

TEST(Json, LongKeysAndNamesAreCut) {
    const std::string key(1000000, 'k');
    const std::string cut = std::string(60, 'k') + "…";
    EXPECT_EQ(levelError(kLevelHead.substr(0, kLevelHead.size() - 1) + ", \"" + key + "\": 1}"),
              "bad.json: /" + cut + ": unknown key \"" + cut + "\"");
    EXPECT_EQ(levelError(kLevelHead.substr(0, kLevelHead.size() - 1) + ", \"default_surface\": \"" + key + "\"}"),
              "bad.json: /default_surface: unknown surface \"" + cut +
                  "\" (not built in and not under \"surfaces\")");
}

TEST(Json, AFileOfTooManyValuesIsRefusedBeforeItIsParsed) {
    // Issue 24: 22 million empty objects in 64 MiB were accepted after 19.6 s
    // and 2.3 GB. The count is an upper bound from commas and brackets,
    // strings' contents skipped.
    std::string many = R"({"format": "traction-level", "version": 1, "_": [)";
    const std::size_t n = limits::kMaxJsonValues;
    many.reserve(many.size() + 3 * n);
    for (std::size_t i = 0; i < n; ++i) many += i ? ",{}" : "{}";
    many += "]}";
    EXPECT_EQ(errorOf([&] { loadLevelText(many, "many.json"); }),
              "many.json: holds up to " + std::to_string(2 * n + 4) +
                  " values (objects, arrays, numbers, strings); a file may hold " + std::to_string(n));
    // Commas and brackets inside strings are not values.
    const std::string quoted = R"({"format": "traction-level", "version": 1, "_note": ")" +
                               std::string(3 * n, ',') + R"(", "spawns": [{"position": [0, 0]}]})";
    EXPECT_NO_THROW(loadLevelText(quoted, "quoted.json"));
}

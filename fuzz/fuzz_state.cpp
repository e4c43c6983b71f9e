// World::restoreStateBytes on any bytes (issue 21): a clean refusal
// (std::invalid_argument, or LoadError for a car's definition) or a World
// that steps on; nothing else. Two passes an input: the bytes as they are
// (the header's checks: most of them stop at the magic or the checksum),
// and a city race's own good bytes with the input written over part of
// their payload and the checksum made right again, so the decoder and the
// value checks behind the checksum see the damage.
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_common.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace {

using traction::World;

std::shared_ptr<const traction::LevelDef> city() {
    static const auto level = std::make_shared<const traction::LevelDef>(
        traction::loadLevelFile(std::string(TRACTION_FUZZ_DATA_DIR) + "/city.json"));
    return level;
}

std::unique_ptr<World> race() {
    // The buggy names its engine: found among the bundled ones.
    static const bool data_dir = setenv("TRACTION_DATA_DIR", TRACTION_FUZZ_DATA_DIR, 0) == 0;
    (void)data_dir;
    auto w = std::make_unique<World>(city());
    auto buggy = std::make_shared<const traction::VehicleDef>(
        traction::loadVehicleFile(std::string(TRACTION_FUZZ_DATA_DIR) + "/vehicles/buggy.json"));
    for (int i = 0; i < 2; ++i) w->addVehicle(buggy, w->spawnPose(i));
    return w;
}

const std::vector<std::uint8_t>& goodBytes() {
    static const std::vector<std::uint8_t> bytes = [] {
        auto w = race();
        traction::DriverInput in;
        in.throttle = 1.0;
        in.steer = 0.4;
        for (traction::VehicleId id : w->vehicles()) w->setInput(id, in);
        for (int t = 0; t < 30; ++t) w->step();
        w->addStaticBox({3, 3}, {1, 1}, 0.2);
        return w->saveStateBytes();
    }();
    return bytes;
}

constexpr std::size_t kHeader = 32;  // docs/state-format.md

void putU64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// The payload's checksum as docs/state-format.md gives it (written from the
// document, not taken from the library: the fuzzer checks the two agree).
std::uint64_t checksum(const std::uint8_t* p, std::size_t n) {
    constexpr std::uint64_t kPrime = 0x100000001b3ull;
    auto word = [&](std::size_t at) {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= std::uint64_t(p[at + i]) << (8 * i);
        return v;
    };
    std::uint64_t lane[4] = {0xcbf29ce484222325ull, 0x84222325cbf29ce4ull, 0xcbf29ce4ull, 0x84222325ull};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
        for (int k = 0; k < 4; ++k) {
            lane[k] = (lane[k] ^ word(i + 8 * static_cast<std::size_t>(k))) * kPrime;
            lane[k] ^= lane[k] >> 29;
        }
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 8; ++b) h = (h ^ static_cast<std::uint8_t>(lane[k] >> (8 * b))) * kPrime;
    for (; i < n; ++i) h = (h ^ p[i]) * kPrime;
    return h;
}

void tryRestore(const std::uint8_t* data, std::size_t size) {
    auto w = race();
    try {
        w->restoreStateBytes(data, size);
    } catch (const std::invalid_argument& e) {
        traction::fuzz::require(std::strlen(e.what()) > 0);
        return;
    } catch (const traction::LoadError& e) {
        traction::fuzz::require(std::strlen(e.what()) > 0);
        return;
    }
    // Restored: it steps and saves like any World.
    for (int t = 0; t < 3; ++t) w->step();
    traction::fuzz::require(!w->saveStateBytes().empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    tryRestore(data, size);
    if (size < 4) return 0;
    // The good bytes, the input (after its first 4 bytes, an offset) over
    // their payload from that offset, the checksum made right.
    std::vector<std::uint8_t> b = goodBytes();
    const std::size_t payload = b.size() - kHeader;
    std::uint32_t at = 0;
    std::memcpy(&at, data, 4);
    const std::size_t from = kHeader + at % payload;
    for (std::size_t i = 4; i < size && from + i - 4 < b.size(); ++i) b[from + i - 4] = data[i];
    putU64(b.data() + 24, checksum(b.data() + kHeader, b.size() - kHeader));
    tryRestore(b.data(), b.size());
    return 0;
}

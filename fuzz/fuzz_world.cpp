// Structure-aware: byte-level fuzzing almost never produces a valid level, so
// it never reaches Box2D. This target starts from the bundled levels and
// vehicles (valid JSON), lets the input choose edits to them (a number
// replaced by an edge value, a point dropped or repeated, a key removed),
// loads the result through the real loaders, and when it is still valid
// builds a World, adds cars and steps it with input-chosen controls.
// Findings: any crash, Box2D assertion, sanitizer report, or a car whose state
// is non-finite without the World having held it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_common.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using nlohmann::json;

namespace {

// Reads the input a piece at a time; past its end everything is 0.
class Bytes {
public:
    Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int k = 0; k < 4; ++k) v = (v << 8) | byte();
        return v;
    }
    double real() {
        std::uint64_t bits = 0;
        for (int k = 0; k < 8; ++k) bits = (bits << 8) | byte();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    bool done() const { return i_ >= n_; }

private:
    const std::uint8_t* d_;
    std::size_t n_, i_ = 0;
};

// Values that break naive code: zero, signs, float and double edges, NaN.
double edgeValue(Bytes& in, double old) {
    switch (in.byte() % 16) {
        case 0: return 0.0;
        case 1: return -old;
        case 2: return old * 1e3;
        case 3: return old * 1e-3;
        case 4: return old + 1e-3;
        case 5: return 1e-20;
        case 6: return 3.5e38;
        case 7: return 1e300;
        case 8: return -1e300;
        case 9: return std::numeric_limits<double>::quiet_NaN();
        case 10: return 9999.999;
        case 11: return 0.0049;
        case 12: return old * 2.0;
        case 13: return static_cast<double>(static_cast<std::int8_t>(in.byte()));
        case 14: return in.real();
        default: return old + 0.01 * static_cast<std::int8_t>(in.byte());
    }
}

// Every number, array and object in a document, in a fixed order.
void collect(json& j, std::vector<json*>& numbers, std::vector<json*>& arrays, std::vector<json*>& objects) {
    if (j.is_number()) numbers.push_back(&j);
    if (j.is_array()) arrays.push_back(&j);
    if (j.is_object()) objects.push_back(&j);
    if (j.is_structured())
        for (auto& c : j) collect(c, numbers, arrays, objects);
}

void mutate(json& doc, Bytes& in, int edits) {
    for (int e = 0; e < edits && !in.done(); ++e) {
        std::vector<json*> numbers, arrays, objects;
        collect(doc, numbers, arrays, objects);
        const std::uint8_t op = in.byte() % 8;
        if (op < 5 && !numbers.empty()) {
            json& n = *numbers[in.u32() % numbers.size()];
            const double v = edgeValue(in, n.get<double>());
            // JSON has no NaN or infinity: the largest doubles stand in.
            n = std::isfinite(v) ? json(v) : json(std::signbit(v) ? -1.7e308 : 1.7e308);
        } else if (op == 5 && !arrays.empty()) {
            json& a = *arrays[in.u32() % arrays.size()];
            if (!a.empty()) a.erase(a.begin() + static_cast<std::ptrdiff_t>(in.u32() % a.size()));
        } else if (op == 6 && !arrays.empty()) {
            json& a = *arrays[in.u32() % arrays.size()];
            if (!a.empty() && a.size() < 100000) {
                const std::size_t i = in.u32() % a.size();
                a.insert(a.begin() + static_cast<std::ptrdiff_t>(i), a[i]);
            }
        } else if (op == 7 && !objects.empty()) {
            json& o = *objects[in.u32() % objects.size()];
            if (!o.empty()) {
                auto it = o.begin();
                std::advance(it, static_cast<std::ptrdiff_t>(in.u32() % o.size()));
                if (it.key() != "format" && it.key() != "version") o.erase(it);
            }
        }
    }
}

json loadJson(const std::string& path) {
    std::string s;
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        char buf[4096];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
        std::fclose(f);
    }
    return json::parse(s);
}

// How far inputs get, printed when the run ends: a structure-aware target
// is only worth its time if most inputs reach the World.
struct Reach {
    std::size_t inputs = 0, worlds = 0, held = 0;
    ~Reach() {
        if (inputs)
            std::fprintf(stderr, "fuzz_world: %zu of %zu inputs built and stepped a World (%zu held a car)\n", worlds,
                         inputs, held);
    }
};
Reach reach;

bool finite(const traction::VehicleState& s) {
    return std::isfinite(s.position.x) && std::isfinite(s.position.y) && std::isfinite(s.velocity.x) &&
           std::isfinite(s.velocity.y) && std::isfinite(s.heading_rad) && std::isfinite(s.engine_rpm);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::vector<json> levels = {loadJson(TRACTION_FUZZ_DATA_DIR "/city.json"),
                                             loadJson(TRACTION_FUZZ_DATA_DIR "/offroad.json"),
                                             loadJson(TRACTION_FUZZ_DATA_DIR "/snow.json")};
    static const std::vector<json> vehicles = {loadJson(TRACTION_FUZZ_DATA_DIR "/vehicles/buggy.json"),
                                               loadJson(TRACTION_FUZZ_DATA_DIR "/vehicles/boxster_s.json")};
    ++reach.inputs;
    Bytes in(data, size);
    json level = levels[in.byte() % levels.size()];
    json vehicle = vehicles[in.byte() % vehicles.size()];
    // Inline the engine so the mutated vehicle stands alone.
    if (vehicle.contains("engine") && vehicle["engine"].is_string()) {
        const std::string name = vehicle["engine"].get<std::string>();
        vehicle["engine"] = loadJson(TRACTION_FUZZ_DATA_DIR "/vehicles/engines/" + name + ".json");
        vehicle["engine"].erase("format");
        vehicle["engine"].erase("version");
    }
    mutate(level, in, in.byte() % 6);
    mutate(vehicle, in, in.byte() % 4);
    // For triage: `TRACTION_FUZZ_DUMP=1 ./fuzz_world crash-…` prints what the input made.
    static const bool dump = std::getenv("TRACTION_FUZZ_DUMP") != nullptr;
    if (dump) std::fprintf(stderr, "level: %s\nvehicle: %s\n", level.dump().c_str(), vehicle.dump(1).c_str());
    return traction::fuzz::run([&] {
        auto lv = std::make_shared<const traction::LevelDef>(traction::loadLevelText(level.dump(), "level.json"));
        auto def = std::make_shared<const traction::VehicleDef>(traction::loadVehicleText(vehicle.dump(), "car.json"));
        const double hz = 30.0 + (in.byte() % 4) * 150.0;
        traction::World world(lv, traction::WorldConfig{hz});
        ++reach.worlds;
        std::vector<traction::VehicleId> cars;
        const int n_cars = 1 + in.byte() % 3;
        for (int i = 0; i < n_cars; ++i)
            cars.push_back(world.addVehicle(def, world.spawnPose(i % static_cast<int>(lv->spawns.size()))));
        // Inputs by tick (every 30th), kept so the run after a restore can
        // be given them again.
        std::vector<std::vector<traction::DriverInput>> inputs;
        traction::WorldSnapshot snap;
        std::uint64_t hash_at_end = 0;
        auto drive = [&](int from) {
            for (int t = from; t < 240; ++t) {
                if (t % 30 == 0) {
                    if (static_cast<std::size_t>(t / 30) >= inputs.size()) {
                        std::vector<traction::DriverInput> each;
                        for (std::size_t k = 0; k < cars.size(); ++k) {
                            traction::DriverInput d;
                            d.throttle = in.byte() / 255.0;
                            d.brake = (in.byte() % 4 == 0) ? 1.0 : 0.0;
                            d.steer = (in.byte() - 128) / 128.0;
                            d.handbrake = (in.byte() % 8 == 0) ? 1.0 : 0.0;
                            d.reverse = in.byte() % 16 == 0;
                            each.push_back(d);
                        }
                        inputs.push_back(each);
                    }
                    for (std::size_t k = 0; k < cars.size(); ++k)
                        world.setInput(cars[k], inputs[static_cast<std::size_t>(t / 30)][k]);
                }
                if (t == 100 && snap.empty()) snap = world.saveState();
                world.step();
                for (traction::VehicleId id : cars) traction::fuzz::require(world.held(id) || finite(world.state(id)));
            }
        };
        drive(0);
        hash_at_end = world.stateHash();
        (void)world.rayCast(world.state(cars[0]).position, world.state(cars[0]).position + traction::Vec2{30.0, 5.0});
        // Rollback: back to tick 100 and on with the same inputs, the same end.
        world.restoreState(snap);
        traction::fuzz::require(world.tick() == 100);
        drive(100);
        traction::fuzz::require(world.stateHash() == hash_at_end);
        for (traction::VehicleId id : cars)
            if (world.held(id)) ++reach.held;
        (void)world.stateHash();
    });
}

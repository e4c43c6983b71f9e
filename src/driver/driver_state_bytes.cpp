// A RaceDriver's state as bytes (docs/ai.md, "Rollback"): little-endian,
// through the same writer and reader as the World's state bytes
// (defs/byte_codec.hpp), the memory in its field table's order
// (driver_memory.hpp). No checksum of its own: inside the World's state
// bytes (DriverSet) the World's covers it, and on its own every value read
// is checked before the driver changes.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "defs/byte_codec.hpp"
#include "race_driver_impl.hpp"

namespace traction {

namespace {

constexpr const char* kWho = "RaceDriver::restoreState";
constexpr char kTag[4] = {'T', 'R', 'D', 'V'};
/// 1: the first. 2: the planned recovery's fields (TRACTION_DRIVER_MEMORY_V2).
constexpr std::uint32_t kDriverVersion = 2;
/// tag, version, the record's length (these 16 bytes included).
constexpr std::size_t kDriverHeader = 4 + 4 + 8;

// The field table's types through the codec.
void field(bytes::Writer& w, double& v) { w.f(v, ""); }
void field(bytes::Writer& w, std::uint64_t& v) { w.f(v, ""); }
void field(bytes::Writer& w, std::int32_t& v) { w.f(v, ""); }
void field(bytes::Writer& w, bool& v) { w.f(v, ""); }
void field(bytes::Writer& w, Vec2& v) { w.f(v.x, ""), w.f(v.y, ""); }
void field(bytes::Writer& w, DriverMode& v) {
    std::uint8_t b = static_cast<std::uint8_t>(v);
    w.f(b, "");
}
void field(bytes::Reader& r, double& v, const char* what) {
    r.f(v, what);
    // (Finite and within ±1e12: the largest a driver holds is "no car
    // ahead", 1e9 m/s.)
    if (!(std::fabs(v) <= 1e12)) r.refuse(std::string(what) + " is " + std::to_string(v) + " (not finite or beyond 1e12)");
}
void field(bytes::Reader& r, std::uint64_t& v, const char* what) { r.f(v, what); }
void field(bytes::Reader& r, std::int32_t& v, const char* what) { r.f(v, what); }
void field(bytes::Reader& r, bool& v, const char* what) { r.f(v, what); }
void field(bytes::Reader& r, Vec2& v, const char* what) {
    field(r, v.x, what);
    field(r, v.y, what);
}
void field(bytes::Reader& r, DriverMode& v, const char* what) {
    std::uint8_t b = 0;
    r.f(b, what);
    if (b > static_cast<std::uint8_t>(DriverMode::LettingBy)) r.refuse(std::string(what) + ": no mode " + std::to_string(b));
    v = static_cast<DriverMode>(b);
}

void configField(bytes::Writer& w, RaceDriverConfig& c) {
    w.f(c.skill, ""), w.f(c.seed, ""), w.f(c.rubber_banding, ""), w.f(c.sight_m, ""), w.f(c.aggression, "");
}
void configField(bytes::Reader& r, RaceDriverConfig& c) {
    r.f(c.skill, "skill"), r.f(c.seed, "seed"), r.f(c.rubber_banding, "rubber_banding"), r.f(c.sight_m, "sight_m");
    r.f(c.aggression, "aggression");
    if (!(c.aggression >= 0.0 && c.aggression <= 1.0)) r.refuse("aggression " + std::to_string(c.aggression) + " outside 0..1");
    if (!(c.skill >= 0.0 && c.skill <= 1.0)) r.refuse("skill " + std::to_string(c.skill) + " outside 0..1");
    if (!(c.sight_m >= 0.0 && c.sight_m <= 1e4)) r.refuse("sight_m " + std::to_string(c.sight_m) + " outside 0..1e4");
}

}  // namespace

std::vector<std::uint8_t> RaceDriver::saveState() const {
    std::vector<std::uint8_t> out;
    saveState(out);
    return out;
}

void RaceDriver::saveState(std::vector<std::uint8_t>& out) const {
    Impl& d = *impl_;  // (the writer takes fields by reference; nothing changes)
    const std::size_t start = out.size();
    bytes::Writer w(std::move(out));
    w.put(kTag, 4);
    w.u32(kDriverVersion);
    w.u64(0);  // the length, filled in below
    std::uint64_t fingerprint = d.course->fingerprint;
    w.f(fingerprint, "");
    configField(w, d.config);
#define TRACTION_SAVE_FIELD(type, name, init, doc) field(w, d.m.name);
    TRACTION_DRIVER_MEMORY(TRACTION_SAVE_FIELD)
    TRACTION_DRIVER_MEMORY_V2(TRACTION_SAVE_FIELD)
#undef TRACTION_SAVE_FIELD
    w.u64(d.rivals.size());
    for (VehicleId id : d.rivals) w.u32(id);
    w.u64(d.plan->seen.size());
    for (PlanGrip& g : d.plan->seen) w.f(g.adhesion, ""), w.f(g.rolling_resistance, ""), w.f(g.sink_drag_per_mps, "");
    out = w.finish();
    const std::uint64_t length = out.size() - start;
    for (int i = 0; i < 8; ++i) out[start + 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (8 * i));
}

std::size_t RaceDriver::stateSize(const std::uint8_t* data, std::size_t size) {
    bytes::Reader head(data, size, kWho);
    if (!data || size < kDriverHeader)
        head.refuse("truncated: " + std::to_string(size) + " bytes, the header alone is " + std::to_string(kDriverHeader));
    if (std::memcmp(data, kTag, 4) != 0) head.refuse("not a driver's state (the tag \"TRDV\" is missing)");
    head.u32("tag");
    const std::uint32_t version = head.u32("version");
    if (version < 1 || version > kDriverVersion)
        head.refuse("version " + std::to_string(version) + ", this build reads versions 1 to " +
                    std::to_string(kDriverVersion));
    const std::uint64_t length = head.u64("length");
    if (length < kDriverHeader || length > size)
        head.refuse("truncated: the header says " + std::to_string(length) + " bytes, " + std::to_string(size) + " are there");
    return static_cast<std::size_t>(length);
}

void RaceDriver::restoreState(const std::uint8_t* data, std::size_t size) {
    const std::size_t length = stateSize(data, size);
    const std::uint32_t version = static_cast<std::uint32_t>(data[4]) | static_cast<std::uint32_t>(data[5]) << 8 |
                                  static_cast<std::uint32_t>(data[6]) << 16 | static_cast<std::uint32_t>(data[7]) << 24;
    Impl& d = *impl_;
    bytes::Reader r(data + kDriverHeader, length - kDriverHeader, kWho);
    std::uint64_t fingerprint = 0;
    r.f(fingerprint, "course");
    if (fingerprint != d.course->fingerprint)
        r.refuse("the state is of a driver on another course (another level, car or line)");
    RaceDriverConfig cfg;
    configField(r, cfg);
    driver_detail::DriverMemory m;
#define TRACTION_READ_FIELD(type, name, init, doc) field(r, m.name, #name);
    TRACTION_DRIVER_MEMORY(TRACTION_READ_FIELD)
    if (version >= 2) { TRACTION_DRIVER_MEMORY_V2(TRACTION_READ_FIELD) }
#undef TRACTION_READ_FIELD
    const std::size_t n = d.course->line.size();
    if (m.station >= n) r.refuse("station " + std::to_string(m.station) + " of " + std::to_string(n));
    if (m.check_at >= n) r.refuse("check_at " + std::to_string(m.check_at) + " of " + std::to_string(n));
    if (!(m.pace >= 0.85 && m.pace <= 1.05)) r.refuse("pace " + std::to_string(m.pace) + " outside 0.85..1.05");
    if (!(m.throttle_limit >= 0.0 && m.throttle_limit <= 1.0) || !(m.last_throttle >= 0.0 && m.last_throttle <= 1.0))
        r.refuse("a throttle outside 0..1");
    if (!(std::fabs(m.reverse_steer) <= 1.0)) r.refuse("reverse_steer outside -1..1");
    if (!(std::fabs(m.plan_steer) <= 1.0) || std::abs(m.plan_dir) > 1) r.refuse("a planned move outside -1..1");
    if (m.recoveries < 0 || m.legs < 0 || m.replans < 0 || m.mistakes < 0) r.refuse("a count below 0");
    if (std::abs(m.pass_side) > 1 || std::abs(m.defend_side) > 1 || std::abs(m.mistake_side) > 1)
        r.refuse("a side other than -1, 0 or 1");
    if (m.mistake_kind < 0 || m.mistake_kind > static_cast<std::int32_t>(MistakeKind::SlideLate))
        r.refuse("no mistake of kind " + std::to_string(m.mistake_kind));
    if (m.mistake_from >= n || m.mistake_to >= n) r.refuse("a mistake's stations beyond the line");
    const std::size_t rivals = r.count(0, 4, "rivals");
    // (The count is held to what the bytes can hold before anything is made.)
    std::vector<VehicleId> ids(rivals);
    for (VehicleId& id : ids) id = r.u32("rival");
    const std::size_t surfaces = r.count(0, 24, "surfaces seen");
    if (surfaces != d.course->level_grip.size())
        r.refuse(std::to_string(surfaces) + " surfaces seen, the course's level has " +
                 std::to_string(d.course->level_grip.size()));
    std::vector<PlanGrip> seen(surfaces);
    for (PlanGrip& g : seen) {
        r.f(g.adhesion, "seen grip"), r.f(g.rolling_resistance, "seen grip"), r.f(g.sink_drag_per_mps, "seen grip");
        if (!(g.adhesion > 0.0 && g.adhesion <= 10.0) || !(g.rolling_resistance >= 0.0 && g.rolling_resistance <= 10.0) ||
            !(g.sink_drag_per_mps >= 0.0 && g.sink_drag_per_mps <= 10.0))
            r.refuse("a surface seen with grip out of range (adhesion 0..10, resistances 0..10)");
    }
    if (r.left() != 0) r.refuse(std::to_string(r.left()) + " bytes after the state (corrupted)");

    // Everything checked: the driver changes from here on.
    const bool same_plan = cfg.skill == d.config.skill && seen == d.plan->seen;
    d.config = cfg;
    d.configure();
    d.m = m;
    d.rivals.assign(ids.begin(), ids.end());
    if (!same_plan) d.planFor(seen);
}

}  // namespace traction

#include "traction/netplay/game.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "traction/driver_set.hpp"
#include "traction/ground.hpp"
#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/speed_plan.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::netplay {

namespace {

// The race's part of a RaceGame's bytes (docs/netplay.md, "What is
// state"), the extension of the World's state bytes: "TNPG", a version,
// the seats (kind, car id), the bots' drivers.
constexpr std::uint32_t kGameMagic = 0x47504E54u;  // "TNPG"
constexpr std::uint8_t kGameVersion = 2;
// A joiner's car goes where no other car is within this, m.
constexpr double kClearRadius = 8.0;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

struct ByteReader {
    const std::vector<std::uint8_t>& in;
    std::size_t at = 0;
    std::uint32_t u32() {
        need(4);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[at++]) << (8 * i);
        return v;
    }
    std::uint8_t u8() {
        need(1);
        return in[at++];
    }
    void need(std::size_t n) const {
        if (in.size() - at < n) throw std::invalid_argument("netplay game state: truncated at byte " + std::to_string(at));
    }
};

}  // namespace

std::uint64_t contentHash(const LevelDef& level) {
    const std::string text = saveLevelText(level);
    return fnv1a(text.data(), text.size()) | 1;
}

std::uint64_t contentHash(const VehicleDef& vehicle) {
    const std::string text = saveVehicle(vehicle);
    return fnv1a(text.data(), text.size()) | 1;
}

std::uint64_t determinismIdentity() {
    static const std::uint64_t id = [] {
        WorldConfig config;
        config.neutral_saves = true;
        World world(std::make_shared<const UniformGround>(builtinSurface("asphalt")), config);
        const VehicleId car = world.addVehicle(std::make_shared<const VehicleDef>(), Pose{{0.0, 0.0}, 0.3});
        for (int t = 0; t < 240; ++t) {
            DriverInput in;
            in.throttle = t < 150 ? 1.0 : 0.0;
            in.brake = t >= 150 ? 0.6 : 0.0;
            in.steer = std::sin(t * 0.05);
            world.setInput(car, in);
            world.step();
        }
        return world.stateHash();
    }();
    return id;
}

struct RaceGame::Impl {
    MatchDef match;
    std::shared_ptr<const RaceCourse> course;
    std::shared_ptr<CourseCache> courses;
    std::vector<Pose> grid;  ///< seat order, then more spots for joiners
    std::unique_ptr<World> world;
    std::vector<SeatState> seats;
    DriverSet bots;  ///< the bot seats' drivers, state like the World
    struct Slot {
        WorldSnapshot world;
        std::vector<SeatState> seats;
        DriverSet bots;
    };
    std::vector<Slot> slots;
    std::uint32_t desync_at = 0;  ///< 0: none

    Impl(MatchDef m, std::size_t n) : match(std::move(m)), slots(n) {
        if (!match.level || !match.vehicle) throw std::invalid_argument("netplay: a match needs a level and a vehicle");
        if (match.players < 1 || match.seats() > kMaxSeats)
            throw std::invalid_argument("netplay: " + std::to_string(match.seats()) + " seats, 1 to " + std::to_string(kMaxSeats));
        course = match.course ? match.course : computeCourse(*match.level, *match.vehicle);
        courses = std::make_shared<CourseCache>(match.level);
        courses->add(course);
        bots = DriverSet(courses);
        grid = gridPoses(*match.level, course->line, *match.vehicle, match.seats() + kMaxSeats);
        WorldConfig config;
        config.tick_hz = match.tick_hz;
        config.neutral_saves = true;
        world = std::make_unique<World>(match.level, config);
        seats.assign(static_cast<std::size_t>(match.seats()), SeatState{});
    }

    void addCar(int seat, SeatKind kind, const Pose& pose, World::Placement placement) {
        SeatState& s = seats[static_cast<std::size_t>(seat)];
        if (s.car != 0) throw std::logic_error("netplay: seat " + std::to_string(seat + 1) + " already has a car");
        s.car = world->addVehicle(match.vehicle, pose, placement);
        s.kind = kind;
        if (kind == SeatKind::Bot) makeDriver(seat);
        bots.setRivals(world->vehicles());
    }
    void makeDriver(int seat) {
        RaceDriverConfig c;
        c.seed = 1000 + static_cast<std::uint64_t>(seat);
        bots.add(seats[static_cast<std::size_t>(seat)].car, course, c);
    }
    void apply(const SeatEvent& e) {
        const int seat = e.seat;
        if (seat >= static_cast<int>(seats.size())) return;  // checked before it got here
        switch (e.type) {
            // A joiner's place was clear when the host chose it (placeFor),
            // a few frames before the car comes in: a car that has driven
            // onto it since moves the joiner to the nearest free place, the
            // same on every peer (the same World at the same frame).
            case SeatEvent::Type::AddPlayer:
                addCar(seat, SeatKind::Player, Pose{{e.x, e.y}, e.heading}, World::Placement::Nearest);
                break;
            case SeatEvent::Type::AddBot:
                addCar(seat, SeatKind::Bot, Pose{{e.x, e.y}, e.heading}, World::Placement::Nearest);
                break;
            case SeatEvent::Type::ToBot: {
                SeatState& s = seats[static_cast<std::size_t>(seat)];
                if (s.car == 0 || s.kind == SeatKind::Bot) return;
                s.kind = SeatKind::Bot;
                makeDriver(seat);
                bots.setRivals(world->vehicles());
                break;
            }
        }
    }
};

RaceGame::RaceGame(MatchDef match, const std::vector<bool>& starting, std::size_t slots)
    : impl_(std::make_unique<Impl>(std::move(match), slots)) {
    Impl& m = *impl_;
    for (int s = 0; s < m.match.seats(); ++s) {
        const bool bot = s >= m.match.players;
        const bool here = bot || (static_cast<std::size_t>(s) < starting.size() && starting[static_cast<std::size_t>(s)]);
        // A grid spot the match's car does not fit is refused by name (World::addVehicle).
        if (here)
            m.addCar(s, bot ? SeatKind::Bot : SeatKind::Player, m.grid[static_cast<std::size_t>(s)], World::Placement::Exact);
    }
}

RaceGame::RaceGame(MatchDef match, std::size_t slots) : impl_(std::make_unique<Impl>(std::move(match), slots)) {}

RaceGame::~RaceGame() = default;

std::uint32_t RaceGame::tick() const { return static_cast<std::uint32_t>(impl_->world->tick()); }

void RaceGame::step(const FrameInput& in) {
    Impl& m = *impl_;
    for (const SeatEvent& e : in.events) m.apply(e);
    for (std::size_t s = 0; s < m.seats.size(); ++s) {
        const SeatState& seat = m.seats[s];
        if (seat.car != 0 && seat.kind == SeatKind::Player)
            m.world->setInput(seat.car, expand(s < in.seats.size() ? in.seats[s] : WireInput{}));
    }
    // What a bot does is what its driver makes of the state, on every peer alike.
    m.bots.drive(*m.world);
    if (m.desync_at != 0 && m.world->tick() == m.desync_at) {
        const std::vector<VehicleId> cars = m.world->vehicles();
        if (!cars.empty()) m.world->applyImpulse(cars.front(), {0.0, 3000.0});
    }
    m.world->step();
}

void RaceGame::save(std::size_t slot) {
    Impl& m = *impl_;
    Impl::Slot& k = m.slots.at(slot);
    k.world = m.world->saveState();
    k.seats = m.seats;
    k.bots = m.bots;
}

void RaceGame::restore(std::size_t slot) {
    Impl& m = *impl_;
    const Impl::Slot& k = m.slots.at(slot);
    if (k.world.empty()) throw std::logic_error("netplay: restore of an empty slot");
    m.world->restoreState(k.world);
    m.seats = k.seats;
    m.bots = k.bots;
}

std::vector<std::uint8_t> RaceGame::saveBytes() const {
    // The World's state bytes with the race's part as their extension:
    // "TNPG", a version, the seats (kind, car id), the bots (DriverSet bytes).
    const Impl& m = *impl_;
    std::vector<std::uint8_t> ext;
    putU32(ext, kGameMagic);
    ext.push_back(kGameVersion);
    ext.push_back(static_cast<std::uint8_t>(m.seats.size()));
    for (const SeatState& s : m.seats) {
        ext.push_back(static_cast<std::uint8_t>(s.kind));
        putU32(ext, s.car);
    }
    m.bots.saveBytes(ext);
    return m.world->saveStateBytes(ext);
}

void RaceGame::restoreBytes(const std::vector<std::uint8_t>& bytes) {
    Impl& m = *impl_;
    // Everything checked before anything changes: the World's header and
    // checksum, the race's part, the seats' cars in the bytes.
    const std::vector<std::uint8_t> ext = World::stateBytesExtension(bytes.data(), bytes.size());
    ByteReader r{ext};
    if (ext.size() < 4 || r.u32() != kGameMagic) throw std::invalid_argument("netplay game state: the World's bytes carry no race (no TNPG extension)");
    if (r.u8() != kGameVersion) throw std::invalid_argument("netplay game state: another version");
    const std::size_t n = r.u8();
    if (n != m.seats.size())
        throw std::invalid_argument("netplay game state: " + std::to_string(n) + " seats, the match has " + std::to_string(m.seats.size()));
    std::vector<SeatState> seats(n);
    for (SeatState& s : seats) {
        const std::uint8_t kind = r.u8();
        if (kind > 2) throw std::invalid_argument("netplay game state: a seat's kind " + std::to_string(kind));
        s.kind = static_cast<SeatKind>(kind);
        s.car = r.u32();
    }
    const std::vector<World::StateBytesCar> cars = m.world->stateBytesCars(bytes.data(), bytes.size());
    std::size_t bot_seats = 0;
    for (std::size_t i = 0; i < seats.size(); ++i) {
        const SeatState& s = seats[i];
        bool has = false;
        for (const World::StateBytesCar& c : cars) has = has || c.id == s.car;
        if ((s.car != 0) != has || (s.car == 0) != (s.kind == SeatKind::Open))
            throw std::invalid_argument("netplay game state: seat " + std::to_string(i + 1) + "'s car is not in the World's bytes");
        for (std::size_t j = 0; j < i; ++j)
            if (s.car != 0 && seats[j].car == s.car) throw std::invalid_argument("netplay game state: two seats with one car");
        bot_seats += s.kind == SeatKind::Bot;
    }
    // The World, then the drivers (DriverSet checks its part first and leaves both as they were on a refusal).
    m.bots.restoreStateBytes(*m.world, bytes.data(), bytes.size(), ext.data() + r.at, ext.size() - r.at);
    if (m.bots.size() != bot_seats) throw std::invalid_argument("netplay game state: the bots are not the bot seats'");
    m.seats = std::move(seats);
    m.bots.setRivals(m.world->vehicles());
}

std::uint64_t RaceGame::hash() const {
    const Impl& m = *impl_;
    std::uint64_t h = m.world->stateHash();
    for (const SeatState& s : m.seats) {
        const std::uint8_t b[5] = {static_cast<std::uint8_t>(s.kind), static_cast<std::uint8_t>(s.car), static_cast<std::uint8_t>(s.car >> 8),
                                   static_cast<std::uint8_t>(s.car >> 16), static_cast<std::uint8_t>(s.car >> 24)};
        h = fnv1a(b, sizeof b, h);
    }
    return h;
}

bool RaceGame::needsInput(int seat) const {
    const Impl& m = *impl_;
    if (seat < 0 || seat >= static_cast<int>(m.seats.size())) return false;
    const SeatState& s = m.seats[static_cast<std::size_t>(seat)];
    return s.car != 0 && s.kind == SeatKind::Player;
}

const World& RaceGame::world() const { return *impl_->world; }
const MatchDef& RaceGame::match() const { return impl_->match; }
const std::vector<SeatState>& RaceGame::seats() const { return impl_->seats; }

Pose RaceGame::placeFor(int seat) const {
    const Impl& m = *impl_;
    auto clear = [&](const Pose& p) {
        for (VehicleId id : m.world->vehicles()) {
            const Vec2 d = m.world->state(id).position - p.position;
            if (std::hypot(d.x, d.y) < kClearRadius) return false;
        }
        return m.world->overlapsAt(*m.match.vehicle, p).empty();
    };
    const Pose own = m.grid[static_cast<std::size_t>(seat)];
    if (clear(own)) return own;
    for (const Pose& p : m.grid)
        if (clear(p)) return p;
    // Every spot taken: the nearest place the car fits (this side of the walls).
    return m.world->nearestFreePose(*m.match.vehicle, own).value_or(own);
}

bool RaceGame::allFinished() const {
    const Impl& m = *impl_;
    bool any = false;
    for (const SeatState& s : m.seats) {
        if (s.car == 0) continue;
        any = true;
        if (m.world->progress(s.car).laps < m.match.laps) return false;
    }
    return any;
}

void RaceGame::injectDesyncAt(std::uint32_t frame) { impl_->desync_at = frame; }

std::vector<int> RaceGame::checkpointsPassed() const {
    const Impl& m = *impl_;
    std::vector<int> out;
    const int per_lap = static_cast<int>(m.match.level->checkpoints.size());
    for (const SeatState& s : m.seats) {
        if (s.car == 0) {
            out.push_back(-1);
            continue;
        }
        const RaceProgress& p = m.world->progress(s.car);
        out.push_back(p.laps * per_lap + p.next_checkpoint);
    }
    return out;
}

}  // namespace traction::netplay

#include "traction/render/play_session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "traction/race/standings.hpp"
#include "traction/race_driver.hpp"
#include "traction/physics/drivetrain.hpp"
#include "traction/render/play_overlay.hpp"

namespace traction::render {

namespace {

// Gamepad values are kept to hundredths: a tape then changes only when the
// driver does, not with every bit of stick noise.
double quantise(double v) { return std::round(v * 100.0) / 100.0; }

std::string ordinal(int n) {
    const char* suffix = (n % 100 >= 11 && n % 100 <= 13) ? "TH" : n % 10 == 1 ? "ST" : n % 10 == 2 ? "ND" : n % 10 == 3 ? "RD" : "TH";
    return std::to_string(n) + suffix;
}

}  // namespace

struct PlaySession::Impl {
    std::shared_ptr<const LevelDef> level;
    std::shared_ptr<const VehicleDef> vehicle;
    std::shared_ptr<const VehicleDef> opponent_vehicle;
    PlayConfig config;
    std::unique_ptr<World> world;
    VehicleId id = 0;
    struct Opponent {
        VehicleId id = 0;
        int spawn = 0;
        std::unique_ptr<RaceDriver> driver;  // shares the course; its own plan and state
    };
    std::vector<Opponent> opponents;
    std::shared_ptr<const RaceCourse> course;  // the opponents' line and plan, computed once
    std::vector<RaceStanding> standings;
    std::vector<std::uint64_t> lap_start;  // per car, the tick its lap began
    std::vector<RaceMessage> messages;
    std::array<bool, 5> held{};
    AnalogInput analog;
    bool reverse = false;
    int pending_shift = 0;
    double accumulator = 0.0;  // real time not yet simulated, s
    double countdown = 0.0;    // real time before the start, s
    SceneSnapshot previous, current;
    int restarts = 0;
    std::function<void(const SceneSnapshot&)> on_tick;
    std::function<void()> on_restart;

    // The player behind the opponents on the grid (PlayConfig::spawn).
    int playerSpawn() const { return config.spawn + config.opponents; }

    bool racing() const { return config.laps > 0 && !level->checkpoints.empty(); }

    void start() {
        world = std::make_unique<World>(level, WorldConfig{config.tick_hz});
        // The player is the World's first car still (the HUD's, the replay's car 1).
        id = world->addVehicle(vehicle, world->spawnPose(playerSpawn()));
        opponents.clear();
        for (int k = 1; k <= config.opponents; ++k) {
            Opponent o;
            o.spawn = config.spawn + k - 1;
            o.id = world->addVehicle(opponent_vehicle, world->spawnPose(o.spawn));
            RaceDriverConfig dc;
            dc.skill = config.opponent_skill;
            dc.seed = static_cast<std::uint64_t>(k);
            o.driver = std::make_unique<RaceDriver>(course, dc);
            opponents.push_back(std::move(o));
        }
        // Each sees every other car, the player's too.
        const std::vector<VehicleId> all = world->vehicles();
        for (Opponent& o : opponents) o.driver->setRivals(all);
        world->setRecording(true);
        standings.assign(1 + opponents.size(), RaceStanding{});
        standings[0].vehicle = id;
        standings[0].player = true;
        for (std::size_t k = 0; k < opponents.size(); ++k) standings[k + 1].vehicle = opponents[k].id;
        lap_start.assign(standings.size(), 0);
        race_standings.emplace(level, race::StandingsConfig{std::max(0, config.laps)},
                               course ? course->line.points : std::vector<Vec2>{});
        messages.clear();
        if (racing()) messages.push_back({"LAP 1 OF " + std::to_string(config.laps), 0});
        countdown = racing() ? std::max(0.0, config.countdown_s) : 0.0;
        accumulator = 0.0;
        reverse = false;
        pending_shift = 0;
        rank();
        current = captureScene(*world);
        previous = current;
    }

    bool isHeld(Control c) const { return held[static_cast<std::size_t>(c)]; }

    // The selector waits (for a standstill) only while the car rolls at or
    // above the gearbox's select speed; slower, it engages in the next tick.
    Selector selector() const {
        if (!vehicle->transmission.automatic) return Selector::Manual;
        const VehicleState& st = world->state(id);
        const bool engaged = st.gear < 0;
        if (reverse == engaged || std::fabs(st.local_velocity.x) < physics::kSelectSpeed)
            return reverse ? Selector::Reverse : Selector::Drive;
        return reverse ? Selector::ToReverse : Selector::ToDrive;
    }

    DriverInput input() const {
        DriverInput in;
        in.throttle = std::max(isHeld(Control::Throttle) ? 1.0 : 0.0, quantise(analog.throttle));
        in.brake = std::max(isHeld(Control::Brake) ? 1.0 : 0.0, quantise(analog.brake));
        in.handbrake = std::max(isHeld(Control::Handbrake) ? 1.0 : 0.0, quantise(analog.handbrake));
        const double keys = (isHeld(Control::SteerRight) ? 1.0 : 0.0) - (isHeld(Control::SteerLeft) ? 1.0 : 0.0);
        in.steer = keys != 0.0 ? keys : quantise(analog.steer);
        if (vehicle->transmission.automatic) {
            in.reverse = reverse;
            // The other way chosen while still rolling: the gearbox waits for a
            // standstill, so the pedal brakes until it gets there.
            const Selector sel = selector();
            if (sel == Selector::ToDrive || sel == Selector::ToReverse) {
                in.brake = std::max(in.brake, in.throttle);
                in.throttle = 0.0;
            }
        } else {
            in.shift = pending_shift;
        }
        return in;
    }

    // Positions, gaps, wrong way and off track (traction::race): finishers
    // by their time, then by checkpoints passed, then by the distance to
    // the next one.
    std::optional<race::Standings> race_standings;

    void rank() {
        race_standings->update(*world);
        for (RaceStanding& r : standings) {
            const race::CarStanding* c = race_standings->car(r.vehicle);
            if (!c) continue;
            r.position = c->position;
            r.gap_to_leader_s = c->gap_to_leader_s;
            r.wrong_way = c->wrong_way;
            r.off_track = c->off_track;
        }
    }

    void race() {
        const double dt = world->dt();
        for (const WorldEvent& e : world->events()) {
            if (e.kind != WorldEvent::Kind::Lap) continue;
            for (std::size_t k = 0; k < standings.size(); ++k) {
                RaceStanding& r = standings[k];
                if (r.vehicle != e.vehicle) continue;
                r.last_lap_s = static_cast<double>(e.tick - lap_start[k]) * dt;
                const bool best = r.best_lap_s == 0.0 || r.last_lap_s < r.best_lap_s;
                if (best) r.best_lap_s = r.last_lap_s;
                lap_start[k] = e.tick;
                const bool done = config.laps > 0 && e.laps >= config.laps && !r.finished;
                if (done) {
                    r.finished = true;
                    r.finish_time_s = static_cast<double>(e.tick) * dt;
                }
                if (!r.player) continue;
                if (done) {
                    rank();
                    messages.push_back({"FINISHED " + ordinal(r.position) + " IN " + raceClock(r.finish_time_s) +
                                            "   R RESTARTS",
                                        e.tick});
                } else if (!r.finished) {
                    const std::string lap = config.laps > 0 ? "LAP " + std::to_string(e.laps + 1) + " OF " + std::to_string(config.laps)
                                                            : "LAP " + std::to_string(e.laps + 1);
                    messages.push_back({lap + "   LAST " + raceClock(r.last_lap_s) + (best ? "  BEST" : ""), e.tick});
                }
            }
        }
        for (std::size_t k = 0; k < standings.size(); ++k) {
            RaceStanding& r = standings[k];
            const RaceProgress& p = world->progress(r.vehicle);
            r.laps = p.laps;
            r.next_checkpoint = p.next_checkpoint;
            r.lap_time_s = static_cast<double>(world->tick() - lap_start[k]) * dt;
        }
        rank();
    }

    void tick() {
        world->setInput(id, input());
        for (Opponent& o : opponents) world->setInput(o.id, o.driver->drive(*world, o.id));
        world->step();
        pending_shift = 0;  // a shift request lasts one tick
        race();
        previous = std::move(current);
        current = captureScene(*world);
        if (on_tick) on_tick(current);
    }
};

PlaySession::PlaySession(std::shared_ptr<const LevelDef> level, std::shared_ptr<const VehicleDef> vehicle,
                         PlayConfig config)
    : impl_(std::make_unique<Impl>()) {
    if (!level || !vehicle) throw std::invalid_argument("PlaySession: needs a level and a vehicle");
    if (!(config.tick_hz > 0.0)) throw std::invalid_argument("PlaySession: tick_hz must be > 0");
    if (config.opponents < 0) throw std::invalid_argument("PlaySession: opponents must be >= 0");
    if (config.opponents > 0) {
        const int need = config.spawn + 1 + config.opponents;
        if (need > static_cast<int>(level->spawns.size()))
            throw std::invalid_argument("PlaySession: " + std::to_string(config.opponents) + " opponents after spawn " +
                                        std::to_string(config.spawn) + " need " + std::to_string(need) +
                                        " spawns; the level has " + std::to_string(level->spawns.size()));
    }
    if (config.opponents > 0) {
        const VehicleDef& theirs = config.opponent_vehicle ? *config.opponent_vehicle : *vehicle;
        try {
            impl_->course = computeCourse(*level, theirs);
        } catch (const RacingLineError& e) {
            throw std::invalid_argument(std::string("PlaySession: the opponents race the level's racing line, and it gives none: ") +
                                        e.what());
        }
    }
    impl_->level = std::move(level);
    impl_->opponent_vehicle = config.opponent_vehicle ? config.opponent_vehicle : vehicle;
    impl_->vehicle = std::move(vehicle);
    impl_->config = config;
    impl_->start();
}

PlaySession::~PlaySession() = default;

void PlaySession::setHeld(Control control, bool held) { impl_->held[static_cast<std::size_t>(control)] = held; }

void PlaySession::setAnalog(const AnalogInput& analog) {
    impl_->analog = {std::clamp(analog.throttle, 0.0, 1.0), std::clamp(analog.brake, 0.0, 1.0),
                     std::clamp(analog.steer, -1.0, 1.0), std::clamp(analog.handbrake, 0.0, 1.0)};
}

void PlaySession::selectReverse(bool reverse) {
    if (impl_->vehicle->transmission.automatic) impl_->reverse = reverse;
    else impl_->pending_shift = reverse ? -1 : 1;
}

Selector PlaySession::selector() const { return impl_->selector(); }

void PlaySession::restart() {
    impl_->start();
    ++impl_->restarts;
    if (impl_->on_restart) impl_->on_restart();
}

int PlaySession::advance(double seconds) {
    Impl& m = *impl_;
    if (!(seconds > 0.0)) return 0;
    if (m.countdown > 0.0) {
        m.countdown -= seconds;
        if (m.countdown > 0.0) return 0;
        seconds = -m.countdown;  // what is left of this frame's time runs ticks
        m.countdown = 0.0;
        m.messages.push_back({"GO!   LAP 1 OF " + std::to_string(m.config.laps), m.world->tick()});
    }
    const double dt = m.world->dt();
    m.accumulator += seconds;
    int n = 0;
    while (m.accumulator >= dt && n < m.config.max_ticks_per_advance) {
        m.tick();
        m.accumulator -= dt;
        ++n;
    }
    // Behind by more than the cap allows: let the rest go rather than race.
    if (m.accumulator >= dt) m.accumulator = std::fmod(m.accumulator, dt);
    return n;
}

void PlaySession::step() {
    impl_->countdown = 0.0;  // a scripted drive starts at once
    impl_->tick();
}

double PlaySession::countdown() const { return impl_->countdown; }
int PlaySession::playerSpawn() const { return impl_->playerSpawn(); }

double PlaySession::alpha() const { return std::clamp(impl_->accumulator / impl_->world->dt(), 0.0, 1.0); }

SceneSnapshot PlaySession::drawScene() const {
    return interpolateScene(impl_->previous, impl_->current, alpha());
}

const SceneSnapshot& PlaySession::currentScene() const { return impl_->current; }
const World& PlaySession::world() const { return *impl_->world; }
const std::shared_ptr<const LevelDef>& PlaySession::level() const { return impl_->level; }
VehicleId PlaySession::vehicle() const { return impl_->id; }
const std::vector<RaceStanding>& PlaySession::standings() const { return impl_->standings; }
int PlaySession::raceLaps() const { return impl_->config.laps; }

const RaceMessage* PlaySession::message(std::uint64_t within_ticks) const {
    const Impl& m = *impl_;
    if (m.messages.empty()) return nullptr;
    const RaceMessage& last = m.messages.back();
    return m.world->tick() - last.tick <= within_ticks ? &last : nullptr;
}
DriverInput PlaySession::input() const { return impl_->input(); }
std::uint64_t PlaySession::ticks() const { return impl_->world->tick(); }
std::uint64_t PlaySession::stateHash() const { return impl_->world->stateHash(); }
int PlaySession::restarts() const { return impl_->restarts; }

void PlaySession::onTick(std::function<void(const SceneSnapshot&)> f) { impl_->on_tick = std::move(f); }
void PlaySession::onRestart(std::function<void()> f) { impl_->on_restart = std::move(f); }

ReplayDef PlaySession::recordedReplay(const std::string& level_ref, const std::string& vehicle_ref,
                                      const std::string& opponent_ref) const {
    const Impl& m = *impl_;
    ReplayDef r;
    r.level = level_ref;
    r.level_def = m.level;
    r.tick_hz = m.config.tick_hz;
    r.ticks = m.world->tick();
    auto add = [&](VehicleId id, int spawn, const std::string& ref, std::shared_ptr<const VehicleDef> def) {
        ReplayCar car;
        car.vehicle = ref;
        car.spawn = spawn;
        car.inputs = m.world->recordedInputs(id);
        car.def = std::move(def);
        r.cars.push_back(std::move(car));
    };
    add(m.id, m.playerSpawn(), vehicle_ref, m.vehicle);
    for (const Impl::Opponent& o : m.opponents)
        add(o.id, o.spawn, opponent_ref.empty() ? vehicle_ref : opponent_ref, m.opponent_vehicle);
    ReplayExpect e;
    e.state_hash = m.world->stateHash();
    r.expect = e;
    return r;
}

}  // namespace traction::render

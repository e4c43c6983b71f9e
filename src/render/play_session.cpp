#include "traction/render/play_session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace traction::render {

namespace {

// Gamepad values are kept to hundredths: a tape then changes only when the
// driver does, not with every bit of stick noise.
double quantise(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace

struct PlaySession::Impl {
    std::shared_ptr<const LevelDef> level;
    std::shared_ptr<const VehicleDef> vehicle;
    PlayConfig config;
    std::unique_ptr<World> world;
    VehicleId id = 0;
    std::array<bool, 5> held{};
    AnalogInput analog;
    bool reverse = false;
    int pending_shift = 0;
    double accumulator = 0.0;  // real time not yet simulated, s
    SceneSnapshot previous, current;
    int restarts = 0;
    std::function<void(const SceneSnapshot&)> on_tick;
    std::function<void()> on_restart;

    void start() {
        world = std::make_unique<World>(level, WorldConfig{config.tick_hz});
        id = world->addVehicle(vehicle, world->spawnPose(config.spawn));
        world->setRecording(true);
        accumulator = 0.0;
        reverse = false;
        pending_shift = 0;
        current = captureScene(*world);
        previous = current;
    }

    bool isHeld(Control c) const { return held[static_cast<std::size_t>(c)]; }

    DriverInput input() const {
        DriverInput in;
        in.throttle = std::max(isHeld(Control::Throttle) ? 1.0 : 0.0, quantise(analog.throttle));
        in.brake = std::max(isHeld(Control::Brake) ? 1.0 : 0.0, quantise(analog.brake));
        in.handbrake = std::max(isHeld(Control::Handbrake) ? 1.0 : 0.0, quantise(analog.handbrake));
        const double keys = (isHeld(Control::SteerRight) ? 1.0 : 0.0) - (isHeld(Control::SteerLeft) ? 1.0 : 0.0);
        in.steer = keys != 0.0 ? keys : quantise(analog.steer);
        if (vehicle->transmission.automatic) in.reverse = reverse;
        else in.shift = pending_shift;
        return in;
    }

    void tick() {
        world->setInput(id, input());
        world->step();
        pending_shift = 0;  // a shift request lasts one tick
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
    impl_->level = std::move(level);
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

void PlaySession::restart() {
    impl_->start();
    ++impl_->restarts;
    if (impl_->on_restart) impl_->on_restart();
}

int PlaySession::advance(double seconds) {
    Impl& m = *impl_;
    if (!(seconds > 0.0)) return 0;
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

void PlaySession::step() { impl_->tick(); }

double PlaySession::alpha() const { return std::clamp(impl_->accumulator / impl_->world->dt(), 0.0, 1.0); }

SceneSnapshot PlaySession::drawScene() const {
    return interpolateScene(impl_->previous, impl_->current, alpha());
}

const SceneSnapshot& PlaySession::currentScene() const { return impl_->current; }
const World& PlaySession::world() const { return *impl_->world; }
const std::shared_ptr<const LevelDef>& PlaySession::level() const { return impl_->level; }
VehicleId PlaySession::vehicle() const { return impl_->id; }
DriverInput PlaySession::input() const { return impl_->input(); }
std::uint64_t PlaySession::ticks() const { return impl_->world->tick(); }
std::uint64_t PlaySession::stateHash() const { return impl_->world->stateHash(); }
int PlaySession::restarts() const { return impl_->restarts; }

void PlaySession::onTick(std::function<void(const SceneSnapshot&)> f) { impl_->on_tick = std::move(f); }
void PlaySession::onRestart(std::function<void()> f) { impl_->on_restart = std::move(f); }

ReplayDef PlaySession::recordedReplay(const std::string& level_ref, const std::string& vehicle_ref) const {
    const Impl& m = *impl_;
    ReplayDef r;
    r.level = level_ref;
    r.level_def = m.level;
    r.tick_hz = m.config.tick_hz;
    r.ticks = m.world->tick();
    ReplayCar car;
    car.vehicle = vehicle_ref;
    car.spawn = m.config.spawn;
    car.inputs = m.world->recordedInputs(m.id);
    car.def = m.vehicle;
    r.cars.push_back(std::move(car));
    ReplayExpect e;
    e.state_hash = m.world->stateHash();
    r.expect = e;
    return r;
}

}  // namespace traction::render

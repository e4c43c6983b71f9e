#include "match.hpp"

#include "traction/level_io.hpp"
#include "traction/speed_plan.hpp"
#include "traction/vehicle_io.hpp"

namespace netplay {

Match loadMatch() {
    Match m;
    m.level = std::make_shared<const traction::LevelDef>(traction::loadLevel("city"));
    m.car = std::make_shared<const traction::VehicleDef>(traction::loadVehicle("buggy"));
    m.config.neutral_saves = true;
    return m;
}

std::unique_ptr<traction::World> startWorld(const Match& m) {
    auto w = emptyWorld(m);
    for (int p = 0; p < kPlayers; ++p) w->addVehicle(m.car, w->spawnPose(p));
    return w;
}

std::unique_ptr<traction::World> emptyWorld(const Match& m) { return std::make_unique<traction::World>(m.level, m.config); }

traction::RaceDriver makePlayer(const Match& m, int p, const std::vector<traction::VehicleId>& cars) {
    // computeCourse is deterministic, so each process computes its own
    // (~0.15 s) rather than receiving it.
    traction::RaceDriverConfig c;
    c.seed = static_cast<std::uint64_t>(p);
    traction::RaceDriver d(traction::computeCourse(*m.level, *m.car), c);
    d.setRivals(cars);
    return d;
}

}  // namespace netplay

// Example 3: a ground of your own. A game with its own map (tiles, a
// heightfield, a procedural world) gives the World a Ground: what the surface
// and the slope are at any point. Here: a procedural map of 20 m tiles of
// asphalt with patches of ice every third tile, and a 5 % hill rising to the
// north past y = 60 m. The car drives north-east and reports each surface change.
#include <cmath>
#include <cstdio>
#include <memory>

#include "traction/ground.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

class TileGround final : public Ground {
public:
    TileGround() : asphalt_(builtinSurface("asphalt")), ice_(builtinSurface("ice")) {}

    // Called for each tyre every tick: keep it cheap, and return pointers
    // that live as long as the Ground (the World keeps them in its state).
    GroundSample sample(Vec2 p) const override {
        const long tx = static_cast<long>(std::floor(p.x / 20.0));
        const long ty = static_cast<long>(std::floor(p.y / 20.0));
        GroundSample g;
        const bool icy = (tx + 2 * ty) % 3 == 0;
        g.surface = icy ? &ice_ : &asphalt_;
        g.region = static_cast<int>((tx * 7919 + ty) & 0x7fffffff);  // the tile, as the region index
        if (p.y > 60.0) {
            g.grade_rad = std::atan(0.05);
            g.downhill = {0.0, -1.0};  // rising to the north: downhill is south
        }
        return g;
    }

private:
    SurfaceDef asphalt_, ice_;
};

int main() {
    World world(std::make_shared<TileGround>());
    const VehicleId car = world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")),
                                           Pose{{25.0, 5.0}, 0.9});  // on asphalt, heading ~52°: north-east
    DriverInput in;
    in.throttle = 0.7;
    world.setInput(car, in);
    int changes = 0;
    bool climbed = false;
    for (int i = 0; i < 60 * 8; ++i) {
        world.step();
        for (const SurfaceEvent& e : world.surfaceChanges()) {
            ++changes;
            if (e.tyre == 0)  // print the front-left tyre's; each tyre reports its own
                std::printf("t=%5.2f s  front-left tyre: %s -> %s (tile %d)\n", static_cast<double>(e.tick) * world.dt(),
                            e.from->name.c_str(), e.to->name.c_str(), e.region_to);
        }
        climbed = climbed || world.state(car).position.y > 60.0;
    }
    const VehicleState& s = world.state(car);
    std::printf("after 8 s: at (%.1f, %.1f) m, %.1f km/h, %d tyre surface changes%s\n", s.position.x, s.position.y,
                s.speed_mps * 3.6, changes, climbed ? ", on the hill" : "");
    return changes >= 8 && climbed ? 0 : 1;
}

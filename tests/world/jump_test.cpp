// Ramps and jumps, and friction and restitution as data (issue 31, item 4):
// a car off a ramp's lip flies for the ballistic airtime of its rising
// speed, with no tyre on the ground meanwhile, and lands with a load spike;
// in the air it passes over a wall lower than it flies and not over a tall
// one; a flight is state (a rollback and state bytes bring it back); a
// wall's and a car's friction and restitution come from their files.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/flight.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

using test::bundled;

// A kicker of concrete 10 m long (x 0..10), 15° up to the east, a wall
// across the way 12 m past its lip (of `wall_height` m; 0: as tall as any;
// below 0: none, and only a wall far to the south, as a level needs no wall).
std::shared_ptr<const LevelDef> jumpLevel(double wall_height, double angle_deg = 15.0) {
    const std::string text = R"({"format": "traction-level", "version": 1, "name": "Jump", "default_surface": "asphalt",
      "regions": [{"name": "kicker", "surface": "concrete", "rect": {"center": [5, 0], "size": [10, 8]},
                   "ramp": {"angle_deg": )" + std::to_string(angle_deg) + R"(}}],
      "walls": [{"points": )" + std::string(wall_height < 0.0 ? "[[0, -40], [80, -40]]" : "[[22, -10], [22, 10]]") +
                             (wall_height > 0.0 ? R"(, "height": )" + std::to_string(wall_height) : std::string()) + R"(}],
      "spawns": [{"position": [-30, 0]}]})";
    return std::make_shared<const LevelDef>(loadLevelText(text, "jump.json"));
}

struct Jump {
    std::uint64_t launch = 0, land = 0;  ///< the ticks it took off and landed in
    double launch_speed_mps = 0.0;       ///< along the ramp, as it left the lip
    double launch_vz = 0.0;
    double peak_m = 0.0;
    double landing_load_n = 0.0;         ///< the four tyres' load in the tick after landing
    bool hit_wall = false;
    bool loads_zero_in_flight = true, no_surface_in_flight = true;
    double launch_x = 0.0, land_x = 0.0;  ///< the centre's x in those ticks, m
    double x_end = 0.0;
    std::uint64_t hash = 0;
};

Jump fly(std::shared_ptr<const LevelDef> level, double speed) {
    World w(level);
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{-30.0, 0.0}, 0.0});
    w.resetVehicle(car, Pose{{-30.0, 0.0}, 0.0}, Vec2{speed, 0.0});
    Jump j;
    bool was_air = false;
    for (int t = 0; t < 300; ++t) {
        w.step();
        const VehicleState& s = w.state(car);
        for (const ContactEvent& c : w.contactBegins())
            if (c.b.kind == BodyKind::Wall) j.hit_wall = true;
        if (s.airborne && !was_air) {
            j.launch = w.tick();
            j.launch_speed_mps = s.velocity.x;
            j.launch_vz = s.vertical_speed_mps;
            j.launch_x = s.position.x;
        }
        if (s.airborne) {
            j.peak_m = std::max(j.peak_m, s.height_m);
            for (const TyreState& ty : s.tyres) {
                j.loads_zero_in_flight = j.loads_zero_in_flight && (w.tick() == j.launch || ty.load_n == 0.0);
                j.no_surface_in_flight = j.no_surface_in_flight && ty.surface == nullptr;
            }
        }
        if (!s.airborne && was_air) j.land = w.tick(), j.land_x = s.position.x;
        if (j.land && w.tick() == j.land + 1) {
            for (const TyreState& ty : s.tyres) j.landing_load_n += ty.load_n;
        }
        was_air = s.airborne;
    }
    j.x_end = w.state(car).position.x;
    j.hash = w.stateHash();
    return j;
}

TEST(Jumps, TheAirtimeIsTheBallisticOneWithinFivePercent) {
    for (double speed : {15.0, 20.0, 25.0}) {
        SCOPED_TRACE(speed);
        const Jump j = fly(jumpLevel(-1.0), speed);
        ASSERT_GT(j.launch, 0u) << "it took off";
        ASSERT_GT(j.land, j.launch) << "and landed";
        // Rising at its speed along the ramp times tan 15°, it is back down
        // after 2·vz/g (the ballistic formula).
        EXPECT_NEAR(j.launch_vz, j.launch_speed_mps * std::tan(physics::degToRad(15.0)), 1e-9);
        const double airtime = static_cast<double>(j.land - j.launch) / 60.0;
        const double ballistic = 2.0 * j.launch_vz / physics::kGravity;
        EXPECT_NEAR(airtime, ballistic, 0.05 * ballistic) << airtime << " s in the air against " << ballistic;
        EXPECT_NEAR(j.peak_m, j.launch_vz * j.launch_vz / (2 * physics::kGravity), 0.05);
        // It flies the distance its plane speed covers in that time (the
        // drag of the air takes a little of it).
        const double distance = j.land_x - j.launch_x, ballistic_distance = j.launch_speed_mps * ballistic;
        EXPECT_NEAR(distance, ballistic_distance, 0.05 * ballistic_distance)
            << distance << " m flown against " << ballistic_distance;
        EXPECT_TRUE(j.loads_zero_in_flight) << "no tyre carries anything in the air";
        EXPECT_TRUE(j.no_surface_in_flight);
        // The landing: the impact's momentum over the buggy's 0.1 s on top of its weight.
        EXPECT_GT(j.landing_load_n, 2200.0 * physics::kGravity + 0.8 * 2200.0 * j.launch_vz / 0.1);
    }
}

TEST(Jumps, AJumpIsDeterministic) {
    const Jump a = fly(jumpLevel(0.5), 20.0), b = fly(jumpLevel(0.5), 20.0);
    EXPECT_EQ(a.hash, b.hash);
    EXPECT_EQ(a.launch, b.launch);
    EXPECT_EQ(a.land, b.land);
    EXPECT_NE(fly(jumpLevel(0.5), 21.0).hash, a.hash) << "another speed, another flight";
}

TEST(Jumps, InTheAirItPassesOverALowWallAndNotATallOne) {
    // At 20 m/s off 15°: 1.45 m up where the wall is.
    const Jump low = fly(jumpLevel(0.5), 20.0);
    EXPECT_FALSE(low.hit_wall) << "flew over the 0.5 m wall";
    EXPECT_GT(low.x_end, 40.0);
    const Jump tall = fly(jumpLevel(0.0), 20.0);
    EXPECT_TRUE(tall.hit_wall) << "a wall with no height is as tall as any";
    EXPECT_LT(tall.x_end, 22.0);
}

TEST(Jumps, OffTheBackOfARampIsNoFlight) {
    World w(jumpLevel(0.5));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{18.0, 0.0}, physics::kPi});
    w.resetVehicle(car, Pose{{18.0, 0.0}, physics::kPi}, Vec2{-15.0, 0.0});  // westward, down the ramp
    for (int t = 0; t < 120; ++t) {
        w.step();
        EXPECT_FALSE(w.state(car).airborne) << "tick " << w.tick();
    }
}

TEST(Jumps, AFlightIsState) {
    // Saved in the air (default mode: the run that saves is the one compared).
    auto level = jumpLevel(0.5);
    for (bool neutral : {false, true}) {
        SCOPED_TRACE(neutral ? "neutral" : "default");
        WorldConfig c;
        c.neutral_saves = neutral;
        World a(level, c);
        const VehicleId car = a.addVehicle(bundled("buggy"), Pose{{-30.0, 0.0}, 0.0});
        a.resetVehicle(car, Pose{{-30.0, 0.0}, 0.0}, Vec2{20.0, 0.0});
        for (int t = 0; t < 600 && !a.state(car).airborne; ++t) a.step();
        ASSERT_TRUE(a.state(car).airborne) << "it took off";
        for (int t = 0; t < 20; ++t) a.step();
        ASSERT_TRUE(a.state(car).airborne);
        const WorldSnapshot snap = a.saveState();
        const std::vector<std::uint8_t> bytes = a.saveStateBytes();
        auto landing = [&](World& w) {
            for (int t = 0; t < 600 && w.state(car).airborne; ++t) w.step();
            for (int t = 0; t < 30; ++t) w.step();  // and the spike
            return std::make_pair(w.tick(), w.stateHash());
        };
        const auto first = landing(a);
        a.restoreState(snap);
        EXPECT_TRUE(a.state(car).airborne);
        EXPECT_EQ(landing(a), first) << "a rollback lands where the run did";
        World b(level, c);
        b.restoreStateBytes(bytes.data(), bytes.size());
        EXPECT_TRUE(b.state(car).airborne);
        EXPECT_GT(b.state(car).height_m, 0.0);
        EXPECT_EQ(landing(b), first) << "so do the state bytes, in a fresh World";
    }
}

TEST(Jumps, AResetPutsAFlyingCarDown) {
    World w(jumpLevel(0.5));
    const VehicleId car = w.addVehicle(bundled("buggy"), Pose{{-30.0, 0.0}, 0.0});
    w.resetVehicle(car, Pose{{-30.0, 0.0}, 0.0}, Vec2{20.0, 0.0});
    for (int t = 0; t < 600 && !w.state(car).airborne; ++t) w.step();
    ASSERT_TRUE(w.state(car).airborne);
    w.respawnVehicle(car, Pose{{-30.0, 0.0}, 0.0});
    EXPECT_FALSE(w.state(car).airborne);
    EXPECT_EQ(w.state(car).height_m, 0.0);
    w.step();
    EXPECT_FALSE(w.state(car).airborne);
}

TEST(Jumps, ALevelRefusesARampOfNoAngle) {
    try {
        jumpLevel(0.5, 0.0);
        ADD_FAILURE() << "a ramp of 0°";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("/regions/0/ramp/angle_deg"), std::string::npos) << e.what();
    }
    const LevelDef level = *jumpLevel(0.5);
    EXPECT_EQ(loadLevelText(saveLevelText(level), "again.json"), level) << "a ramp and a wall's height go round the writer";
}

// ---- friction and restitution as data ----

// How fast a buggy sent at 10 m/s into a wall comes back off it, m/s.
double bounce(double wall_restitution, double car_restitution) {
    std::string text = R"({"format": "traction-level", "version": 1, "name": "Bounce",
      "walls": [{"points": [[10, -10], [10, 10]])";
    if (wall_restitution >= 0.0) text += R"(, "restitution": )" + std::to_string(wall_restitution);
    text += R"(}], "spawns": [{"position": [0, 0]}]})";
    World w(std::make_shared<const LevelDef>(loadLevelText(text, "bounce.json")));
    auto def = std::make_shared<VehicleDef>(*bundled("buggy"));
    if (car_restitution >= 0.0) def->body.restitution = car_restitution;
    const VehicleId car = w.addVehicle(def, Pose{{0.0, 0.0}, 0.0});
    w.resetVehicle(car, Pose{{0.0, 0.0}, 0.0}, Vec2{10.0, 0.0});
    double back = 0.0;
    for (int t = 0; t < 90; ++t) {
        w.step();
        back = std::max(back, -w.state(car).velocity.x);
    }
    return back;
}

TEST(Materials, AWallsAndACarsRestitutionComeFromTheirFiles) {
    const double plain = bounce(-1.0, -1.0);  // the defaults: the wall's 0, the car's 0.1
    EXPECT_LT(plain, 1.0) << "restitution 0.1 of 10 m/s at most (Box2D takes the larger), less what the tyres take";
    EXPECT_EQ(bounce(0.0, -1.0), plain) << "the default is today's";
    EXPECT_GT(bounce(0.8, -1.0), 6.0) << "a bouncy wall";
    EXPECT_GT(bounce(-1.0, 0.8), 6.0) << "a bouncy car";
    EXPECT_NEAR(bounce(0.0, 0.0), 0.0, 0.3) << "neither: it stays at the wall";
}

TEST(Materials, OutOfRangeValuesAreRefusedByName) {
    try {
        loadLevelText(R"({"format": "traction-level", "version": 1, "walls": [{"points": [[0, 0], [5, 0]], "friction": -1}],
                         "spawns": [{"position": [0, 5]}]})", "w.json");
        ADD_FAILURE() << "a friction of -1";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("/walls/0/friction"), std::string::npos) << e.what();
    }
    VehicleDef v = *bundled("buggy");
    v.body.restitution = 1.5;
    EXPECT_THROW(validateVehicle(v, "bouncy"), LoadError);
}

}  // namespace
}  // namespace traction

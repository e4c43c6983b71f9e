// Surface particles (issue 31, item 6): dust, spray, snow and mud thrown by
// tyres that slip or roll fast, drawn in the game look only; a function of
// the scene alone, so a frame drawn again after others (a rollback) is the
// same, and bounded by the cars' tyres.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/render/image.hpp"
#include "traction/render/particles.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::render {
namespace {

// A flat pad of one built-in surface, a wall far to the south.
std::shared_ptr<const LevelDef> pad(const std::string& surface) {
    const std::string text = R"({"format": "traction-level", "version": 1, "name": "Pad", "default_surface": ")" +
                             surface + R"(", "walls": [{"points": [[-100, -60], [100, -60]]}],
      "spawns": [{"position": [0, 0]}]})";
    return std::make_shared<const LevelDef>(loadLevelText(text, "pad.json"));
}

// The scene after a buggy pulled away at full throttle for `ticks` ticks.
SceneSnapshot pullAway(const std::shared_ptr<const LevelDef>& level, int ticks) {
    World world(level);
    const VehicleId car = world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), world.spawnPose(0));
    DriverInput in;
    in.throttle = 1.0;
    for (int t = 0; t < ticks; ++t) {
        world.setInput(car, in);
        world.step();
    }
    return captureScene(world);
}

SceneOptions small(Look look, bool particles) {
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    o.look = look;
    o.particles = particles;
    o.follow_view_height_m = 30.0;
    return o;
}

Image frameOf(const std::shared_ptr<const LevelDef>& level, const SceneSnapshot& scene, Look look, bool particles) {
    SceneRenderer r(level, small(look, particles));
    r.draw(scene, CameraMode::Follow, 0);
    return r.frame().image();
}

struct Change {
    int pixels = 0;           // pixels that differ
    int lighter = 0, darker = 0;  // of them, lighter or darker (r+g+b) with the particles
};
Change compare(const Image& without, const Image& with) {
    Change c;
    for (int y = 0; y < with.height; ++y)
        for (int x = 0; x < with.width; ++x) {
            const Rgb a = without.at(x, y), b = with.at(x, y);
            if (a == b) continue;
            ++c.pixels;
            const int d = (b.r + b.g + b.b) - (a.r + a.g + a.b);
            c.lighter += d > 0 ? 1 : 0;
            c.darker += d < 0 ? 1 : 0;
        }
    return c;
}

TEST(SurfaceParticles, EachSurfaceThrowsItsOwn) {
    EXPECT_EQ(particleStyle("dirt")->kind, ParticleKind::Dust);
    EXPECT_EQ(particleStyle("gravel")->kind, ParticleKind::Dust);
    EXPECT_EQ(particleStyle("wet_asphalt")->kind, ParticleKind::Spray);
    EXPECT_EQ(particleStyle("wet_concrete")->kind, ParticleKind::Spray);
    EXPECT_EQ(particleStyle("snow")->kind, ParticleKind::Snow);
    EXPECT_EQ(particleStyle("powder")->kind, ParticleKind::Snow);
    EXPECT_EQ(particleStyle("mud")->kind, ParticleKind::Mud);
    EXPECT_EQ(particleStyle("wet_dirt")->kind, ParticleKind::Mud);
    for (const char* none : {"asphalt", "concrete", "cobblestone", "ice", "grass", ""})
        EXPECT_EQ(particleStyle(none), nullptr) << none;
}

TEST(SurfaceParticles, IntensityIsOneWhileSlippingElseBySpeed) {
    const ParticleStyle& dust = *particleStyle("dirt");  // from 6 m/s to 22 m/s
    EXPECT_EQ(particleIntensity(dust, true, 0.0), 1.0);
    EXPECT_EQ(particleIntensity(dust, false, 5.0), 0.0);
    EXPECT_DOUBLE_EQ(particleIntensity(dust, false, 14.0), 0.5);
    EXPECT_DOUBLE_EQ(particleIntensity(dust, false, -14.0), 0.5) << "backing as fast throws as much";
    EXPECT_EQ(particleIntensity(dust, false, 40.0), 1.0);
}

TEST(SurfaceParticles, TheCountIsBoundedAndNoneFlyFromACarInTheAir) {
    // 64 cars with every tyre slipping on dirt: every throw shows (10 a tyre).
    SceneSnapshot scene;
    scene.time_s = 3.0;
    CarSnapshot car;
    car.velocity = {10.0, 0.0};
    car.speed_mps = 10.0;
    for (TyreSnapshot& t : car.tyres) t.surface = "dirt", t.skidding = true;
    for (int i = 0; i < 64; ++i) {
        car.position = {5.0 * i, 0.0};
        for (TyreSnapshot& t : car.tyres) t.position = car.position;
        scene.cars.push_back(car);
    }
    std::vector<Particle> out;
    surfaceParticles(scene, out);
    EXPECT_EQ(out.size(), 64u * 4u * static_cast<unsigned>(particleStyle("dirt")->per_tyre));
    EXPECT_LE(out.size(), kMaxParticles);
    // Thrown back from where the tyres were (the cars go east): none ahead of its tyre.
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double tyre_x = 5.0 * static_cast<double>(i / 40);
        EXPECT_LT(out[i].position.x, tyre_x + 0.01) << i;
    }
    for (CarSnapshot& c : scene.cars) c.height_m = 0.5;
    surfaceParticles(scene, out);
    EXPECT_TRUE(out.empty()) << "in the air no tyre touches the dirt";
    // Rolling slowly, not slipping: none.
    for (CarSnapshot& c : scene.cars) {
        c.height_m = 0.0;
        c.speed_mps = 3.0;
        for (TyreSnapshot& t : c.tyres) t.skidding = false;
    }
    surfaceParticles(scene, out);
    EXPECT_TRUE(out.empty());
}

// The pixels: a buggy spinning its wheels away on snow throws white flakes
// behind it, on mud dark clods; on dry asphalt nothing; the flat look draws
// none anywhere, so the tests' and plots' pixels stay as they were.
TEST(SurfaceParticles, SnowSpraysWhiteMudDarkAndTheFlatLookDrawsNone) {
    struct Case {
        const char* surface;
        int lighter;  // +1: the particles are lighter than the ground, -1 darker, 0: none
    } cases[] = {{"snow", +1}, {"mud", -1}, {"asphalt", 0}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.surface);
        const auto level = pad(c.surface);
        const SceneSnapshot scene = pullAway(level, 40);
        const CarSnapshot& car = scene.cars[0];
        bool slipping = false;
        for (const TyreSnapshot& t : car.tyres) slipping = slipping || t.skidding;
        EXPECT_EQ(car.tyres[0].surface, c.surface);
        const Change game = compare(frameOf(level, scene, Look::Game, false), frameOf(level, scene, Look::Game, true));
        const Change flat = compare(frameOf(level, scene, Look::Flat, false), frameOf(level, scene, Look::Flat, true));
        EXPECT_EQ(flat.pixels, 0) << "the flat look draws no particles";
        if (c.lighter == 0) {
            EXPECT_EQ(game.pixels, 0);
            continue;
        }
        ASSERT_TRUE(slipping || car.speed_mps > 5.0) << "the buggy spins its wheels or goes fast";
        EXPECT_GT(game.pixels, 40) << "particles behind the car";
        // Snow's flakes are lighter than the snow (their rims a shade
        // darker); mud's clods darker through and through.
        if (c.lighter > 0) EXPECT_GT(game.lighter, 20) << "snow: white flakes";
        else EXPECT_EQ(game.lighter, 0) << "mud: dark clods";
    }
}

// A frame drawn again after later ones (a rollback to its tick, or a frame
// drawn twice) shows the same particles, by another renderer too; the next
// tick's differ (they fly).
TEST(SurfaceParticles, AFrameDrawnAgainAfterOthersIsTheSame) {
    const auto level = pad("gravel");
    const SceneSnapshot at = pullAway(level, 50), later = pullAway(level, 58), next = pullAway(level, 51);
    SceneRenderer r(level, small(Look::Game, true));
    r.draw(at, CameraMode::Follow, 0);
    const Image first = r.frame().image();
    r.draw(later, CameraMode::Follow, 0);
    r.draw(at, CameraMode::Follow, 0);
    EXPECT_EQ(compare(first, r.frame().image()).pixels, 0);
    EXPECT_EQ(compare(first, frameOf(level, at, Look::Game, true)).pixels, 0);
    std::vector<Particle> a, b;
    surfaceParticles(at, a);
    surfaceParticles(next, b);
    ASSERT_FALSE(a.empty());
    ASSERT_FALSE(b.empty());
    EXPECT_FALSE(a.front().position == b.front().position);
}

}  // namespace
}  // namespace traction::render

#include "traction/render/particles.hpp"

#include <algorithm>
#include <cmath>

#include "game_look.hpp"
#include "traction/physics/constants.hpp"

namespace traction::render {

namespace {

// The styles: fine pale dust that billows (dirt, gravel); a short fan of
// grey-white spray (standing water); snow thrown in bright flakes; and mud
// in dark clods that fly further and do not spread.
constexpr ParticleStyle kDust{ParticleKind::Dust, {196, 172, 132}, 120, 0.35, 1.6, 1.2, 10, 2.5, 6.0, 22.0};
constexpr ParticleStyle kSpray{ParticleKind::Spray, {200, 210, 224}, 110, 0.25, 0.9, 0.5, 8, 4.0, 8.0, 25.0};
constexpr ParticleStyle kSnow{ParticleKind::Snow, {246, 249, 253}, 220, 0.25, 0.8, 0.8, 10, 3.0, 5.0, 20.0};
constexpr ParticleStyle kMud{ParticleKind::Mud, {62, 46, 32}, 230, 0.16, 0.30, 0.55, 8, 5.5, 6.0, 22.0};

static_assert(kDust.per_tyre <= kMaxParticlesPerTyre && kSpray.per_tyre <= kMaxParticlesPerTyre &&
              kSnow.per_tyre <= kMaxParticlesPerTyre && kMud.per_tyre <= kMaxParticlesPerTyre);

// How far either side of straight back a particle is thrown, rad (±46°).
constexpr double kThrowFan = 1.6;
// Particles slow as they fly: at the end of its life one has gone this share
// of the way it would at its first speed.
constexpr double kThrowKept = 0.5;
// Below this, a car's velocity gives no direction: its heading does, m/s.
constexpr double kStill = 0.1;
// One seed per kind, so dust and snow behind one tyre do not match.
constexpr std::uint32_t kSeed = 0x51u;

}  // namespace

const ParticleStyle* particleStyle(const std::string& surface_name) {
    switch (surfaceLook(surface_name)) {
        case SurfaceLook::Dirt:
        case SurfaceLook::Gravel: return &kDust;
        case SurfaceLook::WetAsphalt: return &kSpray;
        case SurfaceLook::Snow:
        case SurfaceLook::Powder:
        case SurfaceLook::Slush: return &kSnow;
        case SurfaceLook::Mud:
        case SurfaceLook::WetDirt: return &kMud;
        default: return nullptr;
    }
}

double particleIntensity(const ParticleStyle& style, bool slipping, double speed_mps) {
    if (slipping) return 1.0;
    const double span = style.full_speed_mps - style.start_speed_mps;
    return std::clamp((std::fabs(speed_mps) - style.start_speed_mps) / span, 0.0, 1.0);
}

void surfaceParticles(const SceneSnapshot& scene, std::vector<Particle>& out) {
    out.clear();
    const double now = scene.time_s;
    for (std::size_t i = 0; i < scene.cars.size(); ++i) {
        const CarSnapshot& car = scene.cars[i];
        if (car.height_m > 0.0) continue;  // in the air: no tyre touches anything
        // The way the car goes over the ground (its heading when it stands).
        Vec2 v = car.velocity;
        if (v.length() < kStill) v = Vec2{std::cos(car.heading_rad), std::sin(car.heading_rad)} * car.speed_mps;
        const double v_len = v.length();
        const double back = v_len < kStill ? car.heading_rad + physics::kPi : std::atan2(-v.y, -v.x);
        for (std::size_t k = 0; k < 4; ++k) {
            const TyreSnapshot& t = car.tyres[k];
            const ParticleStyle* style = particleStyle(t.surface);
            if (!style) continue;
            const double intensity = particleIntensity(*style, t.skidding, car.speed_mps);
            if (intensity <= 0.0) continue;
            // Throws every `interval` s from time 0; the newest is throw n0.
            const double interval = style->life_s / style->per_tyre;
            const auto n0 = static_cast<std::int64_t>(std::floor(now / interval));
            const auto who = static_cast<std::int32_t>(i * 4 + k);
            for (int j = 0; j < style->per_tyre; ++j) {
                const std::int64_t n = n0 - j;
                if (n < 0) break;  // before the run began
                const double age = now - static_cast<double>(n) * interval;
                if (age < 0.0 || age >= style->life_s) continue;
                const std::uint32_t h = latticeHash(static_cast<std::int32_t>(n), who,
                                                    kSeed + static_cast<std::uint32_t>(style->kind));
                if (unitOfHash(h) >= intensity) continue;  // this throw shows at this intensity or not
                if (out.size() >= kMaxParticles) return;
                const double u1 = unitOfHash(h * 0x9e3779b9u), u2 = unitOfHash(h * 0x85ebca6bu),
                             u3 = unitOfHash(h * 0xc2b2ae35u);
                const double life = age / style->life_s;
                // Thrown where the tyre was `age` ago (the car went on at v
                // since), then flown back and out, slowing.
                const double dir = back + (u1 - 0.5) * kThrowFan;
                const double flown = style->throw_mps * (0.5 + u2) * age * (1.0 - (1.0 - kThrowKept) * life);
                Particle p;
                p.position = t.position - v * age + Vec2{std::cos(dir), std::sin(dir)} * flown;
                p.radius_m = (style->start_radius_m + (style->end_radius_m - style->start_radius_m) * life) *
                             (0.7 + 0.6 * u3);
                p.color = style->color;
                p.alpha = static_cast<std::uint8_t>(
                    std::clamp(std::lround(style->alpha * (1.0 - life) * (0.6 + 0.4 * u1)), 1L, 255L));
                p.kind = style->kind;
                out.push_back(p);
            }
        }
    }
}

}  // namespace traction::render

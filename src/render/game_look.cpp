#include "game_look.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "canvas_impl.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// ---- noise: integer hashes of a lattice, smoothly interpolated -----------

std::uint32_t hash(std::int32_t x, std::int32_t y, std::uint32_t seed) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                      seed * 0xcb1ab31fu;
    h ^= h >> 13;
    h *= 0x85ebca6bu;
    h ^= h >> 16;
    return h;
}

// A hash as a number in [0, 1).
double unit(std::uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }

// Value noise in [0, 1) at lattice spacing `cell` m.
double valueNoise(Vec2 p, double cell, std::uint32_t seed) {
    const double x = p.x / cell, y = p.y / cell;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
    const double tx = x - fx, ty = y - fy;
    const double sx = tx * tx * (3.0 - 2.0 * tx), sy = ty * ty * (3.0 - 2.0 * ty);
    const double a = unit(hash(ix, iy, seed)), b = unit(hash(ix + 1, iy, seed));
    const double c = unit(hash(ix, iy + 1, seed)), d = unit(hash(ix + 1, iy + 1, seed));
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

// Two octaves of it: soft patches with some detail.
double patches(Vec2 p, double cell, std::uint32_t seed) {
    return 0.65 * valueNoise(p, cell, seed) + 0.35 * valueNoise(p, 0.37 * cell, seed + 7);
}

// Grain: a fresh value each `cell` m (the finest detail), in [0, 1).
double grain(Vec2 p, double cell, std::uint32_t seed) {
    return unit(hash(static_cast<std::int32_t>(std::floor(p.x / cell)), static_cast<std::int32_t>(std::floor(p.y / cell)),
                     seed));
}

// The finest detail drawn: below a pixel it would only shimmer, so it is
// never smaller than what a pixel covers.
double fine(double cell, double pixels_per_metre) { return std::max(cell, 1.0 / pixels_per_metre); }

std::uint8_t channel(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

Rgb scaled(Rgb c, double f) { return {channel(c.r * f), channel(c.g * f), channel(c.b * f)}; }

Rgb mixed(Rgb a, Rgb b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    return {channel(a.r + (b.r - a.r) * t), channel(a.g + (b.g - a.g) * t), channel(a.b + (b.b - a.b) * t)};
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

SurfaceLook surfaceLook(const std::string& n) {
    const bool wet = contains(n, "wet");
    if (contains(n, "asphalt") || contains(n, "tarmac")) return wet ? SurfaceLook::WetAsphalt : SurfaceLook::Asphalt;
    if (contains(n, "concrete")) return wet ? SurfaceLook::WetAsphalt : SurfaceLook::Concrete;
    if (contains(n, "cobble") || contains(n, "sett")) return SurfaceLook::Cobbles;
    if (contains(n, "mud")) return SurfaceLook::Mud;
    if (contains(n, "dirt") || contains(n, "sand") || contains(n, "earth")) return wet ? SurfaceLook::WetDirt : SurfaceLook::Dirt;
    if (contains(n, "gravel")) return SurfaceLook::Gravel;
    if (contains(n, "grass")) return SurfaceLook::Grass;
    if (contains(n, "powder")) return SurfaceLook::Powder;
    if (contains(n, "slush")) return SurfaceLook::Slush;
    if (contains(n, "snow")) return SurfaceLook::Snow;
    if (contains(n, "ice")) return SurfaceLook::Ice;
    return SurfaceLook::Plain;
}

Rgb texturedColour(SurfaceLook look, Rgb base, Vec2 p, double ppm) {
    const double g = grain(p, fine(0.12, ppm), 1) - 0.5;  // -0.5 .. 0.5
    switch (look) {
        case SurfaceLook::Asphalt: {
            // Grain, and wide patches of patched and worn tarmac.
            const double f = 1.0 + 0.16 * g + 0.10 * (patches(p, 6.0, 2) - 0.5);
            return scaled(base, f);
        }
        case SurfaceLook::WetAsphalt: {
            // Darker, with the sky's sheen where the water stands.
            const double sheen = std::max(0.0, patches(p, 5.0, 3) - 0.55) * 2.2;
            Rgb c = scaled(base, 0.95 + 0.08 * g);
            return mixed(c, Rgb{150, 165, 190}, 0.55 * sheen * sheen);
        }
        case SurfaceLook::Concrete: {
            // Slabs 4 m square, each a shade of its own, dark joints.
            const double u = p.x / 4.0, v = p.y / 4.0;
            const double ju = std::fabs(u - std::round(u)) * 4.0, jv = std::fabs(v - std::round(v)) * 4.0;
            const double joint = std::min(ju, jv) < std::max(0.06, 0.6 / ppm) ? 0.78 : 1.0;
            const double slab = unit(hash(static_cast<std::int32_t>(std::floor(u)), static_cast<std::int32_t>(std::floor(v)), 4));
            return scaled(base, joint * (0.95 + 0.08 * slab + 0.08 * g));
        }
        case SurfaceLook::Cobbles: {
            // Setts of 0.6 m × 0.4 m in running bond, each its own shade, dark gaps.
            const double row = std::floor(p.y / 0.4);
            const double shift = std::fmod(row, 2.0) * 0.3;
            const double col = std::floor((p.x + shift) / 0.6);
            const double fx = (p.x + shift) / 0.6 - col, fy = p.y / 0.4 - row;
            const double edge = std::min({fx, 1.0 - fx, fy, 1.0 - fy});
            if (ppm < 4.0) return scaled(base, 0.92 + 0.1 * g);  // too far out to see a stone
            const double stone = unit(hash(static_cast<std::int32_t>(col), static_cast<std::int32_t>(row), 5));
            const double f = edge < 0.08 ? 0.62 : 0.9 + 0.22 * stone + 0.06 * g;
            return scaled(base, f);
        }
        case SurfaceLook::Dirt: {
            const double f = 1.0 + 0.22 * (patches(p, 2.2, 6) - 0.5) + 0.14 * g;
            return scaled(base, f);
        }
        case SurfaceLook::WetDirt: {
            const double puddle = std::max(0.0, patches(p, 3.0, 7) - 0.6) * 2.5;
            return mixed(scaled(base, 0.95 + 0.2 * (patches(p, 1.6, 8) - 0.5) + 0.1 * g), Rgb{70, 58, 48}, puddle);
        }
        case SurfaceLook::Mud: {
            // Churned: ruts and clods, dark wet hollows with a glint.
            const double churn = patches(p, 1.4, 9);
            const double hollow = std::max(0.0, patches(p, 4.0, 10) - 0.55) * 2.2;
            Rgb c = scaled(base, 0.85 + 0.35 * churn + 0.12 * g);
            c = mixed(c, Rgb{40, 32, 24}, 0.6 * hollow);
            if (hollow > 0.3 && grain(p, fine(0.3, ppm), 11) > 0.93) c = mixed(c, Rgb{160, 150, 130}, 0.5);
            return c;
        }
        case SurfaceLook::Gravel: {
            // Stones of a few centimetres: speckles light and dark.
            const double s = grain(p, fine(0.08, ppm), 12);
            const double f = s > 0.82 ? 1.22 : s < 0.18 ? 0.72 : 0.95 + 0.1 * (s - 0.5);
            return scaled(base, f * (1.0 + 0.06 * (patches(p, 3.0, 13) - 0.5)));
        }
        case SurfaceLook::Grass: {
            // Blades (fine, the green channel most), mown bands, darker tufts.
            const double blade = grain(p, fine(0.08, ppm), 14) - 0.5;
            const double band = 0.05 * std::sin(p.x * 0.6 + 1.3 * valueNoise(p, 8.0, 15));
            const double tuft = patches(p, 2.5, 16) - 0.5;
            const double f = 1.0 + 0.18 * blade + band + 0.16 * tuft;
            return {channel(base.r * (f - 0.05 * blade)), channel(base.g * (f + 0.08 * blade)), channel(base.b * f)};
        }
        case SurfaceLook::Snow: {
            // Packed: faint tracks along x, and soft unevenness.
            const double tracks = 0.015 * std::sin(p.y * 2.4 + 3.0 * valueNoise(p, 6.0, 17));
            return scaled(base, 1.0 + 0.05 * (patches(p, 3.0, 18) - 0.5) + 0.04 * g + tracks);
        }
        case SurfaceLook::Powder: {
            // Drifts: blue shadows in the hollows, sparkle on the crests.
            const double drift = patches(p, 4.0, 19);
            Rgb c = mixed(base, Rgb{196, 208, 232}, std::max(0.0, 0.55 - drift) * 1.2);
            if (drift > 0.6 && grain(p, fine(0.1, ppm), 20) > 0.96) c = Rgb{255, 255, 255};
            return c;
        }
        case SurfaceLook::Slush: {
            const double dirt = std::max(0.0, patches(p, 1.2, 21) - 0.5) * 1.6;
            return mixed(scaled(base, 1.0 + 0.1 * g), Rgb{120, 108, 96}, dirt);
        }
        case SurfaceLook::Ice: {
            // Streaks along the wind (stretched noise), cracks, a sheen band.
            const Vec2 stretched{p.x / 6.0, p.y / 0.8};
            const double streak = valueNoise(stretched, 1.0, 22) - 0.5;
            const double crack = std::fabs(valueNoise(p, 2.5, 23) - 0.5);
            const double sheen = std::pow(std::max(0.0, std::sin((p.x + p.y) * 0.09)), 12.0);
            Rgb c = scaled(base, 1.0 + 0.1 * streak + 0.03 * g);
            if (crack < std::max(0.012, 0.25 / ppm * 0.1)) c = mixed(c, Rgb{245, 250, 255}, 0.7);
            return mixed(c, Rgb{240, 248, 255}, 0.45 * sheen);
        }
        case SurfaceLook::Plain: break;
    }
    return scaled(base, 1.0 + 0.08 * g);
}

void textureGround(Canvas& canvas, const LevelGround& ground, const View& view, RectI area) {
    Canvas::Impl& impl = canvas.impl();
    impl.flush();  // what was queued is on the surface before it is read
    SDL_Surface* s = impl.surface;
    const int x0 = std::max(0, area.x), y0 = std::max(0, area.y);
    const int x1 = std::min(canvas.width(), area.x + area.w), y1 = std::min(canvas.height(), area.y + area.h);
    if (SDL_MUSTLOCK(s)) SDL_LockSurface(s);
    // Surface looks decided once a surface, not once a pixel.
    const std::vector<SurfaceDef>& table = ground.surfaces();
    std::vector<SurfaceLook> looks;
    looks.reserve(table.size());
    for (const SurfaceDef& d : table) looks.push_back(surfaceLook(d.name));
    for (int y = y0; y < y1; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(s->pixels) + y * s->pitch);
        for (int x = x0; x < x1; ++x) {
            const Vec2 w = view.toWorld(x + 0.5, y + 0.5);
            const SurfaceDef* sd = ground.sample(w).surface;
            const Rgb base = sd->color;
            const std::uint32_t flat = (std::uint32_t{base.r} << 16) | (std::uint32_t{base.g} << 8) | base.b;
            if ((row[x] & 0xffffffu) != flat) continue;  // not bare ground here
            const auto k = static_cast<std::size_t>(sd - table.data());
            const Rgb c = texturedColour(k < looks.size() ? looks[k] : SurfaceLook::Plain, base, w, view.pixels_per_metre);
            row[x] = (row[x] & 0xff000000u) | (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
        }
    }
    if (SDL_MUSTLOCK(s)) SDL_UnlockSurface(s);
}

void blitTurned(const Canvas& source, const View& source_view, Canvas& target, const View& view, Rgb outside) {
    Canvas::Impl &from = source.impl(), &to = target.impl();
    from.flush();
    to.flush();
    SDL_Surface *s = from.surface, *t = to.surface;
    const std::uint32_t fill = (std::uint32_t{outside.r} << 16) | (std::uint32_t{outside.g} << 8) | outside.b;
    const double k = source_view.pixels_per_metre;
    // A frame pixel's world point, then its cache pixel: both affine, so a
    // step right or down moves the cache position by a fixed amount.
    auto cacheAt = [&](double px, double py) {
        const Vec2 w = view.toWorld(px, py);
        return Vec2{(w.x - source_view.top_left.x) * k, (source_view.top_left.y - w.y) * k};
    };
    const Vec2 o = cacheAt(0.5, 0.5), dx = cacheAt(1.5, 0.5) - o, dy = cacheAt(0.5, 1.5) - o;
    for (int y = 0; y < t->h; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(t->pixels) + y * t->pitch);
        Vec2 p = o + dy * static_cast<double>(y);
        for (int x = 0; x < t->w; ++x, p = p + dx) {
            const auto cx = static_cast<int>(std::floor(p.x)), cy = static_cast<int>(std::floor(p.y));
            row[x] = cx < 0 || cy < 0 || cx >= s->w || cy >= s->h
                         ? fill
                         : reinterpret_cast<const std::uint32_t*>(static_cast<const std::uint8_t*>(s->pixels) +
                                                                  cy * s->pitch)[cx];
        }
    }
}

void drawBarrier(Canvas& canvas, const std::vector<Vec2>& points, bool loop, double width_m, const View& view,
                 float min_px) {
    const float w = std::max(min_px, view.toPixels(width_m));
    std::vector<PointF> screen;
    screen.reserve(points.size());
    for (const Vec2& p : points) screen.push_back(view.toScreen(p));
    canvas.polyline(screen, w + 2.0f, Rgba{40, 36, 36}, loop);
    // Stripes along the wall, 2 m each, counted on from its start.
    constexpr double kStripe = 2.0;
    double along = 0.0;
    const std::size_t n = points.size();
    for (std::size_t i = 0; i + 1 < n + (loop ? 1 : 0); ++i) {
        const Vec2 a = points[i], b = points[(i + 1) % n];
        const double len = (b - a).length();
        if (!(len > 0.0)) continue;
        const Vec2 u = (b - a) * (1.0 / len);
        for (double d = 0.0; d < len;) {
            const double k = std::floor((along + d) / kStripe);
            const double next = std::min(len, (k + 1.0) * kStripe - along);
            const bool red = static_cast<long>(k) % 2 == 0;
            canvas.line(view.toScreen(a + u * d), view.toScreen(a + u * next), w,
                        red ? Rgba{200, 40, 36} : Rgba{236, 236, 232});
            d = next + 1e-9;
        }
        along += len;
    }
}

void textureBlocks(Canvas& canvas, Rgb block, bool forest, bool snowy, const View& view, RectI area) {
    Canvas::Impl& impl = canvas.impl();
    impl.flush();
    SDL_Surface* s = impl.surface;
    const std::uint32_t flat = (std::uint32_t{block.r} << 16) | (std::uint32_t{block.g} << 8) | block.b;
    const int x0 = std::max(0, area.x), y0 = std::max(0, area.y);
    const int x1 = std::min(canvas.width(), area.x + area.w), y1 = std::min(canvas.height(), area.y + area.h);
    const double ppm = view.pixels_per_metre;
    if (SDL_MUSTLOCK(s)) SDL_LockSurface(s);
    for (int y = y0; y < y1; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(s->pixels) + y * s->pitch);
        for (int x = x0; x < x1; ++x) {
            if ((row[x] & 0xffffffu) != flat) continue;
            const Vec2 p = view.toWorld(x + 0.5, y + 0.5);
            Rgb c;
            if (forest) {
                // Trees: one in each 4 m cell, jittered, a crown of 1.5 to
                // 2.6 m, the taller over the shorter; each lit from the
                // north-west, dark forest floor between.
                constexpr double kCell = 4.0;
                const auto cx = static_cast<std::int32_t>(std::floor(p.x / kCell));
                const auto cy = static_cast<std::int32_t>(std::floor(p.y / kCell));
                double best = -1.0, shade = 0.0, tone = 0.0;
                for (std::int32_t j = cy - 1; j <= cy + 1; ++j)
                    for (std::int32_t i = cx - 1; i <= cx + 1; ++i) {
                        const std::uint32_t h = hash(i, j, 30);
                        const Vec2 at{(i + 0.15 + 0.7 * unit(h)) * kCell, (j + 0.15 + 0.7 * unit(h * 0x9e3779b9u)) * kCell};
                        const double r = 1.5 + 1.1 * unit(h * 0x85ebca6bu);
                        const Vec2 d = p - at;
                        const double q = d.length() / r;
                        if (q >= 1.0 || r <= best) continue;
                        best = r;
                        shade = (-d.x + d.y) / (1.4142 * r);  // +1 towards the sun
                        tone = unit(h * 0xc2b2ae35u);
                        if (q > 0.85) shade -= 0.6;  // the crown's rim
                    }
                if (best < 0.0) {
                    c = Rgb{20, 34, 20};
                } else {
                    const double leaf = grain(p, fine(0.3, ppm), 31) - 0.5;
                    const Rgb green = mixed(Rgb{40, 92, 38}, Rgb{70, 110, 44}, tone);
                    c = scaled(green, 0.85 + 0.35 * shade + 0.18 * leaf);
                    if (snowy && shade > 0.15) c = mixed(c, Rgb{236, 240, 248}, std::min(1.0, (shade - 0.15) * 2.0));
                }
            } else {
                // Flat roofs: gravelled, weathered in patches, with vents and
                // plant boxes here and there (one in some 7 m cells).
                const double weather = patches(p, 9.0, 32);
                c = scaled(Rgb{118, 110, 104}, 0.88 + 0.2 * weather + 0.1 * (grain(p, fine(0.1, ppm), 33) - 0.5));
                const auto cx = static_cast<std::int32_t>(std::floor(p.x / 7.0)), cy = static_cast<std::int32_t>(std::floor(p.y / 7.0));
                const std::uint32_t h = hash(cx, cy, 34);
                if (unit(h) < 0.3) {
                    const Vec2 at{(cx + 0.3 + 0.4 * unit(h * 3u)) * 7.0, (cy + 0.3 + 0.4 * unit(h * 5u)) * 7.0};
                    const Vec2 d = p - at;
                    const double half = 0.6 + 0.6 * unit(h * 7u);
                    if (std::fabs(d.x) < half && std::fabs(d.y) < half) c = Rgb{172, 172, 168};
                    else if (d.x > -half + 0.3 && d.x < half + 0.3 && d.y < -half + 0.3 && d.y > -half - 0.5)
                        c = scaled(c, 0.7);  // its shadow, to the south-east
                }
            }
            row[x] = (row[x] & 0xff000000u) | (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
        }
    }
    if (SDL_MUSTLOCK(s)) SDL_UnlockSurface(s);
}

namespace {

// The sun's offset: shadows fall this way, m (south-east).
constexpr double kShadowX = 0.7, kShadowY = -0.7;

std::vector<PointF> offsetScreen(const std::vector<Vec2>& points, const View& view, double k) {
    std::vector<PointF> out;
    out.reserve(points.size());
    for (const Vec2& p : points) out.push_back(view.toScreen(p + Vec2{kShadowX * k, kShadowY * k}));
    return out;
}

}  // namespace

void wallShadow(Canvas& canvas, const std::vector<Vec2>& points, bool loop, double width_m, const View& view) {
    // Three passes, each lighter and wider: a soft edge.
    for (int k = 3; k >= 1; --k) {
        const float w = view.toPixels(width_m + 0.5 * k);
        canvas.polyline(offsetScreen(points, view, 0.5 + 0.4 * k), std::max(1.0f, w), Rgba{0, 0, 0, 34}, loop);
    }
}

void blockShadow(Canvas& canvas, const std::vector<Vec2>& points, const View& view) {
    for (int k = 1; k <= 3; ++k) canvas.fillPolygon(offsetScreen(points, view, 1.2 * k), Rgba{0, 0, 0, 30});
}

void drawGameCar(Canvas& canvas, const CarSnapshot& car, const View& view, Rgb body) {
    const Vec2 f{std::cos(car.heading_rad), std::sin(car.heading_rad)};
    const Vec2 l{-f.y, f.x};
    const Vec2 c = car.position + f * car.body_offset_m;
    const double hl = 0.5 * car.length_m, hw = 0.5 * car.width_m;
    auto quad = [&](Vec2 centre, Vec2 fwd, Vec2 left, double a0, double a1, double w0, double w1, Rgba colour) {
        // A trapezoid along fwd from a0 to a1, half widths w0 at a0 and w1 at a1.
        const PointF q[4] = {view.toScreen(centre + fwd * a0 + left * w0), view.toScreen(centre + fwd * a1 + left * w1),
                             view.toScreen(centre + fwd * a1 - left * w1), view.toScreen(centre + fwd * a0 - left * w0)};
        canvas.fillConvex(q, 4, colour);
    };
    // The shadow, soft: three growing, fading copies to the south-east.
    const Vec2 sun{0.35, -0.35};
    for (int k = 3; k >= 1; --k) {
        const double g = 0.12 * k;
        quad(c + sun, f, l, -hl - g, hl + g, hw + g, hw + g, Rgba{0, 0, 0, 45});
    }
    // The body: dark flanks (narrower at the nose), the wheels over them at
    // their angles (the front ones steer), then the paint between the
    // wheels, and the roof line lighter along the middle.
    const Rgb flank = scaled(body, 0.55), paint = body, ridge = mixed(body, Rgb{255, 255, 255}, 0.35);
    quad(c, f, l, -hl, 0.75 * hl, hw, hw, Rgba{flank});
    quad(c, f, l, 0.75 * hl, hl, hw, 0.8 * hw, Rgba{flank});
    for (const TyreSnapshot& t : car.tyres) {
        const Vec2 tf{std::cos(t.angle_rad), std::sin(t.angle_rad)};
        const Vec2 tl{-tf.y, tf.x};
        const double half_w = std::max(0.5 * car.tyre_width_m, 0.5 / view.pixels_per_metre) + 0.03;
        const double half_l = 0.5 * car.tyre_length_m + 0.03;
        quad(t.position, tf, tl, -half_l, half_l, half_w, half_w, Rgba{14, 14, 14});
        quad(t.position, tf, tl, -0.6 * half_l, 0.6 * half_l, 0.35 * half_w, 0.35 * half_w, Rgba{80, 80, 84});
    }
    quad(c, f, l, -0.94 * hl, 0.92 * hl, 0.76 * hw, 0.66 * hw, Rgba{paint});
    quad(c, f, l, -0.7 * hl, 0.7 * hl, 0.28 * hw, 0.22 * hw, Rgba{ridge});
    // Glass: the windscreen towards the front, the rear window, a roof between.
    const Rgb glass{static_cast<std::uint8_t>(body.r / 5 + 20), static_cast<std::uint8_t>(body.g / 5 + 28),
                    static_cast<std::uint8_t>(body.b / 5 + 45)};
    quad(c, f, l, 0.12 * hl, 0.42 * hl, 0.72 * hw, 0.6 * hw, Rgba{glass});
    quad(c, f, l, -0.62 * hl, -0.42 * hl, 0.6 * hw, 0.66 * hw, Rgba{glass});
    quad(c, f, l, 0.22 * hl, 0.34 * hl, 0.45 * hw, 0.38 * hw, Rgba{120, 140, 170, 110});  // a glint
    // Lights: pale yellow at the nose, red at the tail.
    for (const double side : {-1.0, 1.0}) {
        const Vec2 nose = c + f * (0.94 * hl) + l * (side * 0.52 * hw);
        const Vec2 tail = c - f * (0.97 * hl) + l * (side * 0.6 * hw);
        quad(nose, f, l, -0.05, 0.05, 0.16 * hw, 0.16 * hw, Rgba{255, 244, 190});
        quad(tail, f, l, -0.04, 0.04, 0.2 * hw, 0.2 * hw, Rgba{210, 30, 30});
    }
}

}  // namespace traction::render

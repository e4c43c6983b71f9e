#include "scenery_art.hpp"

#include <algorithm>
#include <cmath>

#include "traction/level_geometry.hpp"
#include "traction/physics/constants.hpp"

namespace traction::render {

namespace {

// Colours of the library, chosen to read against grass, dirt, snow and asphalt.
constexpr Rgba kShadow{0, 0, 0, 70};
constexpr Rgb kCrownDark{38, 86, 38}, kCrown{56, 118, 50}, kCrownLight{92, 152, 72};
constexpr Rgb kStandFrame{150, 150, 156}, kSeatA{40, 78, 168}, kSeatB{62, 108, 200}, kStandRoof{72, 72, 80};
constexpr Rgb kTyre{24, 24, 24}, kTyreTread{74, 74, 74}, kTyreHole{8, 8, 8};
constexpr Rgb kRoofLight{192, 112, 84}, kRoofDark{142, 74, 58}, kRoofRidge{96, 50, 40};

// The sun's offset for shadows: south-east, a fraction of the piece's size.
constexpr double kShadowShare = 0.18;

// A piece's own frame: x along its length, y across, turned by its rotation.
struct Frame {
    Vec2 origin, ux, uy;
    Vec2 at(double x, double y) const { return origin + ux * x + uy * y; }
};

Frame frameOf(const LevelScenery& p, Vec2 shift = {}) {
    const double a = physics::degToRad(p.rotation_deg);
    return {p.position + shift, {std::cos(a), std::sin(a)}, {-std::sin(a), std::cos(a)}};
}

// The box x0..x1 × y0..y1 of the piece's frame, filled.
void box(Canvas& c, const View& v, const Frame& f, double x0, double y0, double x1, double y1, Rgba color) {
    const PointF q[4] = {v.toScreen(f.at(x0, y0)), v.toScreen(f.at(x1, y0)), v.toScreen(f.at(x1, y1)),
                         v.toScreen(f.at(x0, y1))};
    c.fillConvex(q, 4, color);
}

void tree(Canvas& c, const LevelScenery& p, const View& v, double r, bool game) {
    const Frame f = frameOf(p);
    if (game) c.fillCircle(v.toScreen(p.position + Vec2{kShadowShare * 2 * r, -kShadowShare * 2 * r}), v.toPixels(r), kShadow);
    // Six lobes round a middle: a crown, not a disc; the rotation turns them.
    for (int k = 0; k < 6; ++k) {
        const double a = k * physics::kPi / 3.0;
        c.fillCircle(v.toScreen(f.at(0.55 * r * std::cos(a), 0.55 * r * std::sin(a))), v.toPixels(0.45 * r), kCrownDark);
    }
    c.fillCircle(v.toScreen(p.position), v.toPixels(0.68 * r), kCrown);
    // Lit from the north-west, whatever the rotation.
    c.fillCircle(v.toScreen(p.position + Vec2{-0.22 * r, 0.22 * r}), v.toPixels(0.32 * r), kCrownLight);
}

void tyreStack(Canvas& c, const LevelScenery& p, const View& v, double r, bool game) {
    if (game) c.fillCircle(v.toScreen(p.position + Vec2{kShadowShare * r, -kShadowShare * r}), v.toPixels(r), kShadow);
    const PointF at = v.toScreen(p.position);
    c.fillCircle(at, v.toPixels(r), kTyre);
    c.ring(at, v.toPixels(0.72 * r), std::max(1.0f, v.toPixels(0.16 * r)), kTyreTread);
    c.fillCircle(at, v.toPixels(0.38 * r), kTyreHole);
}

void stand(Canvas& c, const LevelScenery& p, const View& v, double len, double wid, bool game) {
    const double hx = 0.5 * len, hy = 0.5 * wid;
    if (game) box(c, v, frameOf(p, {kShadowShare * wid, -kShadowShare * wid}), -hx, -hy, hx, hy, kShadow);
    const Frame f = frameOf(p);
    box(c, v, f, -hx, -hy, hx, hy, kStandFrame);
    // The roof along the back (−y), then rows of seats down to the front
    // (+y, the side that faces the track), a walkway at the front edge.
    const double roof = 0.22 * wid, walk = 0.1 * wid;
    box(c, v, f, -hx, -hy, hx, -hy + roof, kStandRoof);
    constexpr int kRows = 5;
    const double row = (wid - roof - walk) / kRows;
    for (int k = 0; k < kRows; ++k) {
        const double y0 = -hy + roof + k * row;
        box(c, v, f, -hx + 0.03 * len, y0 + 0.1 * row, hx - 0.03 * len, y0 + 0.9 * row, k % 2 ? kSeatA : kSeatB);
    }
}

void building(Canvas& c, const LevelScenery& p, const View& v, double len, double wid, bool game) {
    const double hx = 0.5 * len, hy = 0.5 * wid;
    if (game) box(c, v, frameOf(p, {kShadowShare * wid, -kShadowShare * wid}), -hx, -hy, hx, hy, kShadow);
    const Frame f = frameOf(p);
    // A pitched roof: its two slopes in light and shade, the ridge along the length.
    box(c, v, f, -hx, 0.0, hx, hy, kRoofLight);
    box(c, v, f, -hx, -hy, hx, 0.0, kRoofDark);
    c.line(v.toScreen(f.at(-hx, 0.0)), v.toScreen(f.at(hx, 0.0)), std::max(1.0f, v.toPixels(0.05 * wid)), kRoofRidge);
    const std::vector<PointF> outline = {v.toScreen(f.at(-hx, -hy)), v.toScreen(f.at(hx, -hy)), v.toScreen(f.at(hx, hy)),
                                         v.toScreen(f.at(-hx, hy))};
    c.polyline(outline, std::max(1.0f, v.toPixels(0.03 * wid)), kRoofRidge, true);
}

}  // namespace

void drawScenery(Canvas& canvas, const LevelScenery& piece, const View& view, bool game) {
    const SceneryKindDef& d = sceneryKindDef(piece.kind);
    const double len = d.length_m * piece.scale, wid = d.width_m * piece.scale;
    // Below a pixel a piece is a dot at most: one fill.
    if (view.toPixels(len) < 1.5f) {
        canvas.fillCircle(view.toScreen(piece.position), 0.75f, d.kind == SceneryKind::Tree ? kCrown : kStandFrame);
        return;
    }
    switch (d.kind) {
        case SceneryKind::Tree: tree(canvas, piece, view, 0.5 * len, game); break;
        case SceneryKind::TyreStack: tyreStack(canvas, piece, view, 0.5 * len, game); break;
        case SceneryKind::Stand: stand(canvas, piece, view, len, wid, game); break;
        case SceneryKind::Building: building(canvas, piece, view, len, wid, game); break;
    }
}

}  // namespace traction::render

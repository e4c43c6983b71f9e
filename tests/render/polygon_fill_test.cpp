// The scanline fill (polygon_fill.hpp): the pixels whose centres are inside
// the polygon by the surface lookup's even-odd rule, on random simple
// polygons (whole-pixel corners, whose edges run through pixel centres, and
// fractional ones), opaque and translucent, clipped or not; the pixels the
// ear-clipped triangles drawn through Canvas::fillTriangles gave before it on
// every bundled level's regions and blocks and where an edge runs through a
// centre; and the work of a 99,999-point region bounded by its outline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render_test_util.hpp"
#include "traction/level_geometry.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/polygon_fill.hpp"
#include "traction/render/triangulate.hpp"
#include "traction/render/view.hpp"

namespace traction::render {
namespace {

constexpr Rgb kBack{30, 60, 90};

// The old path: ear clipping, then the triangles.
void fillByTriangles(Canvas& c, const std::vector<PointF>& poly, Rgba color) {
    std::vector<Vec2> pts;
    for (const PointF& p : poly) pts.push_back({p.x, p.y});
    std::vector<PointF> tris;
    for (const auto& t : triangulate(pts))
        for (std::size_t i : t) tris.push_back(poly[i]);
    c.fillTriangles(tris.data(), tris.size(), color);
}

// Strictly inside or outside the polygon with its corners rounded to whole
// pixels, or on an edge (where the top-left rule decides): 1, 0 or -1.
int side(const std::vector<Vec2>& px, Vec2 c) {
    const bool in = pointInPolygon(px, c);
    if (in != pointInPolygon(px, c + Vec2{1e-3, 0.0}) || in != pointInPolygon(px, c - Vec2{1e-3, 0.0})) return -1;
    return in ? 1 : 0;
}

// Every pixel the fill paints (and leaves) is one whose centre is inside
// (outside) the polygon with its corners rounded to whole pixels; on an edge
// the top-left rule decides (checked against the triangles below).
void expectTheRule(const std::vector<PointF>& poly, Rgba color, int w, int h, const RectI* clip = nullptr) {
    Canvas a(w, h, kBack);
    if (clip) a.setClip(*clip);
    a.fillPolygon(poly, color);
    std::vector<Vec2> px;
    for (const PointF& p : poly) px.push_back({std::round(p.x), std::round(p.y)});
    int wrong = 0, first = -1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool clipped = clip && (x < clip->x || y < clip->y || x >= clip->x + clip->w || y >= clip->y + clip->h);
            const int s = clipped ? 0 : side(px, {x + 0.5, y + 0.5});
            if (s >= 0 && !(a.pixel(x, y) == kBack) != (s == 1) && ++wrong == 1) first = y * w + x;
        }
    EXPECT_EQ(wrong, 0) << "first at (" << first % w << ", " << first / w << ")";
}

// Against the ear-clipped triangles. With whole-pixel corners: the same
// pixels. With fractional ones each triangle's corners are rounded on their
// own, so a thin triangle can fold over and paint a pixel outside the
// polygon: the only difference allowed, and only a few.
void expectLikeTheTriangles(const std::vector<PointF>& poly, Rgba color, int w, int h) {
    Canvas a(w, h, kBack), b(w, h, kBack);
    a.fillPolygon(poly, color);
    fillByTriangles(b, poly, color);
    std::vector<Vec2> px;
    bool whole = true;
    for (const PointF& p : poly) {
        px.push_back({std::round(p.x), std::round(p.y)});
        whole = whole && p.x == std::round(p.x) && p.y == std::round(p.y);
    }
    const Image ia = a.image(), ib = b.image();
    int folds = 0, wrong = 0, first = -1;
    for (std::size_t i = 0; i < ia.pixels.size(); ++i) {
        if (ia.pixels[i] == ib.pixels[i]) continue;
        const int x = static_cast<int>(i) % w, y = static_cast<int>(i) / w;
        if (!whole && ia.pixels[i] == kBack && side(px, {x + 0.5, y + 0.5}) == 0) ++folds;
        else if (++wrong == 1) first = static_cast<int>(i);
    }
    EXPECT_EQ(wrong, 0) << "first at (" << first % w << ", " << first / w << ")";
    EXPECT_LE(folds, 12);
}

// A star-shaped polygon: random radii at sorted angles round a centre, drawn
// again until it is simple in whole pixels (rounding can make two corners
// meet, and the triangles of a polygon that touches itself overlap).
std::vector<PointF> randomStar(std::mt19937& rng, int n, bool whole, float cx, float cy, float rmax) {
    std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), radius(0.2f * rmax, rmax);
    for (;;) {
    std::vector<float> angles(static_cast<std::size_t>(n));
    for (float& a : angles) a = angle(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<PointF> out;
    for (float a : angles) {
        const float r = radius(rng);
        PointF p{cx + r * std::cos(a), cy + r * std::sin(a)};
        if (whole) p = {std::round(p.x), std::round(p.y)};
        out.push_back(p);
    }
    std::vector<Vec2> px;
    for (const PointF& p : out) px.push_back({std::round(p.x), std::round(p.y)});
    bool repeats = false;
    for (std::size_t i = 0; i < px.size(); ++i) repeats = repeats || px[i] == px[(i + 1) % px.size()];
    if (!repeats && !findSelfIntersection(px).found()) return out;
    }
}

TEST(PolygonFill, RandomPolygonsFollowTheRule) {
    // (Ear clipping got some of these wrong: it missed a spike's pixels, and
    // overlapping triangles blended a translucent colour twice.)
    std::mt19937 rng(24);
    for (int k = 0; k < 300; ++k) {
        SCOPED_TRACE("polygon " + std::to_string(k));
        auto poly = randomStar(rng, 3 + k % 40, k % 2 == 0, 40.0f, 30.0f, k % 3 == 0 ? 60.0f : 28.0f);
        if (k % 5 == 0) std::reverse(poly.begin(), poly.end());
        expectTheRule(poly, k % 4 == 1 ? Rgba{250, 10, 120, 140} : Rgba{250, 10, 120}, 80, 60);
    }
}

TEST(PolygonFill, DiagonalEdgesThroughPixelCentresAsTheTriangles) {
    // 45° edges from whole-pixel corners pass through centres: the top-left
    // rule decides, for either winding.
    std::vector<PointF> diamond = {{20, 0}, {40, 20}, {20, 40}, {0, 20}};
    expectLikeTheTriangles(diamond, Rgba{255, 255, 255}, 48, 48);
    std::reverse(diamond.begin(), diamond.end());
    expectLikeTheTriangles(diamond, Rgba{255, 255, 255}, 48, 48);
    expectLikeTheTriangles({{2, 2}, {30, 2}, {30, 30}, {16, 16}, {2, 30}}, Rgba{200, 0, 0}, 40, 40);
    expectLikeTheTriangles({{10, 10}, {20, 10}, {20, 40}, {40, 40}, {40, 10}, {50, 10}, {50, 50}, {10, 50}},
                           Rgba{0, 0, 0}, 60, 60);
    std::mt19937 rng(5);
    for (int k = 0; k < 100; ++k) expectLikeTheTriangles(randomStar(rng, 3 + k % 8, true, 30, 30, 28), Rgba{9, 9, 9}, 60, 60);
}

TEST(PolygonFill, TranslucentBlendsOnceLikeFillRect) {
    Canvas a(60, 60, kBack), b(60, 60, kBack);
    a.fillPolygon({{10, 10}, {20, 10}, {20, 40}, {40, 40}, {40, 10}, {50, 10}, {50, 50}, {10, 50}}, Rgba{200, 0, 0, 100});
    b.fillRect({10, 10, 10, 40}, Rgba{200, 0, 0, 100});
    EXPECT_EQ(a.pixel(15, 20), b.pixel(15, 20));
    EXPECT_EQ(a.pixel(30, 45), b.pixel(15, 45));
    EXPECT_EQ(a.pixel(30, 20), kBack);
}

TEST(PolygonFill, ClippedLikeEverythingElse) {
    std::mt19937 rng(7);
    const RectI clip{13, 9, 37, 25};
    for (int k = 0; k < 40; ++k) expectTheRule(randomStar(rng, 12, k % 2 == 0, 40, 30, 35), Rgba{9, 9, 9}, 80, 60, &clip);
}

TEST(PolygonFill, EveryBundledLevelAsBefore) {
    for (const std::string& name : bundledLevelNames()) {
        const LevelDef level = loadLevel(name);
        Aabb box;
        for (const LevelWall& wall : level.walls)
            for (const Vec2& p : wall.points) box.add(p);
        for (const double ppm : {0.7, 2.3, 9.0}) {
            SCOPED_TRACE(name + " at " + std::to_string(ppm) + " px/m");
            View view;
            view.pixels_per_metre = ppm;
            view.top_left = {box.min.x - 3.0, box.max.y + 3.0};
            auto toScreen = [&](const std::vector<Vec2>& pts) {
                std::vector<PointF> out;
                for (const Vec2& p : pts) out.push_back(view.toScreen(p));
                return out;
            };
            for (const LevelRegion& r : level.regions)
                if (r.shape.kind == ShapeKind::Polygon) {
                    expectLikeTheTriangles(toScreen(r.shape.points), Rgba{1, 2, 3}, 400, 300);
                    expectTheRule(toScreen(r.shape.points), Rgba{1, 2, 3}, 400, 300);
                }
            for (const LevelWall& wall : level.walls)
                if (wall.loop && wall.points.size() >= 3) {
                    expectLikeTheTriangles(toScreen(wall.points), Rgba{1, 2, 3}, 400, 300);
                    expectTheRule(toScreen(wall.points), Rgba{1, 2, 3}, 400, 300);
                }
        }
    }
}

TEST(PolygonFill, EvenOddLikeTheSurfaceLookup) {
    // A pentagram crosses itself: its middle is outside by the crossing count
    // (pointInPolygon), and so it is not filled.
    std::vector<PointF> star;
    std::vector<Vec2> star_m;
    for (int i = 0; i < 5; ++i) {
        const double a = 2.0 * 3.141592653589793 * (2 * i) / 5.0 - 1.5707963267948966;
        star.push_back({static_cast<float>(50 + 40 * std::cos(a)), static_cast<float>(50 + 40 * std::sin(a))});
        star_m.push_back({std::round(star.back().x), std::round(star.back().y)});
    }
    Canvas c(100, 100, kBack);
    c.fillPolygon(star, Rgba{255, 255, 255});
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const bool inside = pointInPolygon(star_m, {x + 0.5, y + 0.5});
            if (inside != pointInPolygon(star_m, {x + 0.501, y + 0.5})) continue;  // on an edge: the top-left rule
            ASSERT_EQ(c.pixel(x, y) == (Rgb{255, 255, 255}), inside) << x << ", " << y;
        }
}

TEST(PolygonFill, AHundredThousandPointRegionCostsItsOutline) {
    // The campaign's region (issue 24): a circle of 99,999 points, 100 px
    // across. Ear clipping took 46 s; the fill's work is its edges plus one
    // crossing per edge and row, a few hundred here.
    constexpr int n = 99999;
    std::vector<PointF> circle;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.141592653589793 * i / n;
        circle.push_back({static_cast<float>(160 + 50 * std::cos(a)), static_cast<float>(100 + 50 * std::sin(a))});
    }
    std::vector<PixelSpan> spans;
    const PolygonFillWork work = polygonSpans(circle.data(), circle.size(), RectI{0, 0, 320, 200}, spans);
    EXPECT_EQ(spans.size(), 100u);  // one run a row
    EXPECT_EQ(work.crossings, 200u);
    EXPECT_LE(work.edges, 200u);  // only edges that step past a row centre are kept
    Canvas c(320, 200, kBack);
    c.fillPolygon(circle, Rgba{255, 255, 255});
    EXPECT_EQ(c.pixel(160, 100), (Rgb{255, 255, 255}));
    EXPECT_EQ(c.pixel(160, 48), kBack);
    // The same outline zigzagging across every row: crossings are edges × rows.
    std::vector<PointF> zigzag;
    for (int i = 0; i < 1000; ++i) zigzag.push_back({static_cast<float>(i % 2 ? 10 + i / 4 : 5 + i / 4), i % 2 ? 190.0f : 10.0f});
    zigzag.push_back({300, 195});
    zigzag.push_back({0, 195});
    const PolygonFillWork zw = polygonSpans(zigzag.data(), zigzag.size(), RectI{0, 0, 320, 200}, spans);
    EXPECT_LE(zw.crossings, (zigzag.size() + 1) * 200u);
}

TEST(PolygonFill, NothingForTooFewOrNonFiniteCorners) {
    std::vector<PixelSpan> spans;
    const PointF two[2] = {{0, 0}, {10, 10}};
    EXPECT_EQ(polygonSpans(two, 2, RectI{0, 0, 20, 20}, spans).edges, 0u);
    const PointF bad[3] = {{0, 0}, {10, std::nanf("")}, {0, 10}};
    EXPECT_EQ(polygonSpans(bad, 3, RectI{0, 0, 20, 20}, spans).edges, 0u);
    EXPECT_TRUE(spans.empty());
    const PointF far[3] = {{-1e30f, 0}, {1e30f, 0}, {0, 1e30f}};  // clamped, and still only the canvas rows
    const PolygonFillWork w = polygonSpans(far, 3, RectI{0, 0, 20, 20}, spans);
    EXPECT_EQ(spans.size(), 20u);
    EXPECT_LE(w.crossings, 40u);
}

}  // namespace
}  // namespace traction::render

// validateLevel: every value and geometry check on a parsed (or coded) level,
// each reported at the JSON pointer a designer would edit.
#include <algorithm>
#include <array>
#include <cmath>

#include "json/json_reader.hpp"
#include "traction/level_driving_line.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"
#include "traction/physics/constants.hpp"

namespace traction {

using jsonio::Range;
using physics::kPi;

namespace {

class Validator {
public:
    Validator(const LevelDef& level, const std::string& file) : level_(level), file_(file) {}

    /// Every problem, in the order the sections and items come; each item
    /// (a surface, a region, a wall …) reports at most its first.
    std::vector<LoadError> run() {
        counts();
        // Past a count limit the other checks could cost too much: stop here.
        if (!problems_.empty()) return std::move(problems_);
        surfaces();
        regions();
        walls();
        obstacles();
        propsApart();
        groundCost();
        spawns();
        checkpoints();
        triggers();
        drivingLine();
        scenery();
        targetTimes();
        return std::move(problems_);
    }

private:
    const LevelDef& level_;
    const std::string& file_;
    std::vector<LoadError> problems_;

    // Runs one item's checks: the first that fails is recorded, the item's
    // remaining checks are skipped and the next item goes on.
    template <typename Checks>
    void item(Checks checks) {
        try {
            checks();
        } catch (const LoadError& e) {
            problems_.push_back(e);
        }
    }

    [[noreturn]] void fail(const std::string& pointer, const std::string& detail) const {
        throw LoadError(file_, pointer, detail);
    }
    // The reader's own range check, so messages read exactly like a vehicle file's.
    void number(double v, Range r, const std::string& pointer) const {
        jsonio::checkedNumber(nlohmann::json(v), r, file_, pointer);
    }
    // A level coordinate: finite and within the world extent (Box2D's floats).
    void coordinate(Vec2 p, const std::string& pointer) const {
        const Range world = Range::closed(-limits::kWorldExtent, limits::kWorldExtent);
        number(p.x, world, pointer + "/0");
        number(p.y, world, pointer + "/1");
    }
    // Angles in degrees: a float far past a turn loses its meaning.
    void angle(double deg, const std::string& pointer) const {
        number(deg, Range::closed(-360.0, 360.0), pointer);
    }
    // A length at most the world's width.
    void length(double v, const std::string& pointer) const {
        number(v, {-1e300, 2.0 * limits::kWorldExtent, false, false}, pointer);
    }
    static std::string at(const std::string& section, std::size_t i) {
        return "/" + section + "/" + std::to_string(i);
    }
    static std::string point(Vec2 p) {
        return "[" + jsonio::formatNumber(p.x) + ", " + jsonio::formatNumber(p.y) + "]";
    }
    // Distances in messages to the centimetre.
    static std::string metres(double d) { return jsonio::formatNumber(std::round(d * 100.0) / 100.0); }

    // How many of each: one item per section over its limit.
    void counts() {
        auto most = [&](std::size_t n, std::size_t max, const char* section, const char* what) {
            item([&] {
                if (n > max)
                    fail(std::string("/") + section, "has " + std::to_string(n) + " " + what + "; a level may have at most " +
                                                         std::to_string(max));
            });
        };
        most(level_.regions.size(), limits::kMaxRegions, "regions", "regions");
        most(level_.walls.size(), limits::kMaxWalls, "walls", "walls");
        most(level_.obstacles.size(), limits::kMaxObstacles, "obstacles", "obstacles");
        most(level_.spawns.size(), limits::kMaxSpawns, "spawns", "spawns");
        most(level_.checkpoints.size(), limits::kMaxCheckpoints, "checkpoints", "checkpoints");
        most(level_.triggers.size(), limits::kMaxTriggers, "triggers", "triggers");
        most(level_.scenery.size(), limits::kMaxScenery, "scenery", "scenery pieces");
        std::size_t points = 0;
        for (const LevelRegion& r : level_.regions) points += r.shape.points.size();
        for (const LevelTrigger& t : level_.triggers) points += t.shape.points.size();
        for (const LevelWall& w : level_.walls) points += w.points.size();
        item([&] {
            if (points > limits::kMaxLevelPoints)
                fail("", "has " + std::to_string(points) + " polygon and wall points in all; a level may have at most " +
                             std::to_string(limits::kMaxLevelPoints));
        });
    }

    void surfaces() {
        for (const SurfaceDef& s : level_.surfaces)
            item([&] {
                const std::string p = "/surfaces/" + s.name;
                if (s.name.empty()) fail("/surfaces", "a surface has an empty name");
                number(s.adhesion, {0.0, 2.0, true, false}, p + "/adhesion");
                number(s.sliding_adhesion, Range::closed(0.0, 2.0), p + "/sliding_adhesion");
                number(s.rolling_resistance, {0.0, 1.0, false, true}, p + "/rolling_resistance");
                number(s.sink_drag_per_mps, Range::closed(0.0, 1.0), p + "/sink_drag_per_mps");
            });
        const int n = static_cast<int>(level_.surfaces.size());
        item([&] {
            if (level_.default_surface < 0 || level_.default_surface >= n)
                fail("/default_surface", "surface index " + std::to_string(level_.default_surface) +
                                             " is out of range (" + std::to_string(n) + " surfaces)");
        });
    }

    // Checks shared by regions and obstacles; `p` is the owner's pointer.
    // `min_size` is the smallest radius or side (obstacles: what Box2D can
    // take); 0 means any positive size.
    void shape(const LevelShape& s, const std::string& p, double min_size = 0.0) const {
        const auto size = [&](double v, const std::string& q) {
            // With a minimum of its own, that is the one check (and message);
            // else any positive size, not a denormal (issue 24).
            if (min_size > 0.0) number(v, Range::closed(min_size, 2.0 * limits::kWorldExtent), q);
            else number(v, Range::positive(), q);
            length(v, q);
        };
        switch (s.kind) {
            case ShapeKind::Polygon: polygon(s.points, p + "/polygon"); break;
            case ShapeKind::Circle:
                coordinate(s.center, p + "/circle/center");
                size(s.radius, p + "/circle/radius");
                break;
            case ShapeKind::Rect:
                coordinate(s.center, p + "/rect/center");
                size(s.size.x, p + "/rect/size/0");
                size(s.size.y, p + "/rect/size/1");
                angle(s.angle_deg, p + "/rect/angle_deg");
                break;
        }
    }

    void polygon(const std::vector<Vec2>& pts, const std::string& p) const {
        if (pts.size() < 3)
            fail(p, "needs at least 3 points, got " + std::to_string(pts.size()));
        if (pts.size() > limits::kMaxPolygonPoints)
            fail(p, "has " + std::to_string(pts.size()) + " points; a polygon may have at most " +
                        std::to_string(limits::kMaxPolygonPoints));
        for (std::size_t i = 0; i < pts.size(); ++i) coordinate(pts[i], p + "/" + std::to_string(i));
        for (std::size_t i = 1; i < pts.size(); ++i)
            if (pts[i] == pts[i - 1])
                fail(p + "/" + std::to_string(i),
                     "is the same point as the one before it " + point(pts[i]));
        if (pts.back() == pts.front())
            fail(p + "/" + std::to_string(pts.size() - 1),
                 "repeats the first point; a polygon closes itself, leave it out");
        const EdgePair e = findSelfIntersection(pts);
        if (e.found()) {
            auto edge = [&](int k) {
                return "edge " + std::to_string(k) + " (points " + std::to_string(k) + " to " +
                       std::to_string((k + 1) % static_cast<int>(pts.size())) + ")";
            };
            fail(p, "crosses itself: " + edge(e.first) + " meets " + edge(e.second));
        }
        if (polygonSignedArea(pts) == 0.0) fail(p, "has zero area");
    }

    // Triggers: named (uniquely: a game finds one by its name), a region's shapes.
    void triggers() {
        for (std::size_t i = 0; i < level_.triggers.size(); ++i) item([&] {
            const LevelTrigger& t = level_.triggers[i];
            const std::string p = at("triggers", i);
            if (t.name.empty()) fail(p + "/name", "a trigger needs a name");
            for (std::size_t k = 0; k < i; ++k)
                if (level_.triggers[k].name == t.name)
                    fail(p + "/name", "the name " + jsonio::quote(t.name) + " is the trigger's at " + at("triggers", k) +
                                          " too; a trigger's name is its own");
            shape(t.shape, p);
        });
    }

    // A collision category of 0 would touch nothing, and reads as "unset".
    void filter(std::uint16_t category, const std::string& p) {
        item([&] {
            if (category == 0) fail(p + "/category", "a collision category needs at least one bit (1..65535)");
        });
    }

    void regions() {
        const int n = static_cast<int>(level_.surfaces.size());
        for (std::size_t i = 0; i < level_.regions.size(); ++i) item([&] {
            const LevelRegion& r = level_.regions[i];
            const std::string p = at("regions", i);
            if (r.surface < 0 || r.surface >= n)
                fail(p + "/surface", "surface index " + std::to_string(r.surface) + " is out of range");
            shape(r.shape, p);
            if (r.has_slope) {
                number(r.slope.grade_deg, Range::closed(0.0, 45.0), p + "/slope/grade_deg");
                angle(r.slope.downhill_deg, p + "/slope/downhill_deg");
            }
            if (r.has_ramp) {
                number(r.ramp.angle_deg, {0.0, 60.0, true, false}, p + "/ramp/angle_deg");
                angle(r.ramp.heading_deg, p + "/ramp/heading_deg");
            }
        });
    }

    void walls() {
        for (std::size_t i = 0; i < level_.walls.size(); ++i) item([&] {
            const LevelWall& w = level_.walls[i];
            const std::string p = at("walls", i) + "/points";
            const std::size_t need = w.loop ? 3 : 2;
            if (w.points.size() < need)
                fail(p, std::string(w.loop ? "a loop" : "a wall") + " needs at least " +
                            std::to_string(need) + " points, got " + std::to_string(w.points.size()));
            if (w.points.size() > limits::kMaxWallPoints)
                fail(p, "has " + std::to_string(w.points.size()) + " points; a wall may have at most " +
                            std::to_string(limits::kMaxWallPoints));
            for (std::size_t k = 0; k < w.points.size(); ++k) coordinate(w.points[k], p + "/" + std::to_string(k));
            // Box2D's chains need neighbours further apart than its linear
            // slop (5 mm), in the floats it is given: far from the origin two
            // points apart in doubles can be one float.
            const auto gap = [](Vec2 a, Vec2 b) { return std::min((b - a).length(), floatDistance(a, b)); };
            for (std::size_t k = 1; k < w.points.size(); ++k) {
                const Vec2 a = w.points[k - 1], b = w.points[k];
                if (gap(a, b) < limits::kMinWallPointGap)
                    fail(p + "/" + std::to_string(k),
                         "is within " + jsonio::formatNumber(limits::kMinWallPointGap) + " m of the point before it " +
                             point(a) + ((b - a).length() >= limits::kMinWallPointGap ? " in Box2D's floats" : ""));
            }
            if (w.loop && gap(w.points.back(), w.points.front()) < limits::kMinWallPointGap)
                fail(p + "/" + std::to_string(w.points.size() - 1),
                     "repeats the first point; a loop closes itself, leave it out");
        });
        for (std::size_t i = 0; i < level_.walls.size(); ++i) {
            filter(level_.walls[i].filter.category, at("walls", i));
            item([&] {
                const LevelWall& w = level_.walls[i];
                const std::string p = at("walls", i);
                number(w.friction, Range::closed(0.0, limits::kMaxFriction), p + "/friction");
                number(w.restitution, Range::closed(0.0, 1.0), p + "/restitution");
                number(w.height_m, Range::closed(0.0, limits::kMaxStaticHeight), p + "/height");
            });
        }
    }

    void obstacles() {
        for (std::size_t i = 0; i < level_.obstacles.size(); ++i) item([&] {
            const LevelObstacle& o = level_.obstacles[i];
            const std::string p = at("obstacles", i);
            if (o.shape.kind == ShapeKind::Polygon)
                fail(p + "/polygon", "an obstacle is a \"circle\" or a \"rect\", not a polygon");
            shape(o.shape, p, limits::kMinShapeSize);
            number(o.mass_kg, Range::nonNegative(), p + "/mass");
            if (o.mass_kg > 0.0 && !(o.mass_kg >= limits::kMinPropMass && o.mass_kg <= limits::kMaxPropMass))
                fail(p + "/mass", "a dynamic prop (mass > 0) must weigh within [" +
                                      jsonio::formatNumber(limits::kMinPropMass) + ", " +
                                      jsonio::formatNumber(limits::kMaxPropMass) + "] kg, got " +
                                      jsonio::formatNumber(o.mass_kg));
            const Range friction = Range::closed(0.0, limits::kMaxFriction);
            number(o.friction, friction, p + "/friction");
            number(o.ground_friction, friction, p + "/ground_friction");
            number(o.restitution, Range::closed(0.0, 1.0), p + "/restitution");
            number(o.height_m, Range::closed(0.0, limits::kMaxStaticHeight), p + "/height");
        });
    }

    // Dynamic props must start apart (issue 24): props that overlap at the
    // start pile into one contact island, and 5000 of them took Box2D over
    // 300 s and 3 GB for 60 ticks though `check` passed them in 0.2 s.
    // Swept along x by their bounding boxes, so it costs n·log n plus the
    // pairs that are near.
    // The per-tick budget of the ground (limits::kMaxSamplePoints): the grid
    // the World builds, built here once the regions are valid.
    void groundCost() {
        if (!problems_.empty() || level_.regions.empty()) return;
        // A sample tests each region at most once, so a level whose regions
        // hold no more points in all than the budget cannot exceed it
        // anywhere: the grid (4 ms at the editor's 2,000 regions, on every
        // step of a drag) is built only for a level that might.
        std::size_t total = 0;
        for (const LevelRegion& r : level_.regions)
            total += r.shape.kind == ShapeKind::Polygon ? r.shape.points.size() : 1;
        if (total <= limits::kMaxSamplePoints) return;
        const LevelGround::GridStats g = LevelGround(level_).gridStats();
        item([&] {
            if (g.max_sample_points > limits::kMaxSamplePoints)
                fail(at("regions", static_cast<std::size_t>(g.max_sample_region)),
                     "overlaps other regions where one surface sample (a wheel, each tick) would test " +
                         std::to_string(g.max_sample_points) + " polygon points, near " +
                         point({std::round(g.max_sample_at.x * 100.0) / 100.0, std::round(g.max_sample_at.y * 100.0) / 100.0}) +
                         "; a level may make one sample test at most " + std::to_string(limits::kMaxSamplePoints) +
                         " (simplify or split the regions that overlap there)");
        });
    }

    void propsApart() {
        struct Box {
            double x0, x1, y0, y1;
            std::size_t index;
        };
        std::vector<Box> boxes;
        for (std::size_t i = 0; i < level_.obstacles.size(); ++i) {
            const LevelObstacle& o = level_.obstacles[i];
            if (!(o.mass_kg > 0.0)) continue;
            const LevelShape& sh = o.shape;
            const double r = sh.kind == ShapeKind::Circle ? sh.radius : 0.5 * std::hypot(sh.size.x, sh.size.y);
            if (!std::isfinite(r) || !std::isfinite(sh.center.x) || !std::isfinite(sh.center.y)) return;
            boxes.push_back({sh.center.x - r, sh.center.x + r, sh.center.y - r, sh.center.y + r, i});
        }
        std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.x0 < b.x0 || (a.x0 == b.x0 && a.index < b.index); });
        for (std::size_t a = 0; a < boxes.size(); ++a)
            for (std::size_t b = a + 1; b < boxes.size() && boxes[b].x0 < boxes[a].x1; ++b) {
                if (boxes[b].y0 >= boxes[a].y1 || boxes[a].y0 >= boxes[b].y1) continue;
                const std::size_t i = std::min(boxes[a].index, boxes[b].index), j = std::max(boxes[a].index, boxes[b].index);
                if (!shapesOverlap(level_.obstacles[i].shape, level_.obstacles[j].shape)) continue;
                item([&] {
                    fail(at("obstacles", j), "a dynamic prop overlaps the one at " + at("obstacles", i) +
                                                 " at the start; props must start apart");
                });
                return;  // one is enough to say
            }
    }

    // Whether two obstacle shapes (circles and rotated rects) overlap, m: by
    // the separating axes of the rects, a circle as its centre's distance.
    static bool shapesOverlap(const LevelShape& a, const LevelShape& b) {
        const auto corners = [](const LevelShape& s) {
            const double c = std::cos(s.angle_deg * kPi / 180.0), n = std::sin(s.angle_deg * kPi / 180.0);
            const double hx = 0.5 * s.size.x, hy = 0.5 * s.size.y;
            std::array<Vec2, 4> p{};
            const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
            for (int k = 0; k < 4; ++k)
                p[static_cast<std::size_t>(k)] = {s.center.x + c * sx[k] * hx - n * sy[k] * hy,
                                                  s.center.y + n * sx[k] * hx + c * sy[k] * hy};
            return p;
        };
        // The gap between a point and a rect, m (0 inside).
        const auto pointToRect = [](Vec2 p, const LevelShape& r) {
            const double c = std::cos(r.angle_deg * kPi / 180.0), n = std::sin(r.angle_deg * kPi / 180.0);
            const Vec2 d{p.x - r.center.x, p.y - r.center.y};
            const double lx = c * d.x + n * d.y, ly = -n * d.x + c * d.y;
            const double ex = std::max(0.0, std::fabs(lx) - 0.5 * r.size.x), ey = std::max(0.0, std::fabs(ly) - 0.5 * r.size.y);
            return std::sqrt(ex * ex + ey * ey);
        };
        if (a.kind == ShapeKind::Circle && b.kind == ShapeKind::Circle)
            return std::hypot(a.center.x - b.center.x, a.center.y - b.center.y) < a.radius + b.radius;
        if (a.kind == ShapeKind::Circle) return pointToRect(a.center, b) < a.radius;
        if (b.kind == ShapeKind::Circle) return pointToRect(b.center, a) < b.radius;
        // Two rects: separated when some edge normal of either parts them.
        const std::array<Vec2, 4> pa = corners(a), pb = corners(b);
        for (const LevelShape* s : {&a, &b})
            for (int k = 0; k < 2; ++k) {
                const double ang = s->angle_deg * kPi / 180.0 + k * 0.5 * kPi;
                const Vec2 axis{std::cos(ang), std::sin(ang)};
                double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
                for (const Vec2& p : pa) a0 = std::min(a0, p.x * axis.x + p.y * axis.y), a1 = std::max(a1, p.x * axis.x + p.y * axis.y);
                for (const Vec2& p : pb) b0 = std::min(b0, p.x * axis.x + p.y * axis.y), b1 = std::max(b1, p.x * axis.x + p.y * axis.y);
                if (a1 <= b0 || b1 <= a0) return false;
            }
        return true;
    }

    void spawns() {
        item([&] {
            if (level_.spawns.empty()) fail("/spawns", "a level needs at least one spawn");
        });
        bool any_loop = false;
        for (const LevelWall& w : level_.walls) any_loop = any_loop || w.loop;
        for (std::size_t i = 0; i < level_.spawns.size(); ++i) item([&] {
            const LevelSpawn& s = level_.spawns[i];
            const std::string p = at("spawns", i) + "/position";
            coordinate(s.position, p);
            angle(s.heading_deg, at("spawns", i) + "/heading_deg");
            // Loop walls nest: inside an odd number of them is in play (inside
            // the outer wall, outside every block in it); even is not.
            int around = 0;
            int innermost = -1;
            double innermost_area = 1e300;
            for (std::size_t k = 0; k < level_.walls.size(); ++k) {
                const LevelWall& w = level_.walls[k];
                if (!w.loop || w.points.size() < 3 || !pointInPolygon(w.points, s.position)) continue;
                ++around;
                const double area = std::fabs(polygonSignedArea(w.points));
                if (area < innermost_area) {
                    innermost_area = area;
                    innermost = static_cast<int>(k);
                }
            }
            if (any_loop && around == 0) fail(p, "is outside the walls: no loop wall encloses it");
            if (around > 0 && around % 2 == 0)
                fail(p, "is inside the closed wall /walls/" + std::to_string(innermost));
            for (std::size_t k = 0; k < level_.walls.size(); ++k) {
                const LevelWall& w = level_.walls[k];
                if (w.points.size() < 2) continue;  // reported under /walls
                const std::size_t segments = w.loop ? w.points.size() : w.points.size() - 1;
                for (std::size_t j = 0; j < segments; ++j) {
                    const double d = distanceToSegment(s.position, w.points[j],
                                                       w.points[(j + 1) % w.points.size()]);
                    if (d < kSpawnClearance)
                        fail(p, "is " + metres(d) + " m from wall /walls/" + std::to_string(k) +
                                    "; a spawn needs " + metres(kSpawnClearance) + " m of clearance");
                }
            }
            for (std::size_t k = 0; k < level_.obstacles.size(); ++k) {
                const double d = distanceToShape(level_.obstacles[k].shape, s.position);
                if (d == 0.0) fail(p, "is inside obstacle /obstacles/" + std::to_string(k));
                if (d < kSpawnClearance)
                    fail(p, "is " + metres(d) + " m from obstacle /obstacles/" + std::to_string(k) +
                                "; a spawn needs " + metres(kSpawnClearance) + " m of clearance");
            }
        });
    }

    void checkpoints() {
        const auto& cps = level_.checkpoints;
        for (std::size_t i = 0; i < cps.size(); ++i) item([&] {
            const std::string p = at("checkpoints", i);
            coordinate(cps[i].a, p + "/a");
            coordinate(cps[i].b, p + "/b");
            const double len = (cps[i].b - cps[i].a).length();
            if (len == 0.0)
                fail(p, "has zero length: a and b are the same point " + point(cps[i].a));
            if (len < kMinCheckpointLength)
                fail(p, "is " + jsonio::formatNumber(std::round(len * 1e4) / 1e4) + " m long; a checkpoint needs at least " +
                            jsonio::formatNumber(kMinCheckpointLength) + " m");
            for (std::size_t k = 0; k < i; ++k)
                if (segmentsIntersect(cps[i].a, cps[i].b, cps[k].a, cps[k].b))
                    // 1-based name beside the path (issue 23: one numbering convention).
                    fail(p, "crosses checkpoint " + std::to_string(k + 1) + " (/checkpoints/" + std::to_string(k) +
                                "); a car could cross both in one move");
        });
    }

    // Scenery: a kind of the library (an enum a coded level could still
    // push out of range), a place in the world, a turn, a sensible size.
    void scenery() {
        for (std::size_t i = 0; i < level_.scenery.size(); ++i) item([&] {
            const LevelScenery& s = level_.scenery[i];
            const std::string p = at("scenery", i);
            if (static_cast<std::size_t>(s.kind) >= sceneryKinds().size())
                fail(p + "/kind", "scenery kind " + std::to_string(static_cast<int>(s.kind)) + " is out of range");
            coordinate(s.position, p + "/position");
            angle(s.rotation_deg, p + "/rotation_deg");
            number(s.scale, {0.0, limits::kMaxSceneryScale, true, false}, p + "/scale");
        });
    }

    // Target times: each a positive time within a day, gold no slower than
    // silver, silver no slower than bronze (else the medals read backwards).
    void targetTimes() {
        if (!level_.target_times) return;
        item([&] {
            const LevelTargetTimes& t = *level_.target_times;
            const Range time{0.0, limits::kMaxTargetTime, true, false};
            number(t.gold_s, time, "/target_times/gold_s");
            number(t.silver_s, time, "/target_times/silver_s");
            number(t.bronze_s, time, "/target_times/bronze_s");
            if (t.predicted_lap_s != 0.0) number(t.predicted_lap_s, time, "/target_times/predicted_lap_s");
            if (t.silver_s < t.gold_s)
                fail("/target_times/silver_s", "must be at least gold_s (" + jsonio::formatNumber(t.gold_s) + " s), got " +
                                                   jsonio::formatNumber(t.silver_s));
            if (t.bronze_s < t.silver_s)
                fail("/target_times/bronze_s", "must be at least silver_s (" + jsonio::formatNumber(t.silver_s) +
                                                   " s), got " + jsonio::formatNumber(t.bronze_s));
        });
    }

    void drivingLine() {
        const LevelDrivingLine& d = level_.driving_line;
        if (d.points.empty()) return;
        item([&] { drivingLineChecks(d); });
    }

    void drivingLineChecks(const LevelDrivingLine& d) const {
        const std::string p = "/driving_line/points";
        if (d.points.size() < 3)
            fail(p, "needs at least 3 points, got " + std::to_string(d.points.size()));
        if (d.points.size() > limits::kMaxDrivingLinePoints)
            fail(p, "has " + std::to_string(d.points.size()) + " points; a driving line may have at most " +
                        std::to_string(limits::kMaxDrivingLinePoints));
        for (std::size_t i = 0; i < d.points.size(); ++i) coordinate(d.points[i], p + "/" + std::to_string(i));
        number(d.corner_radius, Range::positive(), "/driving_line/corner_radius");
        length(d.corner_radius, "/driving_line/corner_radius");
        const std::size_t n = d.points.size();
        for (std::size_t i = 0; i < n; ++i)
            if (d.points[i] == d.points[(i + n - 1) % n])
                fail(p + "/" + std::to_string(i),
                     i == 0 ? "is the same point as the last (the line closes itself)"
                            : "is the same point as the one before it " + point(d.points[i]));
        const auto corners = drivingLineCorners(d);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            const double leg = (d.points[j] - d.points[i]).length();
            const double need = corners[i].tangent_length + corners[j].tangent_length;
            if (need > leg * (1.0 + 1e-9))
                fail(p + "/" + std::to_string(i),
                     "the leg to corner " + std::to_string(j) + " is " + metres(leg) +
                         " m, too short for the arcs at both ends (" + metres(need) +
                         " m at corner_radius " + metres(d.corner_radius) + " m)");
        }
    }
};

}  // namespace

std::vector<LoadError> levelProblems(const LevelDef& level, const std::string& file_label) {
    return Validator(level, file_label).run();
}

void validateLevel(const LevelDef& level, const std::string& file_label) {
    std::vector<LoadError> problems = levelProblems(level, file_label);
    if (!problems.empty()) throw problems.front();
}

}  // namespace traction

#include "traction/editor/level_checks.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "traction/editor/level_tracks.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/racing_line.hpp"

namespace traction::editor {

namespace {

// Whether `s` is slower to drive on than `road`: by the racing line's own
// measure (surfaceSpeedScore: adhesion − 2·rolling resistance − 20·sink
// drag) and its tolerance, so what the check calls off the road is what the
// line planner leaves out of its fast corridor. (Adhesion, rolling
// resistance and sinking compared one by one called asphalt slower than the
// ice beside it, for its rolling resistance.)
bool slower(const SurfaceDef& s, const SurfaceDef& road) {
    const double here = surfaceSpeedScore(s.adhesion, s.rolling_resistance, s.sink_drag_per_mps);
    const double best = surfaceSpeedScore(road.adhesion, road.rolling_resistance, road.sink_drag_per_mps);
    return here < best - RacingLineConfig{}.surface_tolerance * std::fabs(best);
}

std::string at(Vec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", p.x, p.y);
    return buf;
}

// The road of a level: its tracks' surfaces and the surface beside the driving line.
class Road {
public:
    explicit Road(const LevelDef& level) : level_(level) {
        for (const LevelTrack& t : levelTracks(level))
            for (const ObjectRef& r : trackObjects(level, t.id))
                if (r.kind == ObjectKind::Region) track_regions_.push_back(r.index);
        if (!track_regions_.empty() || level.driving_line.points.size() >= 2)
            ground_ = std::make_unique<LevelGround>(level);
    }
    bool known() const { return ground_ != nullptr; }
    /// Why `p` is off the road ("outside the track", "on grass beside asphalt"), or "" when it is on it.
    std::string offRoad(Vec2 p) const {
        if (!ground_) return "";
        const SurfaceDef& here = *ground_->sample(p).surface;
        if (!track_regions_.empty()) {
            bool on = false;
            for (int k : track_regions_) on = on || distanceToShape(level_.regions[static_cast<std::size_t>(k)].shape, p) <= 0.0;
            if (!on) return "outside the track, on " + here.name;
        }
        const std::vector<Vec2>& line = level_.driving_line.points;
        if (line.size() < 2) return "";
        Vec2 best = line.front();
        double d = 1e300;
        for (std::size_t k = 0; k < line.size(); ++k) {
            const Vec2 a = line[k], b = line[(k + 1) % line.size()];
            const double e = distanceToSegment(p, a, b);
            if (e < d) {
                d = e;
                const Vec2 ab = b - a;
                const double len2 = dot(ab, ab);
                const double t = len2 > 0 ? std::fmax(0.0, std::fmin(1.0, dot(p - a, ab) / len2)) : 0.0;
                best = a + ab * t;
            }
        }
        const SurfaceDef& road = *ground_->sample(best).surface;
        if (slower(here, road)) return "on " + here.name + ", slower than the " + road.name + " of the road beside it";
        return "";
    }

private:
    const LevelDef& level_;
    std::vector<int> track_regions_;
    std::unique_ptr<LevelGround> ground_;
};

// Where the lines of segments ab and cd cross (the four ends' middle when
// they are parallel).
Vec2 whereSegmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const Vec2 r = b - a, s = d - c;
    const double den = r.x * s.y - r.y * s.x;
    if (std::fabs(den) < 1e-12) return (a + b + c + d) * 0.25;
    const double t = ((c.x - a.x) * s.y - (c.y - a.y) * s.x) / den;
    return a + r * t;
}

// The first place a closed polyline crosses itself, or none.
std::optional<Vec2> crossing(std::vector<Vec2> pts) {
    // findSelfIntersection wants no two consecutive points equal.
    std::vector<Vec2> p;
    for (Vec2 q : pts)
        if (p.empty() || (q - p.back()).length() > 1e-9) p.push_back(q);
    while (p.size() > 1 && (p.front() - p.back()).length() <= 1e-9) p.pop_back();
    if (p.size() < 4) return std::nullopt;
    const EdgePair e = findSelfIntersection(p);
    if (!e.found()) return std::nullopt;
    const std::size_t n = p.size();
    const Vec2 a = p[static_cast<std::size_t>(e.first)], b = p[(static_cast<std::size_t>(e.first) + 1) % n];
    const Vec2 c = p[static_cast<std::size_t>(e.second)], d = p[(static_cast<std::size_t>(e.second) + 1) % n];
    return whereSegmentsMeet(a, b, c, d);
}

}  // namespace

std::vector<DesignWarning> crossingWarnings(const LevelDef& level) {
    std::vector<DesignWarning> out;
    bool line_is_a_tracks = false;
    for (const LevelTrack& t : levelTracks(level)) {
        std::vector<Vec2> centre;
        for (const TrackSample& s : sampleCentreline(t.spec.controls, 2.0)) centre.push_back(s.p);
        const auto x = crossing(centre);
        line_is_a_tracks = line_is_a_tracks || t.lap;
        if (!x) continue;
        std::string where;
        for (const ObjectRef& r : trackObjects(level, t.id))
            if (r.kind == ObjectKind::Region) {
                where = "/regions/" + std::to_string(r.index);
                break;
            }
        out.push_back({where, *x,
                       "track " + std::to_string(t.id) + "'s centreline crosses itself at " + at(*x) +
                           ": the two roads meet flat there (a level has no bridges), so cars on one drive across "
                           "the other"});
    }
    // The driving line of a level without a track of its own (a track's line follows its centreline).
    if (!line_is_a_tracks)
        if (const auto x = crossing(level.driving_line.points))
            out.push_back({"/driving_line", *x,
                           "the driving line crosses itself at " + at(*x) +
                               ": the lap meets itself flat there (a level has no bridges)"});
    return out;
}

std::vector<DesignWarning> outerWallWarnings(const LevelDef& level) {
    std::vector<DesignWarning> out;
    // The lines a lap runs along: each track's centreline, else the driving line.
    struct Lap {
        std::string what;
        std::vector<Vec2> points;
    };
    std::vector<Lap> laps;
    std::vector<char> track_wall(level.walls.size(), 0);
    for (const LevelTrack& t : levelTracks(level)) {
        Lap lap{"track " + std::to_string(t.id) + "'s centreline", {}};
        for (const TrackSample& s : sampleCentreline(t.spec.controls, 2.0)) lap.points.push_back(s.p);
        laps.push_back(std::move(lap));
        for (const ObjectRef& r : trackObjects(level, t.id))
            if (r.kind == ObjectKind::Wall) track_wall[static_cast<std::size_t>(r.index)] = 1;
    }
    if (laps.empty() && level.driving_line.points.size() >= 2) laps.push_back({"the driving line", level.driving_line.points});
    for (std::size_t k = 0; k < level.walls.size(); ++k) {
        const LevelWall& w = level.walls[k];
        if (!w.loop || w.points.size() < 3 || track_wall[k]) continue;
        for (const Lap& lap : laps) {
            const std::size_t n = lap.points.size();
            std::vector<char> inside(n);
            std::size_t in = 0;
            for (std::size_t i = 0; i < n; ++i) in += inside[i] = pointInPolygon(w.points, lap.points[i]) ? 1 : 0;
            // Wholly inside: the wall encloses the lap; wholly outside: a
            // building or a walled-off field beside it, not an outer wall.
            if (in == 0 || in == n) continue;
            // Where the lap first goes out through the wall (from a point
            // inside to the next outside), at the wall's edge it crosses.
            std::size_t i = 0;
            while (!(inside[i] && !inside[(i + 1) % n])) ++i;
            const Vec2 a = lap.points[i], b = lap.points[(i + 1) % n];
            Vec2 where = (a + b) * 0.5;
            for (std::size_t e = 0; e < w.points.size(); ++e) {
                const Vec2 c = w.points[e], d = w.points[(e + 1) % w.points.size()];
                if (!segmentsIntersect(a, b, c, d)) continue;
                where = whereSegmentsMeet(a, b, c, d);
                break;
            }
            std::size_t exits = 0;
            for (std::size_t j = 0; j < n; ++j) exits += inside[j] && !inside[(j + 1) % n];
            out.push_back({"/walls/" + std::to_string(k), where,
                           "wall " + std::to_string(k + 1) + " (/walls/" + std::to_string(k) +
                               "), the level's outer wall, does not enclose " + lap.what + ": it runs out through the wall at " +
                               at(where) + (exits > 1 ? " (and at " + std::to_string(exits - 1) + " more place(s))" : "") +
                               ", so the wall stands across the road"});
        }
    }
    return out;
}

std::vector<DesignWarning> gridWarnings(const LevelDef& level, const std::vector<Pose>& places) {
    std::vector<DesignWarning> out;
    const Road road(level);
    if (!road.known()) return out;
    const std::size_t spawns = level.spawns.size();
    for (std::size_t k = 0; k < places.size(); ++k) {
        const Vec2 p = places[k].position;
        const std::string why = road.offRoad(p);
        if (why.empty()) continue;
        if (k < spawns)
            out.push_back({"/spawns/" + std::to_string(k), p,
                           "spawn " + std::to_string(k + 1) + " at " + at(p) + " is off the road: " + why});
        else
            out.push_back({"/spawns", p,
                           "grid place " + std::to_string(k + 1) + " (a race of " + std::to_string(places.size()) +
                               " cars puts it behind the spawns) at " + at(p) + " is off the road: " + why});
    }
    return out;
}

std::vector<DesignWarning> racingLineWarnings(const LevelDef& level, const std::vector<Vec2>& line) {
    std::vector<DesignWarning> out;
    const Road road(level);
    if (!road.known() || line.size() < 2) return out;
    const std::size_t n = line.size();
    std::vector<std::string> why(n);
    for (std::size_t k = 0; k < n; ++k) why[k] = road.offRoad(line[k]);
    // Start where the line is on the road, so a stretch over the end of the list is one.
    std::size_t start = 0;
    while (start < n && !why[start].empty()) ++start;
    if (start == n) {
        out.push_back({"", line.front(), "the racing line is off the road all the way round: " + why.front()});
        return out;
    }
    for (std::size_t i = 0; i < n;) {
        const std::size_t k = (start + i) % n;
        if (why[k].empty()) {
            ++i;
            continue;
        }
        // A stretch off the road, from k while off (it ends before `start`,
        // which is on), with half the way to the points on the road either
        // side: a single point off counts half its two segments.
        std::size_t m = i;
        for (; m + 1 < n && !why[(start + m + 1) % n].empty(); ++m) {}
        double length = 0.0;
        for (std::size_t j = i; j < m; ++j) length += (line[(start + j + 1) % n] - line[(start + j) % n]).length();
        length += 0.5 * (line[k] - line[(start + i + n - 1) % n]).length();
        length += 0.5 * (line[(start + m + 1) % n] - line[(start + m) % n]).length();
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f m", length);
        out.push_back({"", line[k],
                       "the racing line leaves the road at " + at(line[k]) + " for " + buf + ": " + why[k] +
                           " (the AI and laptime drive it there)"});
        i = m + 1;
    }
    return out;
}

std::vector<DesignWarning> designWarnings(const LevelDef& level) {
    std::vector<DesignWarning> out = crossingWarnings(level);
    for (DesignWarning& w : outerWallWarnings(level)) out.push_back(std::move(w));
    std::vector<Pose> spawns;
    for (const LevelSpawn& s : level.spawns) spawns.push_back({s.position, 0.0});
    for (DesignWarning& w : gridWarnings(level, spawns)) out.push_back(std::move(w));
    return out;
}

}  // namespace traction::editor

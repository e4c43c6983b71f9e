// `traction check LEVEL.json|NAME… [--strict] [--quiet]`: loads and validates
// each level (a path or a bundled name) and prints a short summary (regions,
// surfaces and the area each covers, walls, obstacles, spawns, checkpoints,
// the driving line) and its drivability warnings (traction/level_drivability.hpp),
// or the error naming the file and JSON path. Exit 0 when every file is valid,
// 2 when any is not or no file is given, 1 with --strict when one has warnings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "traction/level_drivability.hpp"
#include "traction/level_driving_line.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"

namespace traction::cli {

namespace {

// Area is counted by sampling the centres of square cells this wide, m: half
// a metre resolves a 14 m street to 28 samples, and a 400 m level to 640,000.
// A larger level is sampled more coarsely, so that the count stays at most
// kMaxAreaSamples (a 20 km level at the world extent: 10 m cells).
constexpr double kAreaResolution = 0.5;
constexpr double kMaxAreaSamples = 4e6;
// The driving line's clearance tests each sample of the line against every
// wall segment and obstacle: at most this many tests (the line is sampled
// every half metre or, with many walls, more coarsely).
constexpr double kMaxClearanceTests = 1e8;

std::string point(Vec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "[%g, %g]", p.x, p.y);
    return buf;
}

const char* kindName(ShapeKind k) {
    switch (k) {
        case ShapeKind::Polygon: return "polygon";
        case ShapeKind::Circle: return "circle";
        case ShapeKind::Rect: return "rect";
    }
    return "?";
}

// Where play happens: inside an odd number of loop walls (inside the outer
// wall, outside the blocks in it), or, with no loop walls, the bounds of
// everything in the level; the box is what gets sampled.
struct PlayArea {
    Aabb box;
    bool has_loops = false;
};

PlayArea playArea(const LevelDef& level) {
    PlayArea a;
    for (const LevelWall& w : level.walls)
        if (w.loop) {
            a.has_loops = true;
            for (Vec2 p : w.points) a.box.add(p);
        }
    if (a.has_loops) return a;
    for (const LevelRegion& r : level.regions) a.box.add(shapeBounds(r.shape));
    for (const LevelWall& w : level.walls)
        for (Vec2 p : w.points) a.box.add(p);
    for (const LevelSpawn& s : level.spawns) a.box.add(s.position);
    return a;
}

// Crossings of the horizontal line at y with every loop wall's edges, sorted:
// between the 1st and 2nd, 3rd and 4th, … a point is in play (half-open in y,
// the same rule as pointInPolygon's crossing count).
void rowCrossings(const LevelDef& level, double y, std::vector<double>& xs) {
    xs.clear();
    for (const LevelWall& w : level.walls) {
        if (!w.loop) continue;
        const std::size_t n = w.points.size();
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const Vec2 a = w.points[j], b = w.points[i];
            if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
    }
    std::sort(xs.begin(), xs.end());
}

void printSummary(const std::string& file, const LevelDef& level) {
    const LevelGround ground(level);
    const auto& surfaces = ground.surfaces();
    std::printf("%s: \"%s\"\n", file.c_str(), level.name.c_str());

    const PlayArea area = playArea(level);
    std::printf("  size: %.0f m x %.0f m (%s)\n", area.box.max.x - area.box.min.x,
                area.box.max.y - area.box.min.y,
                area.has_loops ? "loop walls' bounds" : "bounds of regions, walls and spawns");

    std::size_t added = surfaces.size() - builtinSurfaces().size();
    std::printf("  surfaces: default %s; %zu built in", surfaces[static_cast<std::size_t>(level.default_surface)].name.c_str(),
                builtinSurfaces().size());
    if (added > 0) {
        std::printf(", %zu added:", added);
        for (std::size_t i = builtinSurfaces().size(); i < surfaces.size(); ++i)
            std::printf(" %s", surfaces[i].name.c_str());
    }
    std::printf("\n");

    std::size_t kinds[3] = {0, 0, 0}, sloped = 0;
    for (const LevelRegion& r : level.regions) {
        ++kinds[static_cast<int>(r.shape.kind)];
        if (r.has_slope) ++sloped;
    }
    std::printf("  regions: %zu (%zu %s, %zu %s, %zu %s), %zu sloped\n", level.regions.size(), kinds[0],
                kindName(ShapeKind::Polygon), kinds[1], kindName(ShapeKind::Circle), kinds[2],
                kindName(ShapeKind::Rect), sloped);

    // Area per surface over the play area, by sampling.
    std::vector<std::size_t> count(surfaces.size(), 0);
    std::size_t total = 0;
    std::vector<double> xs;
    // A valid level lies within the world extent, so the counts below are
    // small whole numbers before any cast; an empty box samples nothing.
    const double width = std::max(0.0, area.box.max.x - area.box.min.x);
    const double height = std::max(0.0, area.box.max.y - area.box.min.y);
    double resolution = kAreaResolution;
    if ((width / resolution) * (height / resolution) > kMaxAreaSamples)
        resolution = std::sqrt(width * height / kMaxAreaSamples);
    const double columns_wanted = std::ceil(width / resolution), rows_wanted = std::ceil(height / resolution);
    if (!(columns_wanted * rows_wanted <= 2.0 * kMaxAreaSamples + columns_wanted + rows_wanted + 1.0))
        throw std::invalid_argument("level bounds too large to sample");
    const int columns = static_cast<int>(columns_wanted);
    const int rows = static_cast<int>(rows_wanted);
    for (int iy = 0; iy < rows; ++iy) {
        const double y = area.box.min.y + (iy + 0.5) * resolution;
        if (area.has_loops) rowCrossings(level, y, xs);
        std::size_t next = 0;
        bool inside = false;
        for (int ix = 0; ix < columns; ++ix) {
            const double x = area.box.min.x + (ix + 0.5) * resolution;
            if (area.has_loops) {
                while (next < xs.size() && xs[next] < x) {
                    inside = !inside;
                    ++next;
                }
                if (!inside) continue;
            }
            const GroundSample s = ground.sample({x, y});
            ++count[static_cast<std::size_t>(s.surface - surfaces.data())];
            ++total;
        }
    }
    const double cell_area = resolution * resolution;
    std::printf("  area per surface (%s, sampled every %.1f m): %.0f m²\n",
                area.has_loops ? "inside the walls" : "in the bounds", resolution, static_cast<double>(total) * cell_area);
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        if (count[i] == 0) continue;
        std::printf("    %-14s %9.0f m²  %5.1f %%\n", surfaces[i].name.c_str(), static_cast<double>(count[i]) * cell_area,
                    total ? 100.0 * static_cast<double>(count[i]) / static_cast<double>(total) : 0.0);
    }

    std::size_t loops = 0, segments = 0;
    for (const LevelWall& w : level.walls) {
        if (w.loop) ++loops;
        segments += w.loop ? w.points.size() : w.points.size() - 1;
    }
    std::printf("  walls: %zu (%zu closed loops, %zu open chains), %zu segments\n", level.walls.size(), loops,
                level.walls.size() - loops, segments);
    std::size_t dynamic = 0;
    for (const LevelObstacle& o : level.obstacles)
        if (o.mass_kg > 0.0) ++dynamic;
    std::printf("  obstacles: %zu (%zu static, %zu dynamic)\n", level.obstacles.size(),
                level.obstacles.size() - dynamic, dynamic);
    std::printf("  spawns: %zu:", level.spawns.size());
    for (std::size_t i = 0; i < level.spawns.size(); ++i)
        std::printf("%s %s facing %g°", i ? "," : "", point(level.spawns[i].position).c_str(),
                    level.spawns[i].heading_deg);
    std::printf("\n");
    double cp_min = 1e300;
    for (const LevelCheckpoint& c : level.checkpoints) cp_min = std::min(cp_min, (c.b - c.a).length());
    std::printf("  checkpoints: %zu", level.checkpoints.size());
    if (!level.checkpoints.empty()) std::printf(" (shortest %.1f m)", cp_min);
    std::printf("\n");
    // The optional sections, only when the level has them (drawn or shown, never simulated).
    if (!level.scenery.empty()) {
        std::vector<std::size_t> per_kind(sceneryKinds().size());
        for (const LevelScenery& p : level.scenery) ++per_kind.at(static_cast<std::size_t>(p.kind));
        std::printf("  scenery: %zu (no contact):", level.scenery.size());
        for (const SceneryKindDef& d : sceneryKinds())
            if (per_kind[static_cast<std::size_t>(d.kind)]) std::printf(" %zu %s", per_kind[static_cast<std::size_t>(d.kind)], d.name);
        std::printf("\n");
    }
    if (level.target_times) {
        const LevelTargetTimes& t = *level.target_times;
        std::printf("  target times: gold %.2f s, silver %.2f s, bronze %.2f s", t.gold_s, t.silver_s, t.bronze_s);
        if (t.predicted_lap_s > 0.0) std::printf(" (from a predicted lap of %.2f s%s%s)", t.predicted_lap_s, t.vehicle.empty() ? "" : " with ", t.vehicle.c_str());
        std::printf("\n");
    }

    const LevelDrivingLine& line = level.driving_line;
    if (line.points.empty()) {
        std::printf("  driving line: none\n");
        return;
    }
    // How much room the line leaves: its closest approach to any wall or obstacle.
    double clearance = 1e300;
    double tested = static_cast<double>(level.obstacles.size());
    for (const LevelWall& w : level.walls) tested += static_cast<double>(w.points.size());
    const double step = std::max(0.5, drivingLineLength(line) * tested / kMaxClearanceTests);
    for (Vec2 p : drivingLinePath(line, step)) {
        for (const LevelWall& w : level.walls) {
            const std::size_t n = w.points.size();
            for (std::size_t i = 0; i + 1 < n + (w.loop ? 1 : 0); ++i)
                clearance = std::min(clearance, distanceToSegment(p, w.points[i], w.points[(i + 1) % n]));
        }
        for (const LevelObstacle& o : level.obstacles)
            clearance = std::min(clearance, distanceToShape(o.shape, p));
    }
    std::printf("  driving line: %zu corners at radius %g m, %.0f m a lap, closest wall or obstacle %.1f m\n",
                line.points.size(), line.corner_radius, drivingLineLength(line), clearance);
}

}  // namespace

const char* const kCheckUsage =
    "usage: traction check LEVEL.json|NAME... [--strict] [--quiet]\n"
    "  prints each level's summary and its drivability warnings, or its errors (exit 2)\n"
    "  --strict   exit 1 when a level has warnings\n"
    "  --quiet    warnings and errors only, no summary\n";

int checkCommand(const Args& args) {
    std::vector<std::string> files;
    bool strict = false, quiet = false;
    for (const std::string& a : args) {
        if (a == "--strict") strict = true;
        else if (a == "--quiet") quiet = true;
        else if (!a.empty() && a[0] == '-') throw UsageError("unknown option \"" + a + "\"");
        else files.push_back(a);
    }
    if (files.empty()) {
        std::fputs(kCheckUsage, stderr);
        return 2;
    }
    int rc = 0;
    for (const std::string& file : files) {
        try {
            const LevelDef level = loadLevel(file);
            if (!quiet) printSummary(file, level);
            const std::vector<LevelWarning> warnings = drivabilityWarnings(level);
            for (const LevelWarning& w : warnings)
                std::printf("%s: warning: %s: %s\n", file.c_str(), w.where.c_str(), w.detail.c_str());
            if (!warnings.empty() && strict && rc == 0) rc = 1;
        } catch (const LoadError& e) {
            std::fprintf(stderr, "%s\n", e.what());
            rc = 2;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
            rc = 2;
        }
    }
    return rc;
}

}  // namespace traction::cli

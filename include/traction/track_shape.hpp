#pragma once
// A circuit from its centreline: the pure geometry behind the editor's track
// tool. A closed centripetal Catmull-Rom spline runs through the designer's
// control points (each with its own width) and is sampled evenly along its
// length; offsets of it give the track surface's edges and the walls, and
// stations along it the checkpoints, the driving line and the grid.
// Metres and degrees; no UI, so every rule is testable alone. The level
// layer's, since both the editor's track tool and the level generator
// (traction/level_generate.hpp) build tracks with it. No libm transcendental
// (physics/portable_math.hpp), so a track is the same bits on every machine.
#include <string>
#include <utility>
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"

namespace traction {

/// One control point of a centreline: where it is and how wide the track is there.
struct TrackControl {
    Vec2 point;            ///< m
    double width_m = 14.0; ///< the driven surface's full width, m, > 0

    bool operator==(const TrackControl& o) const { return point == o.point && width_m == o.width_m; }
};

/// What the track tool makes from a centreline.
struct TrackSpec {
    std::vector<TrackControl> controls;  ///< in driving order, closed (the last joins the first); at least 3
    double margin_m = 2.0;  ///< from the surface's edge out to the wall on each side, m, ≥ 0
    int checkpoints = 8;    ///< evenly spaced, 2..100; the last is the finish, at the first control point
    int spawns = 4;         ///< the grid, two abreast just ahead of the finish, 0..32

    bool operator==(const TrackSpec& o) const {
        return controls == o.controls && margin_m == o.margin_m && checkpoints == o.checkpoints && spawns == o.spawns;
    }
};

/// A station on the sampled centreline.
struct TrackSample {
    Vec2 p;              ///< on the centreline, m
    Vec2 dir;            ///< unit tangent, the way round
    double width_m = 0;  ///< the surface's full width there, m
    double s_m = 0;      ///< distance along the centreline from the first control point, m
};

/// The point of the closed spline between control points `segment` and
/// `segment + 1` at parameter `u` in [0, 1] (0: the control point itself).
Vec2 splinePoint(const std::vector<TrackControl>& controls, int segment, double u);

/// The closed centreline sampled about every `step_m` metres (at least 8
/// stations, at most 20,000), starting at the first control point. Repeated
/// neighbouring control points count once; fewer than 3 distinct give none.
std::vector<TrackSample> sampleCentreline(const std::vector<TrackControl>& controls, double step_m);

/// A closed polyline with its small self-crossings cut out: where the inside
/// edge of a tight corner folds over itself (offset further than the corner's
/// radius) the fold is replaced by the point where it crosses. Crossings
/// further apart than a quarter of the loop are left (the track itself
/// crosses: the level check names it).
std::vector<Vec2> removeFolds(std::vector<Vec2> loop);

/// The offset of the sampled centreline by half its width plus `extra_m`,
/// to the left of the way round (`side` +1) or the right (−1), folds removed,
/// rounded to the centimetre, points closer than 5 cm merged.
std::vector<Vec2> offsetLoop(const std::vector<TrackSample>& samples, double extra_m, double side);

/// Everything the track tool adds to a level, in level terms.
struct TrackGeometry {
    std::vector<std::vector<Vec2>> surface;  ///< the track surface as two polygons (the ring cut across at the finish and half way)
    std::vector<Vec2> left_wall, right_wall; ///< loop walls, margin_m beyond each edge
    std::vector<Vec2> line;                  ///< driving line corners, in driving order
    double line_radius_m = 0;                ///< its corner radius, m
    std::vector<std::pair<Vec2, Vec2>> checkpoints;  ///< ends, in crossing order; the last is the finish
    std::vector<std::pair<Vec2, double>> spawns;     ///< position (m) and heading (deg), pole first
    double length_m = 0;                     ///< of the centreline
    std::string problem;                     ///< why nothing could be made ("" when it could)
};

/// Builds the track. Out-of-range counts and margins are clamped; a
/// centreline of fewer than 3 distinct points, a width that is not a positive
/// number or a grid that does not fit before the first checkpoint gives an
/// empty geometry with `problem` saying why.
TrackGeometry buildTrack(const TrackSpec& spec);

/// Where the grid's spawn `k` stands, m along the centreline past the finish,
/// and across it (left positive), for a track `width_m` wide: two abreast,
/// 8 m between rows, the right-hand column 4 m behind, the last row's back
/// 6 m ahead of the finish line.
std::pair<double, double> gridSlot(int k, int spawns, double width_m);

/// A track's geometry as level objects: its two surface polygons painted
/// with `surface` (an index into the level's surfaces), its two loop walls,
/// its checkpoints, its grid of spawns and its driving line (no notes).
struct TrackPieces {
    std::vector<LevelRegion> regions;
    std::vector<LevelWall> walls;
    std::vector<LevelCheckpoint> checkpoints;
    std::vector<LevelSpawn> spawns;
    LevelDrivingLine driving_line;
};
TrackPieces trackPieces(const TrackGeometry& geometry, int surface);

}  // namespace traction

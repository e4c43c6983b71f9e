#pragma once
// A level's driving line (LevelDef::driving_line) as a path a scripted driver
// can follow: straight legs between the corner points, each corner rounded by
// an arc of corner_radius tangent to both legs. Pure geometry, metres.
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"

namespace traction {

/// One rounded corner: the arc runs from `entry` on the incoming leg to `exit`
/// on the outgoing one, round `center`.
struct DrivingCorner {
    Vec2 corner;                  ///< the point given in the file, m
    Vec2 entry, exit, center;     ///< m
    double turn_rad = 0.0;        ///< heading change, > 0 turning left (counter-clockwise)
    double tangent_length = 0.0;  ///< distance from the corner to entry and to exit, m
};

/// The corners of a closed line of at least 3 distinct points; empty otherwise.
/// Consecutive equal points give a zero-length leg and are not supported.
std::vector<DrivingCorner> drivingLineCorners(const LevelDrivingLine& line);

/// The rounded, closed line as points about step_m apart (arcs in steps of at
/// most step_m), starting at the first corner's exit; the last point is not
/// repeated. Empty when the line has fewer than 3 points.
std::vector<Vec2> drivingLinePath(const LevelDrivingLine& line, double step_m = 1.0);

/// Length of the rounded, closed line, m.
double drivingLineLength(const LevelDrivingLine& line);

}  // namespace traction

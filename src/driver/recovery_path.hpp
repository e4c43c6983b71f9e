#pragma once
// A way back to the racing line for a car that cannot reach it directly (a
// dead end, the wrong side of a wall, facing backwards, across a narrow road):
// a search over the car's poses on the level's free space (the racing line's
// clearance grid, FreeSpace), with the moves a car has at a walking pace —
// forward or in reverse, at full lock either way or straight — so what it
// finds is a many-point turn where the road is too narrow to turn in one.
// Hybrid A* (Dolgov, Thrun, Montemerlo, Diebel 2008) with the distance to the
// line round the walls (a Dijkstra search on the grid from the line's cells)
// as its heuristic. Pure geometry, no World; the driver plans again from
// where it is every few tenths of a second and drives the first move.
#include <cstdint>
#include <vector>

#include "traction/racing_line.hpp"
#include "traction/vec2.hpp"

namespace traction::driver_detail {

/// The car as the search sees it (metres, radians).
struct PathCar {
    double length_m = 3.9;
    double width_m = 2.0;
    double wheelbase_m = 2.6;
    double max_steer_rad = 0.5;  ///< the front wheels' lock
    /// What a change of direction costs, m of driving (stopping and starting
    /// again: more on ice, where both take seconds).
    double switch_cost_m = 3.0;
    /// How many times tighter than full lock's circle it turns going
    /// forward at full lock (1: as the wheels point; on ice a rear-driven car
    /// on the throttle slides round much tighter: 3 measured on ice_hairpin).
    double forward_turn_gain = 1.0;
};

/// How far either way of the car the search looks, m.
inline constexpr double kPathWindow = 40.0;

/// What the search found: the first move of the way and the way's shape.
struct PathMove {
    bool found = false;     ///< a way to the line was found
    bool at_line = false;   ///< the car is on the line already, facing along it
    int direction = 0;      ///< +1 forward, −1 in reverse (the first move)
    double steer = 0.0;     ///< −1..1 of the lock, + turning left (the first move)
    double first_leg_m = 0.0;  ///< how far it goes in this direction before the next change, m
    int legs = 0;           ///< direction changes along the way, plus one
    double length_m = 0.0;  ///< the way's length, m
    int expanded = 0;       ///< poses the search opened
};

/// The search's storage, reused from one plan to the next.
struct PathScratch {
    std::vector<float> field;       ///< distance to the line round the walls, m, in the window
    std::vector<int> label;         ///< the station each window cell's distance leads to
    struct Node {
        float x, y, heading, g;
        std::int32_t parent;
        std::int8_t direction, steer;
    };
    std::vector<Node> nodes;
    std::vector<std::pair<float, std::int32_t>> open;
    std::vector<std::uint64_t> keys;  ///< the visited poses' bins (open addressing)
    std::vector<float> best;          ///< the cost each bin was reached at
    std::vector<std::uint32_t> stamp;
    std::uint32_t generation = 0;
};

/// The first move toward the line from `position`/`heading` (radians, 0
/// facing +x): the way joins the line at any of its stations within the
/// search's window (kPathWindow either way), facing along it.
/// `moving` is the way the car goes now (+1 forward, −1 in reverse, 0
/// standing): a way that starts the other way pays for the change.
PathMove planRecoveryPath(const RacingLine& line, const PathCar& car, Vec2 position, double heading_rad,
                          int moving, PathScratch& scratch);

}  // namespace traction::driver_detail

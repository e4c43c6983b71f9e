// The way back to the line (src/driver/recovery_path.hpp) on its own: a
// level's free space and racing line, a pose, the first move of the way.
#include <gtest/gtest.h>

#include <map>

#include "driver/recovery_path.hpp"
#include "drive_helpers.hpp"
#include "traction/physics/constants.hpp"
#include "traction/speed_plan.hpp"

namespace traction {
namespace {

struct Planned {
    driver_detail::PathMove move;
    driver_detail::PathCar car;
};

Planned planFrom(const std::string& level_name, Vec2 at, double heading_deg) {
    const LevelDef level = loadLevel(test::levelPath(level_name));
    const VehicleDef def = loadVehicle("buggy");
    static std::map<std::string, std::shared_ptr<const RaceCourse>> courses;
    auto& course = courses[level_name];
    if (!course) course = computeCourse(level, def);
    Planned p;
    p.car = {def.body.length_m, def.body.width_m, def.body.wheelbase(), physics::degToRad(def.steering.max_angle_deg)};
    driver_detail::PathScratch scratch;
    p.move = driver_detail::planRecoveryPath(course->line, p.car, at, physics::degToRad(heading_deg), 0, scratch);
    return p;
}

TEST(RecoveryPath, TheLinesFreeSpaceIsTheLevelsClearance) {
    const LevelDef level = loadLevel(test::levelPath("dead_end"));
    const RacingLine line = computeRacingLine(level, 2.0);
    ASSERT_FALSE(line.free_space.empty());
    // The dead-end street's middle, 4 m from either side wall (less the
    // grid's half-diagonal slack), and a point inside a wall's cell.
    EXPECT_NEAR(line.free_space.clearanceAt({104.0, 25.0}), 4.0 - 0.355, 0.3);
    EXPECT_LT(line.free_space.clearanceAt({100.0, 25.0}), 0.3);
    EXPECT_EQ(line.free_space.clearanceAt({-1000.0, 0.0}), 0.0);
}

TEST(RecoveryPath, OutOfADeadEndItBacksOut) {
    // Facing the end of a street narrower than its turning circle: the
    // first move is in reverse, and the way has at least two legs.
    const Planned p = planFrom("dead_end", {104.0, 14.0}, -90.0);
    ASSERT_TRUE(p.move.found) << "opened " << p.move.expanded;
    const Planned wall = planFrom("dead_end", {104.6, 12.4}, -91.0);  // its nose 0.45 m from the end
    EXPECT_TRUE(wall.move.found);
    EXPECT_EQ(wall.move.direction, -1);
    EXPECT_EQ(p.move.direction, -1);
    EXPECT_GE(p.move.legs, 2);
    EXPECT_GT(p.move.length_m, 25.0);  // out of the street (26 m) and onto the line
    EXPECT_LT(p.move.length_m, 90.0);
}

TEST(RecoveryPath, OnTheLineFacingAlongItThereIsNothingToDo) {
    const LevelDef level = loadLevel(test::levelPath("dead_end"));
    const RacingLine line = computeRacingLine(level, 2.0);
    std::size_t i = 0;  // the station nearest (80, 47): on the south straight
    for (std::size_t k = 0; k < line.size(); ++k)
        if ((line.points[k] - Vec2{80.0, 47.0}).length() < (line.points[i] - Vec2{80.0, 47.0}).length()) i = k;
    const double along = std::atan2(line.tangents[i].y, line.tangents[i].x) / physics::degToRad(1.0);
    const Planned p = planFrom("dead_end", line.points[i], along);
    const Planned q = planFrom("dead_end", line.points[i], along + 180.0);
    EXPECT_TRUE(p.move.at_line);
    EXPECT_FALSE(q.move.at_line);
    EXPECT_TRUE(q.move.found);
    EXPECT_GE(q.move.legs, 2);  // a 14 m road, a 10.7 m circle: no U-turn in one
}

}  // namespace
}  // namespace traction

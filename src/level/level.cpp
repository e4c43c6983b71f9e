#include "traction/level.hpp"

namespace traction {

int LevelDef::findSurface(const std::string& surface_name) const {
    for (std::size_t i = 0; i < surfaces.size(); ++i)
        if (surfaces[i].name == surface_name) return static_cast<int>(i);
    return -1;
}

// Only the members of the shape's kind count: a rect's unused points do not
// make two equal rects differ.
bool operator==(const LevelShape& a, const LevelShape& b) {
    if (a.kind != b.kind) return false;
    switch (a.kind) {
        case ShapeKind::Polygon: return a.points == b.points;
        case ShapeKind::Circle: return a.center == b.center && a.radius == b.radius;
        case ShapeKind::Rect: return a.center == b.center && a.size == b.size && a.angle_deg == b.angle_deg;
    }
    return false;
}

bool operator==(const LevelSlope& a, const LevelSlope& b) {
    return a.grade_deg == b.grade_deg && a.downhill_deg == b.downhill_deg;
}

bool operator==(const LevelRamp& a, const LevelRamp& b) {
    return a.angle_deg == b.angle_deg && a.heading_deg == b.heading_deg;
}

bool operator==(const LevelRegion& a, const LevelRegion& b) {
    return a.name == b.name && a.surface == b.surface && a.shape == b.shape && a.has_slope == b.has_slope &&
           (!a.has_slope || a.slope == b.slope) && a.has_ramp == b.has_ramp && (!a.has_ramp || a.ramp == b.ramp) &&
           a.notes == b.notes;
}

bool operator==(const LevelWall& a, const LevelWall& b) {
    return a.points == b.points && a.loop == b.loop && a.filter == b.filter && a.friction == b.friction &&
           a.restitution == b.restitution && a.height_m == b.height_m && a.notes == b.notes;
}

CollisionFilter obstacleFilter(const LevelObstacle& o) {
    const std::uint16_t own = o.mass_kg > 0.0 ? kCategoryProp : kCategoryStatic;
    return {o.category != 0 ? o.category : own, o.mask};
}

bool operator==(const LevelObstacle& a, const LevelObstacle& b) {
    return a.shape == b.shape && a.mass_kg == b.mass_kg && a.friction == b.friction &&
           a.ground_friction == b.ground_friction && a.restitution == b.restitution && a.category == b.category &&
           a.mask == b.mask && a.height_m == b.height_m && a.notes == b.notes;
}

bool operator==(const LevelSpawn& a, const LevelSpawn& b) {
    return a.position == b.position && a.heading_deg == b.heading_deg && a.notes == b.notes;
}

bool operator==(const LevelCheckpoint& a, const LevelCheckpoint& b) {
    return a.a == b.a && a.b == b.b && a.notes == b.notes;
}

bool operator==(const LevelTrigger& a, const LevelTrigger& b) {
    return a.name == b.name && a.shape == b.shape && a.notes == b.notes;
}

bool operator==(const LevelDrivingLine& a, const LevelDrivingLine& b) {
    return a.points == b.points && a.corner_radius == b.corner_radius && a.notes == b.notes;
}

bool operator==(const LevelDef& a, const LevelDef& b) {
    return a.name == b.name && a.surfaces == b.surfaces && a.default_surface == b.default_surface &&
           a.regions == b.regions && a.walls == b.walls && a.obstacles == b.obstacles && a.spawns == b.spawns &&
           a.checkpoints == b.checkpoints && a.triggers == b.triggers && a.driving_line == b.driving_line && a.notes == b.notes &&
           a.surface_notes == b.surface_notes;
}

}  // namespace traction

#include "traction/level.hpp"

#include <cmath>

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

bool operator==(const LevelScenery& a, const LevelScenery& b) {
    return a.kind == b.kind && a.position == b.position && a.rotation_deg == b.rotation_deg && a.scale == b.scale &&
           a.notes == b.notes;
}

bool operator==(const LevelTargetTimes& a, const LevelTargetTimes& b) {
    return a.gold_s == b.gold_s && a.silver_s == b.silver_s && a.bronze_s == b.bronze_s &&
           a.predicted_lap_s == b.predicted_lap_s && a.vehicle == b.vehicle && a.notes == b.notes;
}

const char* medalName(Medal m) {
    switch (m) {
        case Medal::Gold: return "gold";
        case Medal::Silver: return "silver";
        case Medal::Bronze: return "bronze";
        case Medal::None: break;
    }
    return "none";
}

Medal medalFor(const LevelTargetTimes& t, double lap_s) {
    if (!(lap_s > 0.0)) return Medal::None;
    if (lap_s <= t.gold_s) return Medal::Gold;
    if (lap_s <= t.silver_s) return Medal::Silver;
    if (lap_s <= t.bronze_s) return Medal::Bronze;
    return Medal::None;
}

LevelTargetTimes targetTimesFromLap(double predicted_lap_s, const std::string& vehicle, const TargetTimeRatios& r) {
    // Rounded up in whole steps of round_s; the 1e-9 keeps an exact multiple
    // (47.7 = 477 × 0.1 in doubles, a hair over) from going up a step.
    auto target = [&](double ratio) {
        const double steps = std::ceil(ratio * predicted_lap_s / r.round_s - 1e-9);
        return std::round(steps * r.round_s * 1000.0) / 1000.0;  // to the millisecond: 47.7, not 47.700000000000003
    };
    LevelTargetTimes t;
    t.gold_s = target(r.gold);
    t.silver_s = target(r.silver);
    t.bronze_s = target(r.bronze);
    t.predicted_lap_s = std::round(predicted_lap_s * 1000.0) / 1000.0;
    t.vehicle = vehicle;
    return t;
}

const std::vector<SceneryKindDef>& sceneryKinds() {
    // Footprints as a designer would place them: a tree's crown 6 m across,
    // a grandstand 24 m of seats 8 m deep, a stack of tyres 1.2 m, a
    // building 14 m by 10 m. A piece's scale sizes it.
    static const std::vector<SceneryKindDef> kinds = {
        {SceneryKind::Tree, "tree", 6.0, 6.0, true},
        {SceneryKind::Stand, "stand", 24.0, 8.0, false},
        {SceneryKind::TyreStack, "tyre_stack", 1.2, 1.2, true},
        {SceneryKind::Building, "building", 14.0, 10.0, false},
    };
    return kinds;
}

const SceneryKindDef& sceneryKindDef(SceneryKind kind) { return sceneryKinds()[static_cast<std::size_t>(kind)]; }

std::optional<SceneryKind> findSceneryKind(const std::string& name) {
    for (const SceneryKindDef& d : sceneryKinds())
        if (name == d.name) return d.kind;
    return std::nullopt;
}

bool operator==(const LevelDef& a, const LevelDef& b) {
    return a.scenery == b.scenery && a.target_times == b.target_times && a.name == b.name && a.surfaces == b.surfaces && a.default_surface == b.default_surface &&
           a.regions == b.regions && a.walls == b.walls && a.obstacles == b.obstacles && a.spawns == b.spawns &&
           a.checkpoints == b.checkpoints && a.triggers == b.triggers && a.driving_line == b.driving_line && a.notes == b.notes &&
           a.surface_notes == b.surface_notes;
}

}  // namespace traction

#pragma once
// The Box2D bodies a level's walls and obstacles become. Internal; shared by
// World and the benchmarks' bare-Box2D baselines, so both have the same bodies.
#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "traction/level.hpp"

namespace traction::detail {

/// A wall: two chains, one each way (Box2D 2.4 chains are one-sided), on the
/// static body. Throws std::invalid_argument for points Box2D cannot chain
/// (too few or too many, outside the world extent, closer than
/// limits::kMinWallPointGap as floats), naming the first bad one.
/// `tag` goes to the fixtures' user data (body_tags.hpp): what a contact or
/// a ray cast reports it hit.
/// `filter`: the fixtures' collision category and mask; friction and
/// restitution their contacts' (a level wall's, or 0.3 and 0 for one added in code).
void addWallChains(b2Body* statics, const std::vector<Vec2>& points, bool loop, std::uintptr_t tag = 0,
                   const CollisionFilter& filter = {}, double friction = 0.3, double restitution = 0.0);

/// Box2D's filter of ours.
inline b2Filter toB2(const CollisionFilter& f) {
    b2Filter b;
    b.categoryBits = f.category;
    b.maskBits = f.mask;
    return b;
}
inline CollisionFilter fromB2(const b2Filter& f) { return {f.categoryBits, f.maskBits}; }

/// A dynamic prop and the friction it slides on the ground with.
struct PropBody {
    b2Body* body = nullptr;
    double ground_friction = 0.5;  ///< μ, F = μ·m·g
    b2Transform good;              ///< the last finite transform (World::step)
    bool held = false;             ///< went non-finite: disabled at `good`
    b2Transform previous;          ///< before the last step (World::props, for drawing)
};

/// The level's walls and static obstacles on `statics`, its props as bodies
/// of their own; returns the props in the level's obstacle order. Fixtures
/// are tagged (body_tags.hpp): walls and static obstacles by their index in
/// the level, props by their index among the props. A null `statics`: the
/// props alone (neutral saves' rebuild puts the statics in piece by piece).
std::vector<PropBody> addLevelBodies(b2World& world, b2Body* statics, const LevelDef& level);

}  // namespace traction::detail

#pragma once
// The Box2D bodies a level's walls and obstacles become. Internal; shared by
// World and the benchmarks' bare-Box2D baselines, so both have the same bodies.
#include <box2d/box2d.h>

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "traction/level.hpp"

namespace traction::detail {

/// The static shapes made on one static body so far, by what they are (the
/// geometry, filter, friction, restitution and height, not the tag): a wall
/// or obstacle the same as one made already would stop nothing more and cost
/// a shape each (9,993 copies of one wall on the city; every copy is another
/// contact for a car that drives into them, and Box2D looks through a body's
/// contacts for each new one), so it is made once. Contacts and rays report
/// the first of the copies. Pass none to make every shape.
class StaticCopies {
public:
    /// Whether a shape of this key is new (and from now on not).
    bool isNew(std::string key) { return seen_.insert(std::move(key)).second; }

private:
    std::unordered_set<std::string> seen_;
};

/// The key StaticCopies knows a wall by: what it is, byte for byte.
std::string wallCopyKey(const std::vector<Vec2>& points, bool loop, const CollisionFilter& filter, double friction,
                        double restitution, double height_m);
/// A static circle's or box's key (a circle: size.x is its radius, size.y 0).
std::string shapeCopyKey(bool circle, Vec2 center, Vec2 size, double angle_rad, const CollisionFilter& filter,
                         double friction, double restitution, double height_m);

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
/// `copies`: the shapes on `statics` so far; a wall or static obstacle the
/// same as one of them is not made again.
std::vector<PropBody> addLevelBodies(b2World& world, b2Body* statics, const LevelDef& level,
                                     StaticCopies* copies = nullptr);

}  // namespace traction::detail

#pragma once
// The static body's collision shapes one by one (a wall chain's edges, the
// static obstacles), for neutral saves (WorldConfig::neutral_saves): the
// Box2D world is rebuilt at every step, and putting the whole level into its
// broad phase each time cost 55-75 µs a tick on the bundled levels, most of
// the step. So the rebuild puts in only the pieces that something moving
// could reach in the step, and ray casts ask these pieces for the statics.
// Internal to src/world/.
#include <box2d/box2d.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace traction::detail {

/// One static shape with its fixture's settings. A chain's edge is kept as
/// Box2D collides it (b2ChainShape::GetChildEdge: one-sided, with its
/// neighbours as ghost vertices), so it touches exactly as the chain does.
struct StaticPiece {
    b2Shape::Type type = b2Shape::e_edge;  ///< e_edge, e_polygon or e_circle
    std::size_t shape = 0;                 ///< its index in the list of its type
    std::size_t fixture = 0;               ///< which fixture of the static body it was part of
};

/// How deep two shapes may sink into each other's skins (their polygon radii,
/// 1 cm each) and still count as apart, m: two linear slops. Box2D leaves
/// shapes that sink in by one slop as they are (a car resting against a wall
/// rests there) and pushes deeper ones apart, gently up to a skin's depth.
constexpr float kFitTolerance = 2.0f * b2_linearSlop;

/// Whether shape `a` at `xa` and child `child` of `b` at `xb` sink into each
/// other deeper than kFitTolerance: shapes Box2D would push apart, not two
/// that touch (a car parked against a wall).
bool sinksInto(const b2Shape& a, const b2Transform& xa, const b2Shape& b, int32 child, const b2Transform& xb);

/// A ray's nearest hit on the static pieces.
struct StaticHit {
    b2Vec2 point, normal;
    float fraction = 1.0f;
    std::uintptr_t tag = 0;
};

class StaticPieces {
public:
    StaticPieces();
    ~StaticPieces();
    StaticPieces(const StaticPieces&) = delete;
    StaticPieces& operator=(const StaticPieces&) = delete;

    /// Every shape of `statics`' fixtures, in the order they were made.
    void assign(b2Body& statics);
    /// `statics`' shapes after those there are (an added wall or obstacle:
    /// the pieces stay in the order assign would give them, without taking
    /// every other piece apart again).
    void append(b2Body& statics);

    /// Puts on `statics` (of a world whose dynamic bodies are all made)
    /// every piece that one of the world's enabled dynamic bodies with
    /// fixtures could touch in one step, in piece order: a function of the
    /// bodies' poses alone, so two worlds rebuilt from one state get the
    /// same pieces. `scratch` is a buffer kept between calls.
    void addNear(b2World& world, b2Body* statics, std::vector<std::int32_t>& scratch) const;

    /// The nearest piece the segment from→to crosses, from either side
    /// (as b2World::RayCast meets a chain's edge), of the pieces whose
    /// fixture's category is in the query's mask and whose mask holds its
    /// category.
    std::optional<StaticHit> rayCast(b2Vec2 from, b2Vec2 to, const b2Filter& query = b2Filter()) const;

    /// The tags of the pieces `shape` at `xf` overlaps or touches (Box2D's
    /// b2TestOverlap, the shapes' skins included; without `touching`, those
    /// whose skins it sinks into deeper than b2_linearSlop) whose filter and
    /// `query` collide, each piece once, in piece order.
    std::vector<std::uintptr_t> overlapping(const b2Shape& shape, const b2Transform& xf, const b2Filter& query,
                                            bool touching) const;

private:
    const b2Shape& shapeOf(const StaticPiece& p) const;
    std::vector<StaticPiece> pieces_;
    std::vector<b2EdgeShape> edges_;
    std::vector<b2PolygonShape> polygons_;
    std::vector<b2CircleShape> circles_;
    std::vector<b2FixtureDef> fixtures_;  ///< each fixture's settings (its shape unset)
    std::unique_ptr<b2DynamicTree> tree_;  ///< the pieces' boxes; proxy user data: the index
};

}  // namespace traction::detail

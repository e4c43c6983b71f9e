#include "b2_convert.hpp"
#include "level_bodies.hpp"

#include <algorithm>
#include <stdexcept>

#include "traction/physics/constants.hpp"
#include "body_tags.hpp"
#include "world_checks.hpp"

namespace traction::detail {

void addWallChains(b2Body* statics, const std::vector<Vec2>& points, bool loop, std::uintptr_t tag,
                   const CollisionFilter& filter, double friction, double restitution) {
    if (!(friction >= 0.0 && friction <= limits::kMaxFriction && restitution >= 0.0 && restitution <= 1.0))
        throw std::invalid_argument("World::addWall: friction or restitution out of range");
    checkWall("World::addWall", points, loop);
    std::vector<b2Vec2> pts;
    pts.reserve(points.size());
    for (Vec2 p : points) pts.push_back(toB2(p));
    // Box2D 2.4's chains collide on one side only (the right of their
    // direction). A wall is solid from both sides, so it is two chains, one
    // each way; each keeps the chain's smooth sliding across its vertices.
    for (int pass = 0; pass < 2; ++pass) {
        b2ChainShape chain;
        if (loop) {
            chain.CreateLoop(pts.data(), static_cast<int32>(pts.size()));
        } else {
            // Ghost vertices extend the end segments so a car sliding along
            // the wall does not catch on its ends.
            const b2Vec2 prev = pts.front() + (pts.front() - pts[1]);
            const b2Vec2 next = pts.back() + (pts.back() - pts[pts.size() - 2]);
            chain.CreateChain(pts.data(), static_cast<int32>(pts.size()), prev, next);
        }
        b2FixtureDef fd;
        fd.shape = &chain;
        fd.friction = static_cast<float>(friction);
        fd.restitution = static_cast<float>(restitution);
        fd.filter = toB2(filter);
        fd.userData.pointer = tag;
        statics->CreateFixture(&fd);
        std::reverse(pts.begin(), pts.end());
    }
}

std::vector<PropBody> addLevelBodies(b2World& world, b2Body* statics, const LevelDef& level) {
    std::vector<PropBody> props;
    for (std::size_t i = 0; statics && i < level.walls.size(); ++i)
        addWallChains(statics, level.walls[i].points, level.walls[i].loop,
                      tagOf(BodyKind::Wall, static_cast<std::uint32_t>(i)), level.walls[i].filter,
                      level.walls[i].friction, level.walls[i].restitution);
    for (std::size_t i = 0; i < level.obstacles.size(); ++i) {
        const LevelObstacle& o = level.obstacles[i];
        // validateLevel has said all this of a loaded level; a level built in
        // code gets the checks Box2D needs here (std::invalid_argument).
        const std::string call = "World: obstacle " + std::to_string(i);
        checkPoint(call, "center", o.shape.center);
        if (o.shape.kind == ShapeKind::Rect) {
            checkSize(call, "size.x", o.shape.size.x);
            checkSize(call, "size.y", o.shape.size.y);
            checkAngle(call, "angle (rad)", physics::degToRad(o.shape.angle_deg));
        } else if (o.shape.kind == ShapeKind::Circle) {
            checkSize(call, "radius", o.shape.radius);
        } else {
            throw std::invalid_argument(call + ": an obstacle is a circle or a rect");
        }
        if (!(o.mass_kg == 0.0 || (o.mass_kg >= limits::kMinPropMass && o.mass_kg <= limits::kMaxPropMass)))
            throw std::invalid_argument(call + ": mass " + jsonio::formatNumber(o.mass_kg) + " must be 0 or within [" +
                                        jsonio::formatNumber(limits::kMinPropMass) + ", " +
                                        jsonio::formatNumber(limits::kMaxPropMass) + "] kg");
        if (!(o.friction >= 0.0 && o.friction <= limits::kMaxFriction && o.ground_friction >= 0.0 &&
              o.ground_friction <= limits::kMaxFriction && o.restitution >= 0.0 && o.restitution <= 1.0))
            throw std::invalid_argument(call + ": friction, ground_friction or restitution out of range");
        b2FixtureDef fd;
        fd.friction = static_cast<float>(o.friction);
        fd.restitution = static_cast<float>(o.restitution);
        fd.filter = toB2(obstacleFilter(o));
        b2PolygonShape box;
        b2CircleShape circle;
        const double angle = physics::degToRad(o.shape.angle_deg);
        const bool dynamic = o.mass_kg > 0.0;
        // A dynamic prop is its own body centred on the shape; a static one
        // joins the shared static body at its world position.
        const Vec2 at = dynamic ? Vec2{} : o.shape.center;
        if (o.shape.kind == ShapeKind::Rect) {
            box.SetAsBox(static_cast<float>(0.5 * o.shape.size.x), static_cast<float>(0.5 * o.shape.size.y),
                         toB2(at), dynamic ? 0.0f : static_cast<float>(angle));
            fd.shape = &box;
        } else {
            circle.m_p = toB2(at);
            circle.m_radius = static_cast<float>(o.shape.radius);
            fd.shape = &circle;
        }
        if (!dynamic) {
            if (!statics) continue;
            fd.userData.pointer = tagOf(BodyKind::Obstacle, static_cast<std::uint32_t>(i));
            statics->CreateFixture(&fd);
            continue;
        }
        b2BodyDef bd;
        bd.type = b2_dynamicBody;
        bd.position = toB2(o.shape.center);
        bd.angle = static_cast<float>(angle);
        b2Body* body = world.CreateBody(&bd);
        fd.density = 1.0f;
        fd.userData.pointer = tagOf(BodyKind::Prop, static_cast<std::uint32_t>(props.size()));
        body->CreateFixture(&fd);
        // Scale the density so the prop weighs what the level says.
        b2MassData md;
        body->GetMassData(&md);
        const float scale = static_cast<float>(o.mass_kg) / md.mass;
        md.mass *= scale;
        md.I *= scale;
        body->SetMassData(&md);
        props.push_back({body, o.ground_friction, body->GetTransform(), false, body->GetTransform()});
    }
    return props;
}

}  // namespace traction::detail

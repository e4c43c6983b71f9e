#include "static_pieces.hpp"

#include <box2d/b2_distance.h>

#include <algorithm>
#include <cmath>

namespace traction::detail {

namespace {
// How far past a body's reach a piece still goes in: Box2D makes a contact
// when fat boxes overlap (b2_aabbExtension, 0.1 m) and its shapes carry a
// skin (b2_polygonRadius, 1 cm); half a metre covers both with room.
constexpr float kSkin = 0.5f;

void* indexData(std::size_t i) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(i)); }
std::size_t indexOf(void* p) { return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(p)); }

// A polygon's used vertices only: Box2D leaves the rest of its eight
// unset, and a plain copy reads them.
b2PolygonShape copyPolygon(const b2PolygonShape& from) {
    b2PolygonShape p;
    for (int32 i = 0; i < b2_maxPolygonVertices; ++i) p.m_vertices[i] = p.m_normals[i] = b2Vec2(0.0f, 0.0f);
    for (int32 i = 0; i < from.m_count; ++i) {
        p.m_vertices[i] = from.m_vertices[i];
        p.m_normals[i] = from.m_normals[i];
    }
    p.m_count = from.m_count;
    p.m_centroid = from.m_centroid;
    p.m_radius = from.m_radius;
    return p;
}
}  // namespace

const b2Shape& StaticPieces::shapeOf(const StaticPiece& p) const {
    if (p.type == b2Shape::e_polygon) return polygons_[p.shape];
    if (p.type == b2Shape::e_circle) return circles_[p.shape];
    return edges_[p.shape];
}

StaticPieces::StaticPieces() : tree_(std::make_unique<b2DynamicTree>()) {}
StaticPieces::~StaticPieces() = default;

void StaticPieces::assign(b2Body& statics) {
    pieces_.clear();
    edges_.clear();
    polygons_.clear();
    circles_.clear();
    fixtures_.clear();
    tree_ = std::make_unique<b2DynamicTree>();
    append(statics);
}

void StaticPieces::append(b2Body& statics) {
    const std::size_t first = pieces_.size();
    std::vector<b2Fixture*> fixtures;
    for (b2Fixture* f = statics.GetFixtureList(); f; f = f->GetNext()) fixtures.push_back(f);
    std::reverse(fixtures.begin(), fixtures.end());  // Box2D lists the newest first
    for (b2Fixture* f : fixtures) {
        b2FixtureDef fd;
        fd.friction = f->GetFriction();
        fd.restitution = f->GetRestitution();
        fd.restitutionThreshold = f->GetRestitutionThreshold();
        fd.filter = f->GetFilterData();
        fd.isSensor = f->IsSensor();
        fd.userData = f->GetUserData();
        const std::size_t index = fixtures_.size();
        fixtures_.push_back(fd);
        const b2Shape* shape = f->GetShape();
        switch (f->GetType()) {
        case b2Shape::e_chain: {
            const auto* chain = static_cast<const b2ChainShape*>(shape);
            for (int32 i = 0; i < chain->GetChildCount(); ++i) {
                pieces_.push_back({b2Shape::e_edge, edges_.size(), index});
                edges_.emplace_back();
                chain->GetChildEdge(&edges_.back(), i);
            }
            break;
        }
        case b2Shape::e_polygon:
            pieces_.push_back({b2Shape::e_polygon, polygons_.size(), index});
            polygons_.push_back(copyPolygon(*static_cast<const b2PolygonShape*>(shape)));
            break;
        case b2Shape::e_circle:
            pieces_.push_back({b2Shape::e_circle, circles_.size(), index});
            circles_.push_back(*static_cast<const b2CircleShape*>(shape));
            break;
        default:
            pieces_.push_back({b2Shape::e_edge, edges_.size(), index});
            edges_.push_back(*static_cast<const b2EdgeShape*>(shape));
            break;
        }
    }
    b2Transform identity;
    identity.SetIdentity();
    for (std::size_t i = first; i < pieces_.size(); ++i) {
        b2AABB box;
        shapeOf(pieces_[i]).ComputeAABB(&box, identity, 0);
        tree_->CreateProxy(box, indexData(i));
    }
}

void StaticPieces::addNear(b2World& world, b2Body* statics, std::vector<std::int32_t>& scratch) const {
    struct Collect {
        const b2DynamicTree* tree;
        std::vector<std::int32_t>* out;
        bool QueryCallback(int32 proxy) {
            out->push_back(static_cast<std::int32_t>(indexOf(tree->GetUserData(proxy))));
            return true;
        }
    } collect{tree_.get(), &scratch};
    scratch.clear();
    for (const b2Body* b = world.GetBodyList(); b; b = b->GetNext()) {
        if (b->GetType() != b2_dynamicBody || !b->IsEnabled() || !b->GetFixtureList()) continue;
        // Everything the body could reach in one step: Box2D moves a body at
        // most b2_maxTranslation (2 m) a step, and turning about its centre
        // of mass keeps each point within its distance from that centre.
        const b2Vec2 c = b->GetWorldCenter();
        float reach = 0.0f;
        for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext())
            for (int32 k = 0; k < f->GetShape()->GetChildCount(); ++k) {
                const b2AABB& box = f->GetAABB(k);
                const float dx = std::max(std::abs(box.lowerBound.x - c.x), std::abs(box.upperBound.x - c.x));
                const float dy = std::max(std::abs(box.lowerBound.y - c.y), std::abs(box.upperBound.y - c.y));
                reach = std::max(reach, std::sqrt(dx * dx + dy * dy));
            }
        reach += b2_maxTranslation + kSkin;
        b2AABB query;
        query.lowerBound = c - b2Vec2(reach, reach);
        query.upperBound = c + b2Vec2(reach, reach);
        tree_->Query(&collect, query);
    }
    // Piece order, each once: the same fixtures in the same order for the
    // same poses, whatever order the tree gave them in.
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    for (std::int32_t i : scratch) {
        const StaticPiece& p = pieces_[static_cast<std::size_t>(i)];
        b2FixtureDef fd = fixtures_[p.fixture];
        fd.shape = &shapeOf(p);
        statics->CreateFixture(&fd);
    }
}

std::optional<StaticHit> StaticPieces::rayCast(b2Vec2 from, b2Vec2 to, const b2Filter& query) const {
    struct Nearest {
        const StaticPieces* self;
        const b2Filter& query;
        std::optional<StaticHit> hit;
        float RayCastCallback(const b2RayCastInput& input, int32 proxy) {
            const StaticPiece& p = self->pieces_[indexOf(self->tree_->GetUserData(proxy))];
            // The query's filter (World::QueryFilter): this piece's fixture's category and mask.
            const b2Filter& f = self->fixtures_[p.fixture].filter;
            if ((f.categoryBits & query.maskBits) == 0 || (f.maskBits & query.categoryBits) == 0) return input.maxFraction;
            b2Transform identity;
            identity.SetIdentity();
            b2RayCastOutput out;
            bool crossed = false;
            if (p.type == b2Shape::e_edge) {
                // From either side, as b2ChainShape::RayCast meets its edges.
                const b2EdgeShape& edge = self->edges_[p.shape];
                b2EdgeShape two_sided;
                two_sided.SetTwoSided(edge.m_vertex1, edge.m_vertex2);
                crossed = two_sided.RayCast(&out, input, identity, 0);
            } else {
                crossed = self->shapeOf(p).RayCast(&out, input, identity, 0);
            }
            if (!crossed) return input.maxFraction;  // not this one: go on as before
            hit = StaticHit{input.p1 + out.fraction * (input.p2 - input.p1), out.normal, out.fraction,
                            self->fixtures_[p.fixture].userData.pointer};
            return out.fraction;  // only nearer ones from now on
        }
    } nearest{this, query, std::nullopt};
    b2RayCastInput input;
    input.p1 = from;
    input.p2 = to;
    input.maxFraction = 1.0f;
    tree_->RayCast(&nearest, input);
    return nearest.hit;
}

bool sinksInto(const b2Shape& a, const b2Transform& xa, const b2Shape& b, int32 child, const b2Transform& xb) {
    b2DistanceInput in;
    in.proxyA.Set(&a, 0);
    in.proxyB.Set(&b, child);
    in.transformA = xa;
    in.transformB = xb;
    in.useRadii = false;  // between the cores: the skins sink in by their radii less this
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    return out.distance < a.m_radius + b.m_radius - kFitTolerance;
}

std::vector<std::uintptr_t> StaticPieces::overlapping(const b2Shape& shape, const b2Transform& xf,
                                                      const b2Filter& query, bool touching) const {
    struct Collect {
        const b2DynamicTree* tree;
        std::vector<std::int32_t> found;
        bool QueryCallback(int32 proxy) {
            found.push_back(static_cast<std::int32_t>(indexOf(tree->GetUserData(proxy))));
            return true;
        }
    } collect{tree_.get(), {}};
    b2AABB box;
    shape.ComputeAABB(&box, xf, 0);
    tree_->Query(&collect, box);
    std::sort(collect.found.begin(), collect.found.end());
    b2Transform identity;
    identity.SetIdentity();
    std::vector<std::uintptr_t> out;
    for (std::int32_t i : collect.found) {
        const StaticPiece& p = pieces_[static_cast<std::size_t>(i)];
        const b2FixtureDef& f = fixtures_[p.fixture];
        if ((f.filter.categoryBits & query.maskBits) == 0 || (f.filter.maskBits & query.categoryBits) == 0) continue;
        if (touching ? b2TestOverlap(&shape, 0, &shapeOf(p), 0, xf, identity) : sinksInto(shape, xf, shapeOf(p), 0, identity))
            out.push_back(f.userData.pointer);
    }
    return out;
}

}  // namespace traction::detail

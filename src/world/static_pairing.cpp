#include "static_pairing.hpp"

namespace traction::detail {
namespace {

// Box2D 2.4 keeps its move buffer, its tree and a fixture's proxies private,
// and has no call that takes a proxy out of the buffer. An explicit
// instantiation may name private members ([temp.spec]: access is not checked
// there), which gives pointers to exactly these members and nothing else; a
// Box2D that renamed them would fail to compile here, not misbehave.
// Each member is named by its pointer's type (the five differ), declared by
// Member and defined by the explicit instantiation of Expose below.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-template-friend"
#endif
template <typename Pointer>
struct Member {
    friend Pointer member(Member);
};
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
template <typename Pointer, Pointer P>
struct Expose {
    friend Pointer member(Member<Pointer>) { return P; }
};
using MoveBuffer = Member<int32* b2BroadPhase::*>;
using MoveCount = Member<int32 b2BroadPhase::*>;
using Tree = Member<b2DynamicTree b2BroadPhase::*>;
using Proxies = Member<b2FixtureProxy* b2Fixture::*>;
using ProxyCount = Member<int32 b2Fixture::*>;
template struct Expose<int32* b2BroadPhase::*, &b2BroadPhase::m_moveBuffer>;
template struct Expose<int32 b2BroadPhase::*, &b2BroadPhase::m_moveCount>;
template struct Expose<b2DynamicTree b2BroadPhase::*, &b2BroadPhase::m_tree>;
template struct Expose<b2FixtureProxy* b2Fixture::*, &b2Fixture::m_proxies>;
template struct Expose<int32 b2Fixture::*, &b2Fixture::m_proxyCount>;

bool isStatic(const b2BroadPhase& bp, int32 proxy) {
    const auto* p = static_cast<const b2FixtureProxy*>(bp.GetUserData(proxy));
    return p->fixture->GetBody()->GetType() == b2_staticBody;
}

/// Counts the boxes a query meets, stopping past the budget.
struct Counter {
    std::int64_t count = 0;
    bool QueryCallback(int32) { return ++count <= kStaticPairBudget; }
};

}  // namespace

bool boundStaticPairing(b2World& world) {
    // The world's own broad phase: the manager is the world's member, so the
    // const the accessor adds is not the object's.
    auto& bp = const_cast<b2ContactManager&>(world.GetContactManager()).m_broadPhase;
    int32* const buffer = bp.*member(MoveBuffer{});
    int32& count = bp.*member(MoveCount{});
    if (count == 0) return false;  // the usual step: nothing new
    Counter overlaps;
    for (int32 i = 0; i < count && overlaps.count <= kStaticPairBudget; ++i)
        if (buffer[i] != b2BroadPhase::e_nullProxy && isStatic(bp, buffer[i])) bp.Query(&overlaps, bp.GetFatAABB(buffer[i]));
    if (overlaps.count <= kStaticPairBudget) return false;
    // A pile: the statics leave the buffer (and lose the moved mark, which
    // would make a moving shape's query skip them), the rest stay in order.
    b2DynamicTree& tree = bp.*member(Tree{});
    int32 kept = 0;
    for (int32 i = 0; i < count; ++i) {
        const int32 proxy = buffer[i];
        if (proxy == b2BroadPhase::e_nullProxy) continue;
        if (isStatic(bp, proxy)) tree.ClearMoved(proxy);
        else buffer[kept++] = proxy;
    }
    count = kept;
    // Every shape that can move queries again, and finds the statics it
    // overlaps: those taken out, and the older ones (pairs that exist already
    // are not made twice).
    for (b2Body* b = world.GetBodyList(); b; b = b->GetNext()) {
        if (b->GetType() == b2_staticBody) continue;
        for (b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
            const b2FixtureProxy* proxies = f->*member(Proxies{});
            for (int32 k = 0; k < f->*member(ProxyCount{}); ++k) bp.TouchProxy(proxies[k].proxyId);
        }
    }
    return true;
}

}  // namespace traction::detail

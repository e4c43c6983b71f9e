#pragma once
// Piles of static shapes bounded in Box2D's broad phase. Box2D 2.4 puts every
// new proxy in its move buffer, and the next step queries the tree with each
// one: a static shape's query finds every static shape its box overlaps, and
// each such pair is made, stored and only then thrown away (two shapes of one
// body never collide). For N static shapes piled on one spot that is N²/2
// pairs in one step: 9,993 identical walls took 20-40 s and 2.8 GB for the
// first tick and died in b2BroadPhase::QueryCallback when malloc failed.
// Internal to src/world/.
#include <box2d/box2d.h>

#include <cstdint>

namespace traction::detail {

/// How many boxes the static shapes waiting in the move buffer may overlap in
/// all before boundStaticPairing takes them out: the bundled levels' walls
/// and obstacles overlap a few thousand (the city: 1,400 at its first step),
/// and Box2D makes this many pairs in well under a millisecond.
constexpr std::int64_t kStaticPairBudget = 200000;

/// Before a step: when the static shapes in Box2D's move buffer overlap
/// more than kStaticPairBudget boxes (a pile), takes them out of it and
/// touches every other body's proxies instead, so each moving shape finds the
/// static shapes it overlaps by its own query: the pairs a body can collide
/// with, and none among the statics. Under the budget (every ordinary level)
/// nothing changes, so a step is bit for bit what Box2D alone makes. The cost
/// is bounded by the budget. Returns whether it took statics out.
bool boundStaticPairing(b2World& world);

}  // namespace traction::detail

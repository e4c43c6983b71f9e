#pragma once
// Conversions between traction's Vec2 (double) and Box2D's b2Vec2 (float).
// Internal: only the files that talk to Box2D include it.
#include <box2d/box2d.h>

#include "traction/vec2.hpp"

namespace traction::detail {

inline b2Vec2 toB2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline Vec2 fromB2(b2Vec2 v) { return {v.x, v.y}; }

}  // namespace traction::detail

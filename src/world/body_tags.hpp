#pragma once
// What a Box2D fixture belongs to, kept in its user data (private to
// src/world/): a vehicle by its id, a wall or a static obstacle by its index
// in the level (code-added ones after the level's), a prop by its index in
// World::props(). Contacts and ray casts report it as a BodyRef.
#include <cstdint>
#include <optional>

#include "traction/world.hpp"

namespace traction::detail {

/// 0 is "untagged"; the kind goes above the 32 bits of the id.
inline std::uintptr_t tagOf(BodyKind kind, std::uint32_t id) {
    return (static_cast<std::uintptr_t>(kind) + 1) << 32 | id;
}

inline std::optional<BodyRef> untag(std::uintptr_t tag) {
    if (tag == 0) return std::nullopt;
    BodyRef r;
    r.kind = static_cast<BodyKind>((tag >> 32) - 1);
    r.id = static_cast<std::uint32_t>(tag & 0xffffffffu);
    return r;
}

}  // namespace traction::detail

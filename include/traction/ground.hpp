#pragma once
// The ground a vehicle drives on, asked one point at a time: "which surface is
// at this point, and how does the ground slope there". The World asks it once
// per tyre per tick, so an implementation must be cheap and must not allocate.
// A level (traction/level.hpp) paints one; UniformGround and HalfPlaneGround
// serve tests and simple games.
#include <memory>
#include <vector>

#include "traction/surface.hpp"
#include "traction/vec2.hpp"

namespace traction {

struct GroundSample {
    /// The surface at the point; never null. Owned by the Ground and valid
    /// for its lifetime.
    const SurfaceDef* surface = nullptr;
    /// Slope angle θ at the point, rad (0 = level).
    double grade_rad = 0.0;
    /// Unit vector in world x/y pointing downhill (meaningless when level).
    Vec2 downhill{0.0, -1.0};
    /// Index of the painted region that decided the point, −1 for the
    /// default surface (levels), or an implementation's own index.
    int region = -1;
};

class Ground {
public:
    virtual ~Ground() = default;
    virtual GroundSample sample(Vec2 world_point) const = 0;
};

/// The same surface everywhere, optionally sloped.
class UniformGround final : public Ground {
public:
    explicit UniformGround(SurfaceDef surface, double grade_rad = 0.0,
                           Vec2 downhill = {0.0, -1.0});
    GroundSample sample(Vec2 world_point) const override;

private:
    SurfaceDef surface_;
    GroundSample sample_;
};

/// Two surfaces split by a line: points with dot(p − origin, normal) >= 0
/// get `positive`, the others `negative` (e.g. ice for y >= 0, asphalt below).
class HalfPlaneGround final : public Ground {
public:
    HalfPlaneGround(Vec2 origin, Vec2 normal, SurfaceDef positive, SurfaceDef negative);
    GroundSample sample(Vec2 world_point) const override;

private:
    Vec2 origin_, normal_;
    SurfaceDef positive_, negative_;
};

}  // namespace traction

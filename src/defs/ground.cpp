#include "traction/ground.hpp"

#include <utility>

namespace traction {

UniformGround::UniformGround(SurfaceDef surface, double grade_rad, Vec2 downhill)
    : surface_(std::move(surface)) {
    sample_.surface = &surface_;
    sample_.grade_rad = grade_rad;
    const double len = downhill.length();
    sample_.downhill = len > 0.0 ? downhill * (1.0 / len) : Vec2{0.0, -1.0};
    sample_.region = 0;
}

GroundSample UniformGround::sample(Vec2) const { return sample_; }

HalfPlaneGround::HalfPlaneGround(Vec2 origin, Vec2 normal, SurfaceDef positive,
                                 SurfaceDef negative)
    : origin_(origin), normal_(normal), positive_(std::move(positive)), negative_(std::move(negative)) {}

GroundSample HalfPlaneGround::sample(Vec2 p) const {
    GroundSample s;
    const bool pos = dot(p - origin_, normal_) >= 0.0;
    s.surface = pos ? &positive_ : &negative_;
    s.region = pos ? 1 : 0;
    return s;
}

}  // namespace traction

#pragma once
// Ground surfaces: what a wheel rolls on. Plain data; the built-in table is
// the thesis's table 3 (average peak adhesion, Ming 1997 after Wong) plus mud
// and grass (docs/physics.md, "Surfaces").
#include <cstdint>
#include <string>
#include <vector>

namespace traction {

struct Rgb {
    std::uint8_t r = 128, g = 128, b = 128;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
    bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// Sliding over peak adhesion for a surface that gives none: the median of
/// Wong's table 1.3 (dry asphalt 0.75/0.85, wet 0.5/0.6, gravel 0.55/0.6).
inline constexpr double kDefaultSlideFraction = 0.88;

struct SurfaceDef {
    std::string name = "asphalt";
    double adhesion = 0.85;             ///< μ_road, peak road adhesion (dimensionless)
    double rolling_resistance = 0.015;  ///< μ_rr of a car tyre on this ground (dimensionless)
    /// Extra resistance of soft ground where tyres sink in (mud, sand), as a
    /// force per unit load and speed: F = sink_drag·F_load·|v|, N per N per m/s.
    /// 0 on hard ground.
    double sink_drag_per_mps = 0.0;
    Rgb color;                          ///< for renderers
    /// μ_road of a sliding (locked or spinning) tyre, the "sliding" column
    /// beside the thesis's peak (Wong, Theory of Ground Vehicles, tab. 1.3);
    /// 0: kDefaultSlideFraction of the adhesion.
    double sliding_adhesion = 0.0;

    /// sliding / peak adhesion, within [0, 1]: where the slip curves fall to.
    double slideFraction() const {
        if (!(sliding_adhesion > 0.0) || !(adhesion > 0.0)) return kDefaultSlideFraction;
        return sliding_adhesion / adhesion < 1.0 ? sliding_adhesion / adhesion : 1.0;
    }
};

/// Every field equal (doubles exactly).
bool operator==(const SurfaceDef& a, const SurfaceDef& b);
inline bool operator!=(const SurfaceDef& a, const SurfaceDef& b) { return !(a == b); }

/// The built-in surfaces, in a fixed order: asphalt, concrete, wet_asphalt,
/// wet_concrete, dirt, wet_dirt, gravel, snow, ice, mud, grass.
const std::vector<SurfaceDef>& builtinSurfaces();

/// A built-in surface by name, or nullptr.
const SurfaceDef* findBuiltinSurface(const std::string& name);
/// A built-in surface by name; throws std::invalid_argument for an unknown one.
SurfaceDef builtinSurface(const std::string& name);

}  // namespace traction

#include "traction/surface.hpp"

#include <algorithm>
#include <stdexcept>

namespace traction {

const std::vector<SurfaceDef>& builtinSurfaces() {
    // adhesion: thesis table 3 (mid-range where it gives a range); rolling
    // resistance: Bosch Automotive Handbook's table for car tyres (asphalt
    // 0.011–0.015, rolled gravel 0.02, unpaved road 0.05, field 0.1–0.35);
    // mud and grass: see docs/physics.md, "Surfaces". Sliding adhesion:
    // Wong's table 1.3 (the source of the thesis's table 3), its "sliding"
    // column; grass from Noon's locked-wheel values. Mud slides at its peak:
    // soil's shear strength rises with slip to its maximum and stays there
    // (Janosi and Hanamoto's shear-displacement relation, Wong ch. 2), so a
    // spinning wheel in mud keeps its traction, and mud's rolling resistance
    // (0.10: Wong's 0.08 for car tyres on medium-hard soil, Bosch's 0.1 at
    // the firm end of a field) is less than a driven axle can pull on it
    // (issue 20: at 0.20 no bundled car could leave mud).
    static const std::vector<SurfaceDef> table = {
        {"asphalt", 0.85, 0.015, 0.0, {64, 64, 68}, 0.75},
        {"concrete", 0.85, 0.015, 0.0, {150, 150, 145}, 0.75},
        {"wet_asphalt", 0.55, 0.015, 0.0, {40, 48, 66}, 0.45},
        {"wet_concrete", 0.80, 0.015, 0.0, {110, 118, 135}, 0.70},
        {"dirt", 0.68, 0.05, 0.0, {150, 110, 70}, 0.65},
        {"wet_dirt", 0.55, 0.08, 0.0, {110, 80, 50}, 0.45},
        {"gravel", 0.60, 0.02, 0.0, {170, 160, 140}, 0.55},
        {"snow", 0.20, 0.03, 0.0, {212, 218, 226}, 0.15},  // packed: greyer than fresh powder (issue 38: swatches apart)
        {"ice", 0.10, 0.01, 0.0, {175, 215, 240}, 0.07},
        {"mud", 0.30, 0.10, 0.005, {74, 58, 42}, 0.30},  // darker than wet dirt
        {"grass", 0.40, 0.10, 0.0, {80, 150, 60}, 0.30},
    };
    return table;
}

const SurfaceDef* findBuiltinSurface(const std::string& name) {
    for (const auto& s : builtinSurfaces())
        if (s.name == name) return &s;
    return nullptr;
}

SurfaceDef builtinSurface(const std::string& name) {
    if (const SurfaceDef* s = findBuiltinSurface(name)) return *s;
    throw std::invalid_argument("unknown built-in surface \"" + name + "\"");
}

}  // namespace traction

namespace traction {

bool operator==(const SurfaceDef& a, const SurfaceDef& b) {
    return a.name == b.name && a.adhesion == b.adhesion && a.rolling_resistance == b.rolling_resistance &&
           a.sink_drag_per_mps == b.sink_drag_per_mps && a.color == b.color &&
           a.sliding_adhesion == b.sliding_adhesion;
}


}  // namespace traction

#include "state_difference.hpp"

#include <cstdio>
#include <string>

namespace traction::cli {

namespace {

// Every digit a double has: a desync is often in the last bits only.
std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string vec(Vec2 v) { return "(" + num(v.x) + ", " + num(v.y) + ")"; }

}  // namespace

std::optional<std::string> stateDifference(const VehicleState& s, const VehicleState& t) {
    if (s.position.x != t.position.x || s.position.y != t.position.y)
        return "position " + vec(s.position) + " against " + vec(t.position) + " m";
    if (s.heading_rad != t.heading_rad) return "heading_rad " + num(s.heading_rad) + " against " + num(t.heading_rad);
    if (s.velocity.x != t.velocity.x || s.velocity.y != t.velocity.y)
        return "velocity " + vec(s.velocity) + " against " + vec(t.velocity) + " m/s";
    if (s.yaw_rate != t.yaw_rate) return "yaw_rate " + num(s.yaw_rate) + " against " + num(t.yaw_rate) + " rad/s";
    if (s.gear != t.gear) return "gear " + std::to_string(s.gear) + " against " + std::to_string(t.gear);
    if (s.engine_rpm != t.engine_rpm) return "engine_rpm " + num(s.engine_rpm) + " against " + num(t.engine_rpm);
    for (std::size_t k = 0; k < 4; ++k) {
        const TyreState &x = s.tyres[k], &y = t.tyres[k];
        const std::string tyre = "tyre " + std::to_string(k) + " ";
        if (x.spin_rad_s != y.spin_rad_s)
            return tyre + "spin_rad_s " + num(x.spin_rad_s) + " against " + num(y.spin_rad_s);
        if (x.load_n != y.load_n) return tyre + "load_n " + num(x.load_n) + " against " + num(y.load_n);
        if (x.sliding != y.sliding)
            return tyre + "sliding " + std::string(x.sliding ? "yes" : "no") + " against " + (y.sliding ? "yes" : "no");
    }
    return std::nullopt;
}

}  // namespace traction::cli

#include "traction/render/view.hpp"

#include <algorithm>

namespace traction::render {

View centeredView(Vec2 center, double pixels_per_metre, int width, int height, double angle_rad) {
    View v;
    v.pixels_per_metre = pixels_per_metre;
    if (angle_rad != 0.0) v.turn(angle_rad);
    // The corner is half the canvas away from the centre, along the view's axes.
    const Vec2 from_centre = v.toWorld(0.5 * width, 0.5 * height);  // with top_left at the origin
    v.top_left = center - from_centre;
    return v;
}

View fitView(const Aabb& box, RectI area) {
    const double bw = std::max(box.max.x - box.min.x, 1e-6);
    const double bh = std::max(box.max.y - box.min.y, 1e-6);
    View v;
    v.pixels_per_metre = std::min(area.w / bw, area.h / bh);
    const Vec2 c{0.5 * (box.min.x + box.max.x), 0.5 * (box.min.y + box.max.y)};
    v.top_left = {c.x - (area.x + 0.5 * area.w) / v.pixels_per_metre,
                  c.y + (area.y + 0.5 * area.h) / v.pixels_per_metre};
    return v;
}

bool parseLook(const std::string& name, Look& look) {
    if (name == "flat") look = Look::Flat;
    else if (name == "game") look = Look::Game;
    else return false;
    return true;
}

bool parseCameraMode(const std::string& name, CameraMode& mode) {
    if (name == "follow") mode = CameraMode::Follow;
    else if (name == "overview") mode = CameraMode::Overview;
    else if (name == "look-ahead") mode = CameraMode::LookAhead;
    else if (name == "chase") mode = CameraMode::Chase;
    else if (name == "leader") mode = CameraMode::Leader;
    else if (name == "split") mode = CameraMode::Split;
    else return false;
    return true;
}

}  // namespace traction::render

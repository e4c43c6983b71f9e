#pragma once
// Where the world lands on a canvas: a top-down view at a fixed scale, world
// y (north) up on screen. And the two cameras a renderer offers: one that
// follows a car, one that frames the whole level.
#include <cmath>
#include <string>

#include "traction/level_geometry.hpp"
#include "traction/render/canvas.hpp"
#include "traction/vec2.hpp"

namespace traction::render {

struct View {
    Vec2 top_left;                   ///< the world point at the canvas corner (0, 0), m
    double pixels_per_metre = 1.0;   ///< scale, px/m
    /// The view turned: the world direction at this angle (rad, from +x)
    /// points right on screen. 0 (north up) unless a chase camera turns it;
    /// set with turn(), which keeps its cosine and sine.
    double angle_rad = 0.0;
    double cos_a = 1.0, sin_a = 0.0;

    void turn(double angle) {
        angle_rad = angle;
        cos_a = std::cos(angle);
        sin_a = std::sin(angle);
    }
    bool turned() const { return angle_rad != 0.0; }

    PointF toScreen(Vec2 p) const {
        const double dx = p.x - top_left.x, dy = p.y - top_left.y;
        if (!turned())
            return {static_cast<float>(dx * pixels_per_metre), static_cast<float>(-dy * pixels_per_metre)};
        return {static_cast<float>((cos_a * dx + sin_a * dy) * pixels_per_metre),
                static_cast<float>((sin_a * dx - cos_a * dy) * pixels_per_metre)};
    }
    Vec2 toWorld(double px, double py) const {
        const double u = px / pixels_per_metre, v = -py / pixels_per_metre;
        if (!turned()) return {top_left.x + u, top_left.y + v};
        return {top_left.x + cos_a * u - sin_a * v, top_left.y + sin_a * u + cos_a * v};
    }
    /// A length in metres as pixels.
    float toPixels(double metres) const { return static_cast<float>(metres * pixels_per_metre); }
};

/// A view centred on `center` at `pixels_per_metre` on a width × height
/// canvas, turned by `angle_rad` (View::angle_rad).
View centeredView(Vec2 center, double pixels_per_metre, int width, int height, double angle_rad = 0.0);

/// The largest view that shows all of `box` inside `area`, centred in it.
View fitView(const Aabb& box, RectI area);

enum class CameraMode {
    Follow,     ///< centred on one car, a fixed height of world in view
    Overview,   ///< the whole level
    LookAhead,  ///< like Follow, the car kept back so more road ahead shows (0.6 s of travel, at most a third of the view)
    Chase,      ///< look-ahead, turned with the car: its way forward points up the screen
    /// Follow the car leading the race (camera_frames.hpp ranks them); a
    /// SceneRenderer alone, which knows no race, follows its focus car.
    Leader,
    /// A 2×2 split, each quarter following one of four cars (camera_frames.hpp);
    /// a SceneRenderer alone follows its focus car.
    Split,
};

/// "follow", "overview", "look-ahead", "chase", "leader" or "split"; false when it is none.
bool parseCameraMode(const std::string& name, CameraMode& mode);

/// How frames look (docs/rendering.md, "Looks"): Flat, plain colours and
/// simple cars (plots, tests, diagrams), or Game: the ground textured by
/// surface, soft shadows, shaded cars, tyre marks that fade.
enum class Look { Flat, Game };

/// "flat" or "game"; false when it is neither.
bool parseLook(const std::string& name, Look& look);

}  // namespace traction::render

#pragma once
// An offscreen picture to draw on: the one place the renderer meets SDL2
// (a surface in memory and SDL's software renderer, so no display and no
// video initialisation are needed). Coordinates are pixels, x right and y
// down, with (0, 0) the top-left corner of the top-left pixel; shapes are
// filled without anti-aliasing, so a colour drawn is the colour read back.
//
// Drawing is queued and carried out in order; reading pixels, blitting and
// saving see everything drawn before them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "traction/render/image.hpp"
#include "traction/surface.hpp"

namespace traction::render {

/// A colour with opacity: a = 255 replaces what is below, less blends over it.
struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    constexpr Rgba() = default;
    constexpr Rgba(std::uint8_t r_, std::uint8_t g_, std::uint8_t b_, std::uint8_t a_ = 255)
        : r(r_), g(g_), b(b_), a(a_) {}
    constexpr Rgba(Rgb c, std::uint8_t a_ = 255) : r(c.r), g(c.g), b(c.b), a(a_) {}  // NOLINT: implicit on purpose
    constexpr Rgb rgb() const { return Rgb{r, g, b}; }
};

struct PointF {
    float x = 0.0f, y = 0.0f;
};

/// A rectangle of whole pixels: columns x..x+w−1, rows y..y+h−1.
struct RectI {
    int x = 0, y = 0, w = 0, h = 0;
};

/// Largest canvas side, pixels: 8192² pixels of 4 bytes are 256 MiB.
constexpr int kMaxCanvasSide = 8192;

class Canvas {
public:
    /// A canvas filled with `background`. Throws std::invalid_argument when a
    /// side is outside 1..kMaxCanvasSide, std::runtime_error if SDL fails.
    Canvas(int width, int height, Rgb background = Rgb{0, 0, 0});
    ~Canvas();
    Canvas(Canvas&&) noexcept;
    Canvas& operator=(Canvas&&) noexcept;
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    int width() const;
    int height() const;

    void clear(Rgb color);
    /// Limits every drawing call but clear() to `rect` (clipped to the canvas)
    /// until resetClip(): how a cached picture redraws one part of itself.
    void setClip(RectI rect);
    void resetClip();
    void fillRect(RectI rect, Rgba color);
    /// Triangles given as consecutive corner triples (count a multiple of 3).
    void fillTriangles(const PointF* corners, std::size_t count, Rgba color);
    /// A convex polygon, corners in order (either winding).
    void fillConvex(const PointF* corners, std::size_t count, Rgba color);
    /// A polygon, concave allowed: the pixels whose centres are inside it by
    /// the even-odd rule, corners rounded to whole pixels as fillTriangles does
    /// (a scanline fill, traction/render/polygon_fill.hpp: O(n log n) in its
    /// corners, so a 100,000-point region is drawn in about a millisecond).
    /// A translucent colour blends once a pixel, as fillRect does.
    void fillPolygon(const std::vector<PointF>& corners, Rgba color);
    void fillCircle(PointF center, float radius, Rgba color);
    /// The band between radius − thickness/2 and radius + thickness/2.
    void ring(PointF center, float radius, float thickness, Rgba color);
    /// A straight band `width` pixels wide from a to b (square ends).
    void line(PointF a, PointF b, float width, Rgba color);
    /// Joined bands, with round joints so corners have no notches.
    void polyline(const std::vector<PointF>& points, float width, Rgba color, bool closed = false);

    /// Text in the built-in 5×7 pixel font (upper case; lower case is drawn
    /// as upper case), each font pixel `scale` × `scale` canvas pixels, the
    /// top-left corner of the first glyph at (x, y). '\n' starts a new line.
    void text(int x, int y, const std::string& s, Rgba color, int scale = 1);
    /// Width and height of text, pixels.
    static int textWidth(const std::string& s, int scale = 1);
    static int textHeight(int scale = 1);

    /// Copies `from` (pixels of `source`) onto `to` of this canvas, scaled
    /// (nearest pixel) when the sizes differ. Both are clipped to their canvases.
    void blit(const Canvas& source, RectI from, RectI to);

    /// The pixel at column x, row y (unchecked beyond clamping into the canvas).
    Rgb pixel(int x, int y) const;
    /// A copy of every pixel.
    Image image() const;
    /// Writes a PNG (libpng) at a deflate level: 0 stores, 1 is fastest, 9
    /// smallest. Throws std::runtime_error naming the file.
    void savePng(const std::string& path, int compression = 6) const;
    /// The pixels as they lie in the canvas (4 bytes a pixel, XRGB8888 in the
    /// CPU's byte order, rows width × 4 bytes apart, top row first), into
    /// `out` (resized, so a reused buffer is not cleared first): what an
    /// encoder on another thread can take.
    void copyPixels(std::vector<std::uint8_t>& out) const;

    struct Impl;
    /// The SDL side, for the library's own window code (src/render/).
    Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::render

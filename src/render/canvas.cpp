#include "traction/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "canvas_impl.hpp"
#include "font5x7.hpp"
#include "png_file.hpp"
#include "traction/physics/constants.hpp"
#include "traction/render/polygon_fill.hpp"

namespace traction::render {

namespace {

constexpr float kPi = static_cast<float>(physics::kPi);

std::string sdlError(const char* what) { return std::string(what) + ": " + SDL_GetError(); }

SDL_Color sdlColor(Rgba c) { return SDL_Color{c.r, c.g, c.b, c.a}; }

// Segments for a circle of `radius` px: about 3 px each, 12..96.
int circleSegments(float radius) {
    const int n = static_cast<int>(std::ceil(2.0f * kPi * radius / 3.0f));
    return std::clamp(n, 12, 96);
}

}  // namespace

Canvas::Impl::~Impl() {
    if (renderer) SDL_DestroyRenderer(renderer);
    if (surface) SDL_FreeSurface(surface);
}

void Canvas::Impl::flush() { SDL_RenderFlush(renderer); }

void Canvas::Impl::setBlend(std::uint8_t alpha) {
    const SDL_BlendMode want = alpha == 255 ? SDL_BLENDMODE_NONE : SDL_BLENDMODE_BLEND;
    if (want == blend) return;
    SDL_SetRenderDrawBlendMode(renderer, want);
    blend = want;
}

Canvas::Canvas(int width, int height, Rgb background) {
    if (width < 1 || height < 1 || width > kMaxCanvasSide || height > kMaxCanvasSide)
        throw std::invalid_argument("canvas size " + std::to_string(width) + "x" +
                                    std::to_string(height) + ": each side must be 1.." +
                                    std::to_string(kMaxCanvasSide) + " pixels");
    impl_ = std::make_unique<Impl>();
    // XRGB8888: no alpha channel, so blits between canvases are plain copies.
    impl_->surface = SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_RGB888);
    if (!impl_->surface) throw std::runtime_error(sdlError("SDL_CreateRGBSurfaceWithFormat"));
    impl_->renderer = SDL_CreateSoftwareRenderer(impl_->surface);
    if (!impl_->renderer) throw std::runtime_error(sdlError("SDL_CreateSoftwareRenderer"));
    clear(background);
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

int Canvas::width() const { return impl_->surface->w; }
int Canvas::height() const { return impl_->surface->h; }

void Canvas::clear(Rgb color) {
    impl_->setBlend(255);
    SDL_SetRenderDrawColor(impl_->renderer, color.r, color.g, color.b, 255);
    SDL_RenderClear(impl_->renderer);
}

void Canvas::setClip(RectI rect) {
    const SDL_Rect r{rect.x, rect.y, std::max(rect.w, 0), std::max(rect.h, 0)};
    SDL_RenderSetClipRect(impl_->renderer, &r);
}

void Canvas::resetClip() { SDL_RenderSetClipRect(impl_->renderer, nullptr); }

void Canvas::fillRect(RectI rect, Rgba color) {
    if (rect.w <= 0 || rect.h <= 0 || color.a == 0) return;
    impl_->setBlend(color.a);
    SDL_SetRenderDrawColor(impl_->renderer, color.r, color.g, color.b, color.a);
    const SDL_Rect r{rect.x, rect.y, rect.w, rect.h};
    SDL_RenderFillRect(impl_->renderer, &r);
}

void Canvas::fillTriangles(const PointF* corners, std::size_t count, Rgba color) {
    if (color.a == 0) return;
    const float w = static_cast<float>(width()), h = static_cast<float>(height());
    auto& v = impl_->vertices;
    v.clear();
    const SDL_Color c = sdlColor(color);
    for (std::size_t i = 0; i + 2 < count; i += 3) {
        const PointF& a = corners[i];
        const PointF& b = corners[i + 1];
        const PointF& d = corners[i + 2];
        // Off the canvas: not worth the rasteriser's set-up.
        if (std::max({a.x, b.x, d.x}) < 0.0f || std::min({a.x, b.x, d.x}) > w ||
            std::max({a.y, b.y, d.y}) < 0.0f || std::min({a.y, b.y, d.y}) > h)
            continue;
        // SDL's software renderer truncates each vertex to a whole pixel and
        // then fills the pixels whose centres fall inside: truncation moves
        // every edge up to a pixel up and left (a 1 px tyre 0.99 px ahead of
        // a car's centre then covers the centre's pixel). Rounding to the
        // nearest pixel first makes those the pixels whose centres are inside
        // the triangle as given.
        for (const PointF* p : {&a, &b, &d})
            v.push_back(SDL_Vertex{{std::round(p->x), std::round(p->y)}, c, {0.0f, 0.0f}});
    }
    if (v.empty()) return;
    impl_->setBlend(color.a);
    SDL_RenderGeometry(impl_->renderer, nullptr, v.data(), static_cast<int>(v.size()), nullptr, 0);
}

void Canvas::fillConvex(const PointF* corners, std::size_t count, Rgba color) {
    if (count < 3) return;
    std::vector<PointF> tris;
    tris.reserve(3 * (count - 2));
    for (std::size_t i = 1; i + 1 < count; ++i) {
        tris.push_back(corners[0]);
        tris.push_back(corners[i]);
        tris.push_back(corners[i + 1]);
    }
    fillTriangles(tris.data(), tris.size(), color);
}

void Canvas::fillPolygon(const std::vector<PointF>& corners, Rgba color) {
    if (color.a == 0 || corners.size() < 3) return;
    // Only the rows and columns that can show: the canvas, and the clip a
    // partial redraw has set.
    RectI clip{0, 0, width(), height()};
    if (SDL_RenderIsClipEnabled(impl_->renderer)) {
        SDL_Rect r;
        SDL_RenderGetClipRect(impl_->renderer, &r);
        const int x1 = std::min(clip.w, r.x + r.w), y1 = std::min(clip.h, r.y + r.h);
        clip = {std::max(0, r.x), std::max(0, r.y), 0, 0};
        clip.w = x1 - clip.x;
        clip.h = y1 - clip.y;
    }
    auto& spans = impl_->spans;
    polygonSpans(corners.data(), corners.size(), clip, spans);
    if (spans.empty()) return;
    auto& rects = impl_->rects;
    rects.clear();
    for (const PixelSpan& s : spans) rects.push_back(SDL_Rect{s.x0, s.y, s.x1 - s.x0, 1});
    impl_->setBlend(color.a);
    SDL_SetRenderDrawColor(impl_->renderer, color.r, color.g, color.b, color.a);
    SDL_RenderFillRects(impl_->renderer, rects.data(), static_cast<int>(rects.size()));
}

void Canvas::fillCircle(PointF center, float radius, Rgba color) {
    if (radius <= 0.0f) return;
    const int n = circleSegments(radius);
    std::vector<PointF> tris;
    tris.reserve(static_cast<std::size_t>(3 * n));
    PointF prev{center.x + radius, center.y};
    for (int i = 1; i <= n; ++i) {
        const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(n);
        const PointF p{center.x + radius * std::cos(a), center.y + radius * std::sin(a)};
        tris.push_back(center);
        tris.push_back(prev);
        tris.push_back(p);
        prev = p;
    }
    fillTriangles(tris.data(), tris.size(), color);
}

void Canvas::ring(PointF center, float radius, float thickness, Rgba color) {
    const float r0 = std::max(0.0f, radius - 0.5f * thickness), r1 = radius + 0.5f * thickness;
    const int n = circleSegments(r1);
    std::vector<PointF> tris;
    tris.reserve(static_cast<std::size_t>(6 * n));
    for (int i = 0; i < n; ++i) {
        const float a0 = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(n);
        const float a1 = 2.0f * kPi * static_cast<float>(i + 1) / static_cast<float>(n);
        const PointF i0{center.x + r0 * std::cos(a0), center.y + r0 * std::sin(a0)};
        const PointF i1{center.x + r0 * std::cos(a1), center.y + r0 * std::sin(a1)};
        const PointF o0{center.x + r1 * std::cos(a0), center.y + r1 * std::sin(a0)};
        const PointF o1{center.x + r1 * std::cos(a1), center.y + r1 * std::sin(a1)};
        tris.insert(tris.end(), {i0, o0, o1, i0, o1, i1});
    }
    fillTriangles(tris.data(), tris.size(), color);
}

void Canvas::line(PointF a, PointF b, float width, Rgba color) {
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len <= 1e-6f) {
        const float h = 0.5f * width;
        const PointF sq[4] = {{a.x - h, a.y - h}, {a.x + h, a.y - h}, {a.x + h, a.y + h}, {a.x - h, a.y + h}};
        fillConvex(sq, 4, color);
        return;
    }
    const float nx = -dy / len * 0.5f * width, ny = dx / len * 0.5f * width;
    const PointF quad[6] = {{a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny},
                            {a.x + nx, a.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}};
    fillTriangles(quad, 6, color);
}

void Canvas::polyline(const std::vector<PointF>& points, float width, Rgba color, bool closed) {
    const std::size_t n = points.size();
    if (n == 0) return;
    std::vector<PointF> tris;
    tris.reserve(6 * n);
    auto band = [&](PointF a, PointF b) {
        const float dx = b.x - a.x, dy = b.y - a.y;
        const float len = std::sqrt(dx * dx + dy * dy);
        if (len <= 1e-6f) return;
        const float nx = -dy / len * 0.5f * width, ny = dx / len * 0.5f * width;
        tris.insert(tris.end(), {PointF{a.x + nx, a.y + ny}, PointF{b.x + nx, b.y + ny},
                                 PointF{b.x - nx, b.y - ny}, PointF{a.x + nx, a.y + ny},
                                 PointF{b.x - nx, b.y - ny}, PointF{a.x - nx, a.y - ny}});
    };
    for (std::size_t i = 0; i + 1 < n; ++i) band(points[i], points[i + 1]);
    if (closed && n > 2) band(points[n - 1], points[0]);
    fillTriangles(tris.data(), tris.size(), color);
    // Round joints (only where a band is wide enough for a notch to show).
    if (width > 2.5f && color.a == 255)
        for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
            fillCircle(points[i], 0.5f * width, color);
}

void Canvas::text(int x, int y, const std::string& s, Rgba color, int scale) {
    scale = std::max(scale, 1);
    auto& rects = impl_->rects;
    rects.clear();
    int pen_x = x, pen_y = y;
    font::forEachCode(s, [&](std::uint32_t code) {
        if (code == '\n') {
            pen_x = x;
            pen_y += font::kLineAdvance * scale;
            return;
        }
        const font::Glyph& g = font::glyph(code);
        for (int row = 0; row < font::kGlyphHeight; ++row) {
            const std::uint8_t bits = g[static_cast<std::size_t>(row)];
            // One rect per run of lit columns.
            for (int col = 0; col < font::kGlyphWidth;) {
                if (!(bits & (0x10u >> col))) {
                    ++col;
                    continue;
                }
                int end = col;
                while (end < font::kGlyphWidth && (bits & (0x10u >> end))) ++end;
                rects.push_back(SDL_Rect{pen_x + col * scale, pen_y + row * scale, (end - col) * scale, scale});
                col = end;
            }
        }
        pen_x += font::kAdvance * scale;
    });
    if (rects.empty()) return;
    impl_->setBlend(color.a);
    SDL_SetRenderDrawColor(impl_->renderer, color.r, color.g, color.b, color.a);
    SDL_RenderFillRects(impl_->renderer, rects.data(), static_cast<int>(rects.size()));
}

int Canvas::textWidth(const std::string& s, int scale) {
    scale = std::max(scale, 1);
    int widest = 0, width = 0;
    font::forEachCode(s, [&](std::uint32_t code) {
        if (code == '\n') {
            width = 0;
            return;
        }
        width += font::kAdvance;
        widest = std::max(widest, width);
    });
    // The last glyph's trailing space column is not part of the text.
    return widest > 0 ? (widest - 1) * scale : 0;
}

int Canvas::textHeight(int scale) { return font::kGlyphHeight * std::max(scale, 1); }

void Canvas::blit(const Canvas& source, RectI from, RectI to) {
    if (&source == this || from.w <= 0 || from.h <= 0 || to.w <= 0 || to.h <= 0) return;
    impl_->flush();
    source.impl_->flush();
    SDL_Rect src{from.x, from.y, from.w, from.h};
    SDL_Rect dst{to.x, to.y, to.w, to.h};
    // The software renderer leaves its last clip rectangle (setClip, or a
    // caller's own drawing) on the surface, and a blit would obey it: a blit
    // is not drawing, so it covers the whole target, and the renderer's clip
    // is put back as it was.
    SDL_Rect kept;
    SDL_GetClipRect(impl_->surface, &kept);
    SDL_SetClipRect(impl_->surface, nullptr);
    if (from.w == to.w && from.h == to.h)
        SDL_BlitSurface(source.impl_->surface, &src, impl_->surface, &dst);
    else
        SDL_BlitScaled(source.impl_->surface, &src, impl_->surface, &dst);
    SDL_SetClipRect(impl_->surface, &kept);
}

Rgb Canvas::pixel(int x, int y) const {
    impl_->flush();
    const SDL_Surface* s = impl_->surface;
    x = std::clamp(x, 0, s->w - 1);
    y = std::clamp(y, 0, s->h - 1);
    const auto* row = static_cast<const std::uint8_t*>(s->pixels) + static_cast<std::ptrdiff_t>(y) * s->pitch;
    std::uint32_t v = 0;
    SDL_memcpy(&v, row + 4 * x, 4);
    Rgb c;
    SDL_GetRGB(v, s->format, &c.r, &c.g, &c.b);
    return c;
}

Image Canvas::image() const {
    impl_->flush();
    const SDL_Surface* s = impl_->surface;
    Image img;
    img.width = s->w;
    img.height = s->h;
    img.pixels.resize(static_cast<std::size_t>(s->w) * static_cast<std::size_t>(s->h));
    std::size_t k = 0;
    for (int y = 0; y < s->h; ++y) {
        const auto* row = static_cast<const std::uint8_t*>(s->pixels) + static_cast<std::ptrdiff_t>(y) * s->pitch;
        for (int x = 0; x < s->w; ++x) {
            std::uint32_t v = 0;
            SDL_memcpy(&v, row + 4 * x, 4);
            Rgb& c = img.pixels[k++];
            SDL_GetRGB(v, s->format, &c.r, &c.g, &c.b);
        }
    }
    return img;
}

void Canvas::copyPixels(std::vector<std::uint8_t>& out) const {
    impl_->flush();
    const SDL_Surface* s = impl_->surface;
    const std::size_t row_bytes = static_cast<std::size_t>(s->w) * 4;
    out.resize(row_bytes * static_cast<std::size_t>(s->h));
    for (int y = 0; y < s->h; ++y)
        std::memcpy(out.data() + static_cast<std::size_t>(y) * row_bytes,
                    static_cast<const std::uint8_t*>(s->pixels) + static_cast<std::ptrdiff_t>(y) * s->pitch, row_bytes);
}

PngPixels canvasPngLayout() {
    // The surface is XRGB8888: 0x00RRGGBB as a 32-bit word, B G R X in memory here.
    static_assert(SDL_BYTEORDER == SDL_LIL_ENDIAN, "frames are encoded as B, G, R, X bytes");
    return PngPixels::Bgrx;
}

void Canvas::savePng(const std::string& path, int compression) const {
    std::vector<std::uint8_t> pixels;
    copyPixels(pixels);
    writePngFile(path, width(), height(), pixels.data(), static_cast<std::size_t>(width()) * 4, compression,
                 canvasPngLayout());
}

}  // namespace traction::render

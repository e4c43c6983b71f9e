// The level view: the camera (fit, zoom to the cursor, pan by whole pixels so
// the cached level only scrolls), the level picture from the raster, and what
// the editor draws over it each frame: the grid, problems in red, the
// selection and its handles, the shape being drawn, the box being dragged.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "editor_impl.hpp"
#include "canvas_impl.hpp"
#include "traction/editor/level_background.hpp"
#include "traction/editor/level_measure.hpp"
#include "traction/render/image.hpp"
#include "traction/level_driving_line.hpp"
#include "traction/render/level_art.hpp"

namespace traction::editor {

using render::PointF;
using render::Rgba;

namespace {

constexpr double kMinZoom = 0.05, kMaxZoom = 200.0;  // px/m
constexpr Rgba kSelectColor{0, 210, 255};
constexpr Rgba kHoverColor{255, 255, 255, 150};
constexpr Rgba kProblemColor{255, 40, 40};
constexpr Rgba kDraftColor{255, 220, 0};
constexpr Rgba kHandleFill{255, 255, 255};
constexpr Rgba kHandleEdge{20, 20, 20};

std::vector<PointF> screen(const render::View& v, const std::vector<Vec2>& pts) {
    std::vector<PointF> out;
    out.reserve(pts.size());
    for (Vec2 p : pts) out.push_back(v.toScreen(p));
    return out;
}

// The outline of an object, in screen points (closed when `closed`).
void outline(render::Canvas& c, const render::View& v, const LevelDef& level, ObjectRef ref, Rgba color, float w) {
    const auto i = static_cast<std::size_t>(ref.index);
    auto shape = [&](const LevelShape& s) {
        if (s.kind == ShapeKind::Circle) {
            c.ring(v.toScreen(s.center), v.toPixels(s.radius), w, color);
            return;
        }
        c.polyline(screen(v, shapeOutline(s)), w, color, true);
    };
    switch (ref.kind) {
        case ObjectKind::Region: shape(level.regions[i].shape); break;
        case ObjectKind::Obstacle: shape(level.obstacles[i].shape); break;
        case ObjectKind::Wall: c.polyline(screen(v, level.walls[i].points), w + 2.0f, color, level.walls[i].loop); break;
        case ObjectKind::Spawn: c.ring(v.toScreen(level.spawns[i].position), v.toPixels(2.9) + 2.0f, w, color); break;
        case ObjectKind::Checkpoint:
            c.line(v.toScreen(level.checkpoints[i].a), v.toScreen(level.checkpoints[i].b), w + 2.0f, color);
            break;
        case ObjectKind::DrivingLine: c.polyline(screen(v, level.driving_line.points), w, color, true); break;
        case ObjectKind::Scenery: shape(sceneryShape(level.scenery[i])); break;
    }
}

void drawHandle(render::Canvas& c, const render::View& v, const Handle& h, bool active) {
    const PointF p = v.toScreen(h.position);
    if (h.kind == HandleKind::EdgeMiddle || h.kind == HandleKind::TrackInsert) {
        c.fillCircle(p, 3.5f, Rgba{255, 255, 255, 150});
        return;
    }
    if (h.kind == HandleKind::RectRotate || h.kind == HandleKind::SpawnHeading || h.kind == HandleKind::SlopeArrow ||
        h.kind == HandleKind::CircleRim || h.kind == HandleKind::TrackWidth || h.kind == HandleKind::SceneryTurn) {
        // Knobs that turn (orange) apart from the one that points downhill (blue).
        c.fillCircle(p, 5.5f, kHandleEdge);
        c.fillCircle(p, 4.0f, active ? kDraftColor : h.kind == HandleKind::SlopeArrow ? Rgba{90, 170, 255} : Rgba{255, 200, 60});
        return;
    }
    c.fillRect({static_cast<int>(p.x) - 4, static_cast<int>(p.y) - 4, 9, 9}, kHandleEdge);
    c.fillRect({static_cast<int>(p.x) - 3, static_cast<int>(p.y) - 3, 7, 7}, active ? kDraftColor : kHandleFill);
}

}  // namespace

Vec2 snapPoint(Vec2 p, double grid, bool snap) {
    const double step = snap && grid > 0.0 ? grid : 0.01;
    auto r = [&](double v) {
        const double q = std::round(v / step) * step;
        // Whole centimetres exactly: 12.34, not 12.340000000000002.
        return std::round(q * 100.0) / 100.0 + 0.0;
    };
    return {r(p.x), r(p.y)};
}

render::RectI Editor::Impl::viewport() const {
    const int w = frame ? frame->width() : opt.width, h = frame ? frame->height() : opt.height;
    return {kToolPanelWidth, kMenuHeight, std::max(1, w - kToolPanelWidth - kSidePanelWidth),
            std::max(1, h - kMenuHeight - kStatusHeight)};
}

void Editor::Impl::fitLevel() {
    view = render::pictureView(doc.level(), viewport());
    view.pixels_per_metre = std::clamp(view.pixels_per_metre, kMinZoom, kMaxZoom);
    view_set = true;
}

void Editor::Impl::zoomAt(double factor, int px, int py) {
    const Vec2 anchor = view.toWorld(px, py);
    view.pixels_per_metre = std::clamp(view.pixels_per_metre * factor, kMinZoom, kMaxZoom);
    // The point under the cursor stays under it.
    view.top_left = {anchor.x - px / view.pixels_per_metre, anchor.y + py / view.pixels_per_metre};
}

void Editor::Impl::panBy(int dx, int dy) {
    // Whole pixels, so the raster scrolls instead of redrawing.
    view.top_left = {view.top_left.x - dx / view.pixels_per_metre, view.top_left.y + dy / view.pixels_per_metre};
}

void Editor::Impl::centreOn(Vec2 world) {
    const render::RectI vp = viewport();
    const render::PointF at = view.toScreen(world);
    panBy(static_cast<int>(std::lround(vp.x + vp.w / 2.0 - at.x)), static_cast<int>(std::lround(vp.y + vp.h / 2.0 - at.y)));
}

Vec2 Editor::Impl::toWorld(int px, int py) const { return view.toWorld(px, py); }
Vec2 Editor::Impl::snapped(Vec2 p) const { return snapPoint(p, grid, snap); }

Vec2 Editor::Impl::snappedToObjects(Vec2 p, const std::vector<ObjectRef>& exclude) {
    last_snap.reset();
    if (object_snap)
        if (auto s = snapToObjects(doc.gestureBase(), p, kObjectSnapPx / view.pixels_per_metre, exclude)) {
            last_snap = s;
            // A corner exactly; a point on an edge to the centimetre, as the panels show it.
            return s->corner ? s->point : Vec2{std::round(s->point.x * 100.0) / 100.0, std::round(s->point.y * 100.0) / 100.0};
        }
    return snapped(p);
}

std::vector<ObjectRef> Editor::Impl::withTracks(const std::vector<ObjectRef>& objects) const {
    std::vector<ObjectRef> out = objects;
    for (const ObjectRef& r : objects)
        if (const int id = madeBy(doc.gestureBase(), r))
            for (const ObjectRef& part : trackObjects(doc.gestureBase(), id)) out.push_back(part);
    return out;
}
double Editor::Impl::pickTolerance() const { return 6.0 / view.pixels_per_metre; }
double Editor::Impl::knobDistance() const { return 24.0 / view.pixels_per_metre; }

void Editor::Impl::drawLevelView() {
    const render::Canvas& picture = raster->update(displayLevel(), doc.revision(), view);
    frame->blit(picture, {0, 0, picture.width(), picture.height()}, {0, 0, frame->width(), frame->height()});
    drawBackground();
}

void Editor::Impl::dropBackground() {
    if (background.texture) SDL_DestroyTexture(background.texture);
    background = BackgroundPicture{};
}

void Editor::Impl::drawBackground() {
    const std::optional<LevelBackground> bg = levelBackground(doc.level());
    if (!bg || bg->file.empty()) {
        if (!background.path.empty()) dropBackground();
        return;
    }
    // Relative to the level's folder, as the note is kept with the level.
    namespace fs = std::filesystem;
    fs::path file(bg->file);
    if (file.is_relative() && !doc.path().empty()) file = fs::path(doc.path()).parent_path() / file;
    const std::string path = file.lexically_normal().string();
    if (path != background.path) {
        dropBackground();
        background.path = path;
        try {
            const render::Image img = render::loadPng(path);
            SDL_Surface* s = SDL_CreateRGBSurfaceWithFormat(0, img.width, img.height, 24, SDL_PIXELFORMAT_RGB24);
            if (!s) throw std::runtime_error(SDL_GetError());
            for (int y = 0; y < img.height; ++y) {
                auto* row = static_cast<std::uint8_t*>(s->pixels) + static_cast<std::ptrdiff_t>(y) * s->pitch;
                for (int x = 0; x < img.width; ++x) {
                    const Rgb c = img.at(x, y);
                    row[3 * x] = c.r;
                    row[3 * x + 1] = c.g;
                    row[3 * x + 2] = c.b;
                }
            }
            background.texture = SDL_CreateTextureFromSurface(frame->impl().renderer, s);
            SDL_FreeSurface(s);
            if (!background.texture) throw std::runtime_error(SDL_GetError());
            background.width = img.width;
            background.height = img.height;
        } catch (const std::exception& e) {
            background.error = e.what();  // shown in the Level tab (typing a path would flood the messages)
        }
    }
    if (!background.texture) return;
    // Over the level picture, under everything the editor draws: the
    // canvas's queued drawing first, then SDL scales the texture.
    frame->impl().flush();
    const PointF tl = view.toScreen(bg->origin);
    const double px = bg->metres_per_pixel * view.pixels_per_metre;
    const SDL_FRect to{tl.x, tl.y, static_cast<float>(background.width * px), static_cast<float>(background.height * px)};
    const render::RectI vp = viewport();
    const SDL_Rect clip{vp.x, vp.y, vp.w, vp.h};
    SDL_RenderSetClipRect(frame->impl().renderer, &clip);
    SDL_SetTextureBlendMode(background.texture, SDL_BLENDMODE_BLEND);
    SDL_SetTextureAlphaMod(background.texture, static_cast<Uint8>(std::lround(bg->opacity * 255.0)));
    SDL_RenderCopyF(frame->impl().renderer, background.texture, nullptr, &to);
    SDL_RenderSetClipRect(frame->impl().renderer, nullptr);
    frame->impl().blend = SDL_BLENDMODE_INVALID;  // the canvas sets its own again
}

void Editor::Impl::drawOverlays() {
    render::Canvas& c = *frame;
    const LevelDef& level = doc.level();
    const render::RectI vp = viewport();
    c.setClip(vp);

    // Bounded whatever the view holds: a zoom that is not a positive number
    // draws no grid, and the step grows at most 64 times.
    if (show_grid && view.pixels_per_metre > 0.0 && std::isfinite(view.pixels_per_metre) && grid > 0.0) {
        double step = grid;
        // Lines closer than this many pixels would hide the level.
        for (int k = 0; k < 64 && step * view.pixels_per_metre < 14.0; ++k)
            step *= step == grid && grid < 1.0 ? 2.0 : 5.0;
        const Vec2 a = view.toWorld(vp.x, vp.y + vp.h), b = view.toWorld(vp.x + vp.w, vp.y);
        const Rgba minor{255, 255, 255, 12}, major{255, 255, 255, 34};
        for (double x = std::ceil(a.x / step) * step; x <= b.x; x += step) {
            const float sx = view.toScreen({x, 0.0}).x;
            const bool big = std::fmod(std::fabs(std::round(x / step)), 10.0) == 0.0;
            c.fillRect({static_cast<int>(sx), vp.y, 1, vp.h}, big ? major : minor);
        }
        for (double y = std::ceil(a.y / step) * step; y <= b.y; y += step) {
            const float sy = view.toScreen({0.0, y}).y;
            const bool big = std::fmod(std::fabs(std::round(y / step)), 10.0) == 0.0;
            c.fillRect({vp.x, static_cast<int>(sy), vp.w, 1}, big ? major : minor);
        }
    }

    if (lap) drawLap();
    if (test_run) drawRun(race_frames.seconds());
    else if (watching) drawRun(watch_s);
    drawDirections();

    // What the check finds wrong, in red.
    std::set<ObjectRef> bad;
    for (const LoadError& p : doc.problems())
        if (auto ref = objectAtPointer(p.where()); ref && exists(level, *ref)) bad.insert(*ref);
    for (const ObjectRef& ref : bad) outline(c, view, level, ref, kProblemColor, 3.0f);

    // The object under the cursor (select tool, nothing dragged).
    if (tool == Tool::Select && drag.kind == DragKind::None && mouse_x >= 0)
        if (auto ref = pickObject(level, toWorld(mouse_x, mouse_y), pickTolerance()))
            if (!inSelection(*ref)) outline(c, view, level, *ref, kHoverColor, 1.5f);

    // The selection, a track whole: every part of a selected track (both
    // halves of its ring, its walls, checkpoints, spawns and line) outlined,
    // its handles once (issue 35: only the half-ring clicked showed).
    std::vector<ObjectRef> shown, with_handles;
    std::vector<int> tracks_shown;
    for (const ObjectRef& ref : selection) {
        if (!exists(level, ref)) continue;
        const int id = madeBy(level, ref);
        if (id && std::find(tracks_shown.begin(), tracks_shown.end(), id) != tracks_shown.end()) continue;
        with_handles.push_back(ref);
        if (!id) {
            shown.push_back(ref);
            continue;
        }
        tracks_shown.push_back(id);
        for (const ObjectRef& part : trackObjects(level, id)) shown.push_back(part);
    }
    for (const ObjectRef& ref : shown) outline(c, view, level, ref, kSelectColor, 2.0f);
    if (selection.size() <= 16)
        for (const ObjectRef& ref : with_handles) {
            const auto hs = handlesOf(level, ref, knobDistance());
            for (const Handle& h : hs) {
                if (h.kind == HandleKind::RectRotate || h.kind == HandleKind::SpawnHeading || h.kind == HandleKind::SlopeArrow ||
                    h.kind == HandleKind::SceneryTurn) {
                    c.line(view.toScreen(objectCenter(level, ref)), view.toScreen(h.position), 1.5f, kSelectColor);
                }
                if (h.kind == HandleKind::TrackWidth)  // from its control point (the one before it in the list)
                    for (const Handle& p : hs)
                        if (p.kind == HandleKind::TrackPoint && p.index == h.index)
                            c.line(view.toScreen(p.position), view.toScreen(h.position), 1.5f, kSelectColor);
                const bool active = (drag.kind == DragKind::Handle && drag.handle.object == h.object &&
                                     drag.handle.kind == h.kind && drag.handle.index == h.index) ||
                                    (h.kind == HandleKind::Vertex && ref == selection[0] && h.index == selected_vertex);
                drawHandle(c, view, h, active);
            }
        }

    // A track being drawn: its centreline and edges as they would be, closed.
    if (tool == Tool::Track && !draft.empty()) {
        std::vector<TrackControl> controls;
        for (Vec2 p : draft) controls.push_back({p, track_width});
        if (mouse_x >= 0) controls.push_back({snapped(toWorld(mouse_x, mouse_y)), track_width});
        const std::vector<TrackSample> samples = sampleCentreline(controls, 2.0);
        if (!samples.empty()) {
            std::vector<Vec2> centre;
            for (const TrackSample& t : samples) centre.push_back(t.p);
            c.polyline(screen(view, centre), 1.0f, Rgba{255, 220, 0, 140}, true);
            c.polyline(screen(view, offsetLoop(samples, 0.0, +1.0)), 2.0f, kDraftColor, true);
            c.polyline(screen(view, offsetLoop(samples, 0.0, -1.0)), 2.0f, kDraftColor, true);
        }
    }
    // The shape being drawn, to the cursor.
    if (!draft.empty()) {
        std::vector<PointF> pts = screen(view, draft);
        if (mouse_x >= 0) pts.push_back(view.toScreen(snapped(toWorld(mouse_x, mouse_y))));
        c.polyline(pts, 2.0f, kDraftColor, false);
        for (std::size_t i = 0; i < draft.size(); ++i) {
            const PointF p = view.toScreen(draft[i]);
            const bool first = i == 0 && draft.size() >= (tool == Tool::Wall ? 2u : 3u);
            c.fillRect({static_cast<int>(p.x) - 3, static_cast<int>(p.y) - 3, 7, 7}, first ? Rgba{0, 255, 120} : kDraftColor);
        }
    }
    // Where object snap pulls the dragged point: a ring on the corner or edge.
    if (last_snap && drag.kind != DragKind::None) {
        const PointF p = view.toScreen(last_snap->point);
        c.ring(p, 7.0f, 2.0f, Rgba{255, 60, 220});
        if (last_snap->corner) c.fillCircle(p, 2.5f, Rgba{255, 60, 220});
    }
    if (tool == Tool::Ruler && ruler) {
        const PointF a = view.toScreen(ruler->first), b = view.toScreen(ruler->second);
        c.line(a, b, 2.0f, kDraftColor);
        c.fillCircle(a, 3.0f, kDraftColor);
        c.fillCircle(b, 3.0f, kDraftColor);
        const std::string label = rulerText(ruler->first, ruler->second);
        const int lx = static_cast<int>((a.x + b.x) * 0.5f) + 8, ly = static_cast<int>((a.y + b.y) * 0.5f) - 6;
        c.fillRect({lx - 2, ly - 2, static_cast<int>(label.size()) * 6 + 4, 12}, Rgba{0, 0, 0, 170});
        c.text(lx, ly, label, kDraftColor);
    }
    if (drag.kind == DragKind::Box) {
        const PointF a = {static_cast<float>(drag.start_x), static_cast<float>(drag.start_y)};
        const PointF b = {static_cast<float>(mouse_x), static_cast<float>(mouse_y)};
        c.fillRect({static_cast<int>(std::min(a.x, b.x)), static_cast<int>(std::min(a.y, b.y)),
                    static_cast<int>(std::fabs(b.x - a.x)), static_cast<int>(std::fabs(b.y - a.y))},
                   Rgba{0, 210, 255, 40});
        c.polyline({a, {b.x, a.y}, b, {a.x, b.y}}, 1.0f, kSelectColor, true);
    }
    c.resetClip();
}

void Editor::Impl::drawDirections() {
    render::Canvas& c = *frame;
    const LevelDef& level = doc.level();
    constexpr Rgba kArrow{150, 200, 255, 230};
    // A chevron every 80 px along the rounded line, pointing the way round.
    const std::vector<Vec2> path = drivingLinePath(level.driving_line, 1.0);
    double run = 40.0;  // px to the next chevron
    for (std::size_t i = 0; i + 1 < path.size() + 1 && path.size() >= 3; ++i) {
        const PointF a = view.toScreen(path[i]), b = view.toScreen(path[(i + 1) % path.size()]);
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (len <= 0.0) continue;
        run -= len;
        if (run > 0.0) continue;
        run += 80.0;
        const float ux = static_cast<float>((b.x - a.x) / len), uy = static_cast<float>((b.y - a.y) / len);
        const PointF tip{b.x + ux * 4.0f, b.y + uy * 4.0f};
        c.line(tip, {tip.x - ux * 7.0f - uy * 5.0f, tip.y - uy * 7.0f + ux * 5.0f}, 1.5f, kArrow);
        c.line(tip, {tip.x - ux * 7.0f + uy * 5.0f, tip.y - uy * 7.0f - ux * 5.0f}, 1.5f, kArrow);
    }
    // Each checkpoint's crossing direction: across it, towards the next one
    // (the way a lap crosses it; the last, the finish, towards the first).
    const std::size_t n = level.checkpoints.size();
    for (std::size_t k = 0; k < n && n >= 2; ++k) {
        const LevelCheckpoint& cp = level.checkpoints[k];
        const LevelCheckpoint& next = level.checkpoints[(k + 1) % n];
        const Vec2 m = (cp.a + cp.b) * 0.5, to = (next.a + next.b) * 0.5 - m;
        Vec2 across{-(cp.b.y - cp.a.y), cp.b.x - cp.a.x};
        if (across.length() == 0.0) continue;
        across = across * (1.0 / across.length());
        if (dot(across, to) < 0.0) across = across * -1.0;
        const PointF p = view.toScreen(m);
        const float ux = static_cast<float>(across.x), uy = static_cast<float>(-across.y);  // screen y grows down
        const PointF tip{p.x + ux * 16.0f, p.y + uy * 16.0f};
        c.line(p, tip, 2.0f, kArrow);
        c.line(tip, {tip.x - ux * 6.0f - uy * 4.0f, tip.y - uy * 6.0f + ux * 4.0f}, 2.0f, kArrow);
        c.line(tip, {tip.x - ux * 6.0f + uy * 4.0f, tip.y - uy * 6.0f - ux * 4.0f}, 2.0f, kArrow);
    }
}

void Editor::Impl::drawRun(double t) {
    // Each car where the run has it now: a dot with a nose along its
    // heading, car 1 (the first on the grid) yellow, the others orange.
    render::Canvas& c = *frame;
    const std::size_t n = race_frames.frames();
    if (n == 0) return;
    for (int k = 0; k < race_frames.cars; ++k) {
        const RaceFrames::Pose pose = race_frames.at(k, t);
        const PointF p = view.toScreen({pose.x, pose.y});
        const PointF nose = view.toScreen({pose.x + 2.0 * std::cos(pose.heading), pose.y + 2.0 * std::sin(pose.heading)});
        const Rgba colour = k == 0 ? Rgba{255, 200, 60} : Rgba{255, 90, 40};
        c.fillCircle(p, 4.0f, colour);
        c.line(p, nose, 2.0f, colour);
    }
}

void Editor::Impl::drawLap() {
    render::Canvas& c = *frame;
    const std::vector<LapSample>& s = lap->samples;
    // The racing line the speed plan drove, thin and white, under the route.
    c.polyline(screen(view, lap->racing_line), 1.0f, Rgba{255, 255, 255, 110}, true);
    if (s.size() < 2) return;
    const LapMarks marks = lapMarks(s);
    const double top = marks.top >= 0 ? s[static_cast<std::size_t>(marks.top)].speed_mps : 0.0;
    // Each stretch in its speed's colour; a batch of one colour a polyline.
    for (std::size_t i = 1; i < s.size(); ++i)
        c.line(view.toScreen(s[i - 1].p), view.toScreen(s[i].p), 3.0f, speedColour(s[i].speed_mps, top));
    // Braking: magenta dots on the route; sliding: white rings round it
    // (colours the speed ramp does not use).
    for (std::size_t i = 1; i < s.size(); ++i) {
        const PointF p = view.toScreen(s[i].p);
        if (s[i].sliding) c.ring(p, 4.0f, 1.0f, Rgba{255, 255, 255, 200});
        if (s[i].braking) c.fillRect({static_cast<int>(p.x) - 1, static_cast<int>(p.y) - 1, 3, 3}, Rgba{255, 40, 255});
    }
    auto label = [&](int at, const char* what) {
        if (at < 0) return;
        const LapSample& m = s[static_cast<std::size_t>(at)];
        const PointF p = view.toScreen(m.p);
        c.fillCircle(p, 5.0f, Rgba{255, 255, 255});
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s %.0f km/h", what, m.speed_mps * 3.6);
        c.fillRect({static_cast<int>(p.x) + 7, static_cast<int>(p.y) - 6, static_cast<int>(std::strlen(buf)) * 6 + 4, 12},
                   Rgba{0, 0, 0, 170});
        c.text(static_cast<int>(p.x) + 9, static_cast<int>(p.y) - 4, buf, Rgba{255, 255, 255});
    };
    label(marks.top, "top");
    label(marks.slowest, "slowest");
}

std::string Editor::Impl::cursorReport() const {
    if (mouse_x < 0) return "";
    const Vec2 p = toWorld(mouse_x, mouse_y);
    const LevelDef& level = doc.level();
    char buf[320];
    int len = std::snprintf(buf, sizeof buf, "x %8.2f m  y %8.2f m   ", p.x, p.y);
    // The top region containing the point decides it (paint order), as a wheel would see it.
    int region = -1;
    for (int i = static_cast<int>(level.regions.size()) - 1; i >= 0 && region < 0; --i)
        if (pointInShape(level.regions[static_cast<std::size_t>(i)].shape, p)) region = i;
    const int surface = region >= 0 ? level.regions[static_cast<std::size_t>(region)].surface : level.default_surface;
    const std::string name = surface >= 0 && surface < static_cast<int>(level.surfaces.size())
                                 ? level.surfaces[static_cast<std::size_t>(surface)].name
                                 : "?";
    if (region < 0) {
        len += std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), "%s (default surface)", name.c_str());
    } else {
        const LevelRegion& r = level.regions[static_cast<std::size_t>(region)];
        len += std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), "%s (region %d /regions/%d%s%s%s)", name.c_str(),
                             region + 1, region, r.name.empty() ? "" : " \"", r.name.c_str(), r.name.empty() ? "" : "\"");
        len = std::min(len, static_cast<int>(sizeof buf) - 1);  // a long name was cut: what follows goes after it
        if (r.has_slope)
            len += std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len), "  slope %.1f° falling to %.0f°",
                                 r.slope.grade_deg, r.slope.downhill_deg);
    }
    std::string out = buf;
    if (tool == Tool::Ruler)
        if (const auto w = trackWidthAt(level, p)) {
            char wbuf[48];
            std::snprintf(wbuf, sizeof wbuf, "   track %.2f m wide here", *w);
            out += wbuf;
        }
    // What a click here may pick, top first (Alt+click or N takes the next).
    const std::vector<ObjectRef> under = objectsAt(level, p, pickTolerance());
    if (under.size() > 1) {
        out += "   here:";
        for (std::size_t k = 0; k < under.size() && k < 4; ++k)
            out += std::string(k ? ", " : " ") + objectShortName(under[k]);
        if (under.size() > 4) out += ", +" + std::to_string(under.size() - 4);
    }
    return out;
}

}  // namespace traction::editor

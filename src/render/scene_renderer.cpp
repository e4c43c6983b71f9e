#include "traction/render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "game_look.hpp"
#include "hud.hpp"
#include "traction/physics/constants.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// Ground shown round the level's outermost parts, m.
constexpr double kMargin = 10.0;
// The cached background's size limits: a side, and all its pixels (128 MiB).
constexpr double kCacheMaxSide = kMaxCanvasSide;
constexpr double kCacheMaxPixels = 32.0 * 1024 * 1024;
// A tyre that jumps further than this in a tick was teleported (a reset), m.
constexpr double kMarkJump = 5.0;
// A skidding tyre that moved less than this leaves its mark with the next move, m.
constexpr double kMarkMinStep = 0.02;
// The most of a following view's height at its top the car is kept out
// of (the HUD's band; clampedCentre).
constexpr double kMaxTopBand = 0.5;
// The look-ahead camera shows where the car will be this much later, s.
constexpr double kLookAheadS = 0.6;
// The chase camera turns this far towards the car's heading each frame (of what is left).
constexpr double kChaseFollow = 0.2;
// A car in the air (docs/rendering.md): 6 % larger a metre up, its shadow
// 0.6 m a metre to the south-east (a sun from the north-west, high), a
// third dark.
constexpr double kShadowGrow = 0.06;
constexpr double kShadowSlant = 0.6;
constexpr Rgba kShadow{0, 0, 0, 90};
constexpr double kHalfTurn = 0.5 * physics::kPi;  // rad: heading 0 (east) points up the screen

Aabb grown(Aabb b, double m) {
    b.min = b.min - Vec2{m, m};
    b.max = b.max + Vec2{m, m};
    return b;
}

}  // namespace

Vec2 clampedCentre(const Aabb& box, Vec2 centre, double view_w_m, double view_h_m, double angle_rad,
                   double top_band) {
    // The turned view's extent along the world's axes (its bounding box):
    // inside the box, the view is.
    const double c = std::fabs(std::cos(angle_rad)), s = std::fabs(std::sin(angle_rad));
    const double hx = 0.5 * (c * view_w_m + s * view_h_m), hy = 0.5 * (s * view_w_m + c * view_h_m);
    auto axis = [](double v, double lo, double hi, double half) {
        return hi - lo <= 2.0 * half ? 0.5 * (lo + hi) : std::clamp(v, lo + half, hi - half);
    };
    Vec2 at{axis(centre.x, box.min.x, box.max.x, hx), axis(centre.y, box.min.y, box.max.y, hy)};
    // The top band (a north-up view's top quarter) holds the HUD and the
    // race panel: the car followed stays below it, the view reaching past
    // the level's top edge by what that takes rather than the car going under them.
    if (angle_rad == 0.0) at.y = std::max(at.y, centre.y - hy + top_band * view_h_m);
    return at;
}

namespace {

}  // namespace

struct SceneRenderer::Impl {
    using Mark = SkidMark;

    std::shared_ptr<const LevelDef> level;
    // The level as drawn: the level itself, or a copy in the surfaces'
    // colours a scene had (setSurface), and those colours.
    std::shared_ptr<const LevelDef> drawn;
    std::vector<Rgb> drawn_colors;
    SceneOptions options;
    Canvas frame;
    Aabb box;  // the level and its margin, m
    Rgb ground;
    std::vector<std::size_t> props;  // obstacle index of each World prop

    std::optional<Canvas> cache;
    View cache_view;
    std::optional<double> chase_angle;  // the chase camera's angle now, rad

    std::vector<Mark> marks;   // oldest first: marks[0, baked) are in the cache (the flat look)
    std::size_t baked = 0;
    std::size_t first_live_mark = 0;  // the game look: marks before this one have faded
    using Tyres = std::vector<std::optional<std::array<Vec2, 4>>>;
    Tyres last_tyres;          // per car, where each tyre was last
    // After each of the last kSkidMarkRollbackTicks ticks, last_tyres (a
    // ring by tick), for a rollback to put back.
    struct Kept {
        std::uint64_t tick_plus_1 = 0;  // 0: none
        Tyres tyres;
    };
    std::vector<Kept> kept = std::vector<Kept>(kSkidMarkRollbackTicks);
    std::optional<std::uint64_t> last_tick;  // of the last addSkidMarks
    View view;
    RectI hud_box{};

    Impl(std::shared_ptr<const LevelDef> lv, SceneOptions opt)
        : level(std::move(lv)), options(opt), frame(opt.width, opt.height) {}

    // The background at `ppm` px/m (or as near as the size limits allow).
    void ensureCache(double ppm) {
        const double ew = box.max.x - box.min.x, eh = box.max.y - box.min.y;
        const double limit = std::min({kCacheMaxSide / ew, kCacheMaxSide / eh,
                                       std::sqrt(kCacheMaxPixels / (ew * eh))});
        const double want = std::min(ppm, limit);
        if (cache && cache_view.pixels_per_metre == want) return;
        const int w = std::clamp(static_cast<int>(std::ceil(ew * want)), 1, kMaxCanvasSide);
        const int h = std::clamp(static_cast<int>(std::ceil(eh * want)), 1, kMaxCanvasSide);
        cache.reset();  // free the old one first: they can be large
        cache.emplace(w, h, ground);
        cache_view.top_left = {box.min.x, box.max.y};
        cache_view.pixels_per_metre = want;
        drawLevel(*cache, *drawn, cache_view, art());
        drawRacingLine(*cache, cache_view);
        if (!game())
            for (std::size_t i = 0; i < baked; ++i) drawMark(marks[i]);
    }

    bool game() const { return options.look == Look::Game; }
    LevelArtOptions art() const {
        LevelArtOptions a;
        a.game = game();
        return a;
    }

    // The game look's marks, drawn every frame, fading with their age.
    void drawLiveMarks(const View& v, double now_s) {
        first_live_mark = std::min(first_live_mark, marks.size());
        // A rollback turns the clock back: marks just faded may show again.
        while (first_live_mark > 0 && now_s - marks[first_live_mark - 1].time_s <= kSkidMarkLifeS) --first_live_mark;
        while (first_live_mark < marks.size() && now_s - marks[first_live_mark].time_s > kSkidMarkLifeS)
            ++first_live_mark;
        const Vec2 c = v.toWorld(0.5 * frame.width(), 0.5 * frame.height());
        const double reach = std::hypot(frame.width(), frame.height()) / v.pixels_per_metre;
        for (std::size_t i = first_live_mark; i < marks.size(); ++i) {
            const Mark& mk = marks[i];
            if ((mk.a - c).length() > reach) continue;
            const double fade = 1.0 - std::max(0.0, now_s - mk.time_s) / kSkidMarkLifeS;
            const auto alpha = static_cast<std::uint8_t>(std::lround(kSkidColor.a * fade));
            if (alpha < 4) continue;
            frame.line(v.toScreen(mk.a), v.toScreen(mk.b), std::max(1.5f, v.toPixels(mk.width_m)),
                       Rgba{kSkidColor.r, kSkidColor.g, kSkidColor.b, alpha});
        }
    }

    // The background's colour beyond the level: its default surface's,
    // out of play when a wall goes round it.
    void groundColor() {
        ground = drawn->surfaces.at(static_cast<std::size_t>(drawn->default_surface)).color;
        if (playLoop(*drawn) >= 0) ground = outOfPlay(ground);
    }

    // The surfaces in the scene's colours: a change (rain, or the rain
    // gone) redraws the background in them.
    void useColors(const std::vector<Rgb>& colors) {
        if (colors.empty() || colors.size() != level->surfaces.size() || colors == drawn_colors) return;
        drawn_colors = colors;
        bool own = true;
        for (std::size_t i = 0; i < colors.size(); ++i) own = own && colors[i] == level->surfaces[i].color;
        if (own) {
            drawn = level;
        } else {
            auto copy = std::make_shared<LevelDef>(*level);
            for (std::size_t i = 0; i < colors.size(); ++i) copy->surfaces[i].color = colors[i];
            drawn = std::move(copy);
        }
        groundColor();
        cache.reset();
    }

    // The racing line, if one was given: 0.5 m wide, at least 2 px.
    void drawRacingLine(Canvas& canvas, const View& v) const {
        if (options.racing_line.size() < 2) return;
        std::vector<PointF> pts;
        pts.reserve(options.racing_line.size());
        for (const Vec2 p : options.racing_line) pts.push_back(v.toScreen(p));
        canvas.polyline(pts, std::max(2.0f, v.toPixels(0.5)), kRacingLineColor, true);
    }

    void drawMark(const Mark& m) { drawMarkOn(*cache, cache_view, m); }
    static void drawMarkOn(Canvas& canvas, const View& v, const Mark& m) {
        canvas.line(v.toScreen(m.a), v.toScreen(m.b), std::max(1.5f, v.toPixels(m.width_m)), kSkidColor);
    }

    // A scene of tick `tick` after the last one of `last_tick`: a tick not
    // after it is a rollback to it, and what was laid from it on goes.
    void rollBackTo(std::uint64_t tick) {
        std::size_t keep = marks.size();
        while (keep > 0 && marks[keep - 1].tick >= tick) --keep;
        if (keep < baked) {  // into the cache (the flat look): redrawn without them
            baked = keep;
            if (!game()) cache.reset();
        }
        marks.resize(keep);
        // The tyres' places after the tick before, if kept (else afresh).
        const Kept* before = nullptr;
        if (tick > 0) {
            const Kept& k = kept[(tick - 1) % kSkidMarkRollbackTicks];
            if (k.tick_plus_1 == tick) before = &k;
        }
        if (before) last_tyres = before->tyres;
        else last_tyres.clear();
        // What was kept of that tick and later is of the run taken back.
        for (Kept& k : kept)
            if (k.tick_plus_1 > tick) k.tick_plus_1 = 0;
    }

    // Copies the part of the background in `view` onto the frame.
    void blitBackground() {
        const double k = cache_view.pixels_per_metre / view.pixels_per_metre;  // cache px per frame px
        const double sx = (view.top_left.x - cache_view.top_left.x) * cache_view.pixels_per_metre;
        const double sy = (cache_view.top_left.y - view.top_left.y) * cache_view.pixels_per_metre;
        const double sw = frame.width() * k, sh = frame.height() * k;
        const double x0 = std::max(sx, 0.0), y0 = std::max(sy, 0.0);
        const double x1 = std::min(sx + sw, static_cast<double>(cache->width()));
        const double y1 = std::min(sy + sh, static_cast<double>(cache->height()));
        RectI from{static_cast<int>(std::lround(x0)), static_cast<int>(std::lround(y0)), 0, 0};
        from.w = static_cast<int>(std::lround(x1)) - from.x;
        from.h = static_cast<int>(std::lround(y1)) - from.y;
        RectI to{static_cast<int>(std::lround((from.x - sx) / k)), static_cast<int>(std::lround((from.y - sy) / k)), 0, 0};
        to.w = static_cast<int>(std::lround((from.x + from.w - sx) / k)) - to.x;
        to.h = static_cast<int>(std::lround((from.y + from.h - sy) / k)) - to.y;
        const bool covers = to.x <= 0 && to.y <= 0 && to.x + to.w >= frame.width() && to.y + to.h >= frame.height();
        if (!covers) frame.clear(ground);
        if (from.w > 0 && from.h > 0) frame.blit(*cache, from, to);
    }
};

SceneRenderer::SceneRenderer(std::shared_ptr<const LevelDef> level, SceneOptions options) {
    if (!level) throw std::invalid_argument("SceneRenderer: no level");
    impl_ = std::make_unique<Impl>(std::move(level), options);
    Impl& m = *impl_;
    m.box = grown(levelBounds(*m.level), kMargin);
    m.drawn = m.level;
    for (const SurfaceDef& s : m.level->surfaces) m.drawn_colors.push_back(s.color);
    // Beyond the cached background is beyond the level: out of play, when it has a wall round it.
    m.groundColor();
    for (std::size_t i = 0; i < m.level->obstacles.size(); ++i)
        if (m.level->obstacles[i].mass_kg > 0.0) m.props.push_back(i);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::addSkidMarks(const SceneSnapshot& now) {
    Impl& m = *impl_;
    if (!m.options.skid_marks) return;
    if (m.last_tick && now.tick <= *m.last_tick) m.rollBackTo(now.tick);
    m.last_tick = now.tick;
    m.last_tyres.resize(now.cars.size());
    for (std::size_t i = 0; i < now.cars.size(); ++i) {
        const CarSnapshot& car = now.cars[i];
        if (!m.last_tyres[i]) {
            m.last_tyres[i].emplace();
            for (std::size_t k = 0; k < 4; ++k) (*m.last_tyres[i])[k] = car.tyres[k].position;
            continue;
        }
        auto& last = *m.last_tyres[i];
        for (std::size_t k = 0; k < 4; ++k) {
            const TyreSnapshot& t = car.tyres[k];
            const double step = (t.position - last[k]).length();
            if (!t.skidding || step > kMarkJump) {
                last[k] = t.position;
                continue;
            }
            if (step < kMarkMinStep) continue;
            m.marks.push_back({last[k], t.position, car.tyre_width_m, now.tick, now.time_s});
            last[k] = t.position;
        }
    }
    // Marks older than a rollback goes back are for good: into the cache.
    while (m.baked < m.marks.size() && m.marks[m.baked].tick + kSkidMarkRollbackTicks <= now.tick) {
        if (m.cache && !m.game()) m.drawMark(m.marks[m.baked]);
        ++m.baked;
    }
    Impl::Kept& k = m.kept[now.tick % kSkidMarkRollbackTicks];
    k.tick_plus_1 = now.tick + 1;
    k.tyres = m.last_tyres;  // (the ring's vectors keep their room: no allocation once warm)
}

void SceneRenderer::clearSkidMarks() {
    Impl& m = *impl_;
    m.marks.clear();
    m.baked = 0;
    m.first_live_mark = 0;
    m.last_tyres.clear();
    for (Impl::Kept& k : m.kept) k.tick_plus_1 = 0;
    m.last_tick.reset();
    m.cache.reset();  // rebuilt without them at the next frame
}

std::size_t SceneRenderer::skidMarkCount() const { return impl_->marks.size(); }
const std::vector<SkidMark>& SceneRenderer::skidMarks() const { return impl_->marks; }

View SceneRenderer::cameraView(const SceneSnapshot& scene, CameraMode camera, std::size_t focus) const {
    const Impl& m = *impl_;
    const int w = m.frame.width(), h = m.frame.height();
    if (camera == CameraMode::Overview || scene.cars.empty()) {
        const RectI& a = m.options.overview_area;
        return fitView(m.box, a.w > 0 && a.h > 0 ? a : RectI{0, 0, w, h});
    }
    focus = std::min(focus, scene.cars.size() - 1);
    const double view_h = std::max(m.options.follow_view_height_m, 1.0);
    const double ppm = h / view_h;
    const CarSnapshot& car = scene.cars[focus];
    Vec2 centre = car.position;
    if (camera == CameraMode::LookAhead || camera == CameraMode::Chase) {
        // Where the car will be in kLookAheadS, at most a third of the view ahead.
        const double ahead = std::min(car.speed_mps * kLookAheadS, view_h / 3.0);
        centre = centre + Vec2{std::cos(car.heading_rad), std::sin(car.heading_rad)} * ahead;
    }
    // The chase camera turns so the car's forward points up the screen.
    const double angle = camera == CameraMode::Chase ? m.chase_angle.value_or(car.heading_rad - kHalfTurn) : 0.0;
    // Kept out of the HUD's band at the top, and a car's length more.
    const double band = m.options.hud ? std::min(kMaxTopBand, (hudBottom(std::max(1, h / 360)) + 0.5 * car.length_m * ppm) / h)
                                      : 0.0;
    return centeredView(clampedCentre(m.box, centre, w / ppm, h / ppm, angle, band), ppm, w, h, angle);
}

void SceneRenderer::setFollowViewHeight(double metres) {
    if (!(metres >= 1.0 && metres <= 100000.0))
        throw std::invalid_argument("SceneRenderer: a view height of 1..100000 m, got " + std::to_string(metres));
    impl_->options.follow_view_height_m = metres;
}

double SceneRenderer::followViewHeight() const { return impl_->options.follow_view_height_m; }

void SceneRenderer::draw(const SceneSnapshot& scene, CameraMode camera, std::size_t focus) {
    Impl& m = *impl_;
    if (camera == CameraMode::Chase && !scene.cars.empty()) {
        // The camera's angle follows the car's heading smoothly, the short way
        // round, so a wobbling drift does not shake the whole picture.
        const double target = scene.cars[std::min(focus, scene.cars.size() - 1)].heading_rad - kHalfTurn;
        const double now = m.chase_angle.value_or(target);
        m.chase_angle = now + kChaseFollow * std::remainder(target - now, 2.0 * physics::kPi);
    } else {
        m.chase_angle.reset();
    }
    m.useColors(scene.surface_colors);
    m.view = cameraView(scene, camera, focus);
    if (m.view.turned() && m.game()) {
        // The textured ground is dear to draw: the north-up cache, turned.
        m.ensureCache(m.view.pixels_per_metre);
        blitTurned(*m.cache, m.cache_view, m.frame, m.view, m.ground);
        drawMoving(m, scene, focus);
        return;
    }
    if (m.view.turned()) {
        // A turned view cannot copy the north-up cache: the level is drawn
        // for the frame, and the skid marks over it.
        drawLevel(m.frame, *m.drawn, m.view, LevelArtOptions{});
        m.drawRacingLine(m.frame, m.view);
        const Vec2 c = m.view.toWorld(0.5 * m.frame.width(), 0.5 * m.frame.height());
        const double reach = std::hypot(m.frame.width(), m.frame.height()) / m.view.pixels_per_metre;
        for (const Impl::Mark& mark : m.marks)
            if ((mark.a - c).length() < reach)
                m.frame.line(m.view.toScreen(mark.a), m.view.toScreen(mark.b), std::max(1.5f, m.view.toPixels(mark.width_m)),
                             kSkidColor);
        drawMoving(m, scene, focus);
        return;
    }
    m.ensureCache(m.view.pixels_per_metre);
    if (m.cache_view.pixels_per_metre == m.view.pixels_per_metre) {
        // Whole background pixels: the blit is a plain copy and cars sit
        // exactly where the background says they are.
        const double ppm = m.view.pixels_per_metre;
        m.view.top_left.x = m.cache_view.top_left.x +
                            std::round((m.view.top_left.x - m.cache_view.top_left.x) * ppm) / ppm;
        m.view.top_left.y = m.cache_view.top_left.y -
                            std::round((m.cache_view.top_left.y - m.view.top_left.y) * ppm) / ppm;
    }
    m.blitBackground();
    // The marks a rollback may still take back, over the background.
    // (The game look draws its fading marks in drawMoving.)
    if (!m.game())
        for (std::size_t i = m.baked; i < m.marks.size(); ++i) Impl::drawMarkOn(m.frame, m.view, m.marks[i]);
    drawMoving(m, scene, focus);
}

void SceneRenderer::drawMoving(Impl& m, const SceneSnapshot& scene, std::size_t focus) {
    if (m.game()) m.drawLiveMarks(m.view, scene.time_s);
    drawAddedStatics(m.frame, scene.statics, m.view, 1.0f);
    for (std::size_t i = 0; i < scene.props.size() && i < m.props.size(); ++i) {
        const LevelObstacle& o = m.level->obstacles[m.props[i]];
        drawObstacle(m.frame, o.shape, scene.props[i].position, scene.props[i].angle_rad, m.view,
                     kPropColor, 1.0f);
    }
    for (std::size_t i = 0; i < scene.cars.size(); ++i) {
        const Rgb colour = i < m.options.car_colors.size() ? m.options.car_colors[i] : carColor(i);
        if (m.game()) drawGameCar(m.frame, scene.cars[i], m.view, colour);
        else drawCar(m.frame, scene.cars[i], m.view, colour);
    }
    m.hud_box = {};
    if (m.options.hud && !scene.cars.empty()) {
        focus = std::min(focus, scene.cars.size() - 1);
        const int scale = std::max(1, m.frame.height() / 360);
        m.hud_box = drawHud(m.frame, scene.cars[focus], focus, scene.time_s, scale);
    }
}

const Canvas& SceneRenderer::frame() const { return impl_->frame; }
Canvas& SceneRenderer::frame() { return impl_->frame; }
const View& SceneRenderer::view() const { return impl_->view; }
RectI SceneRenderer::hudBox() const { return impl_->hud_box; }

void drawCar(Canvas& canvas, const CarSnapshot& car, const View& view, Rgb body) {
    const Vec2 f{std::cos(car.heading_rad), std::sin(car.heading_rad)};
    const Vec2 l{-f.y, f.x};
    // In the air (off a ramp) the car is drawn nearer the eye, kShadowGrow
    // larger a metre up, and its shadow falls kShadowSlant m a metre to the
    // south-east of it, on the ground where it will land.
    const double h = std::max(0.0, car.height_m);
    const double grow = 1.0 + kShadowGrow * h;
    const Vec2 c0 = car.position + f * car.body_offset_m;
    auto quad = [&](Vec2 center, Vec2 fwd, Vec2 left, double along0, double along1, double half_w, Rgba color) {
        const PointF q[4] = {view.toScreen(center + fwd * along0 + left * half_w),
                             view.toScreen(center + fwd * along1 + left * half_w),
                             view.toScreen(center + fwd * along1 - left * half_w),
                             view.toScreen(center + fwd * along0 - left * half_w)};
        canvas.fillConvex(q, 4, color);
    };
    const double hl = 0.5 * car.length_m, hw = 0.5 * car.width_m;
    if (h > 0.0) quad(c0 + Vec2{kShadowSlant * h, -kShadowSlant * h}, f, l, -hl, hl, hw, kShadow);
    const Vec2 c = c0;
    const double shl = hl * grow, shw = hw * grow;
    quad(c, f, l, -shl, shl, shw, body);
    // Windscreen and rear window, so the heading reads at a glance; clear of
    // the centre of mass, which shows the body colour.
    const Rgb glass{static_cast<std::uint8_t>(body.r / 3), static_cast<std::uint8_t>(body.g / 3),
                    static_cast<std::uint8_t>(body.b / 3 + 30)};
    quad(c, f, l, 0.18 * grow * car.length_m, 0.32 * grow * car.length_m, 0.4 * grow * car.width_m, glass);
    quad(c, f, l, -0.42 * grow * car.length_m, -0.34 * grow * car.length_m, 0.38 * grow * car.width_m, glass);
    // Tyres on top (they sit under the body, but their angles are the point).
    for (const TyreSnapshot& t : car.tyres) {
        const Vec2 tf{std::cos(t.angle_rad), std::sin(t.angle_rad)};
        const Vec2 tl{-tf.y, tf.x};
        const double half_w = std::max(0.5 * grow * car.tyre_width_m, 0.5 / view.pixels_per_metre);
        const Vec2 at = car.position + (t.position - car.position) * grow;
        quad(at, tf, tl, -0.5 * grow * car.tyre_length_m, 0.5 * grow * car.tyre_length_m, half_w, kTyreColor);
    }
}

}  // namespace traction::render

#include "traction/render/camera_frames.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "traction/race/standings.hpp"
#include "traction/render/palette.hpp"
#include "traction/render/scene_renderer.hpp"

namespace traction::render {

namespace {

constexpr Rgb kEmptyQuarter{28, 28, 32};  // a split's quarter with no car for it
constexpr Rgba kDivider{0, 0, 0};
constexpr Rgba kPanel{0, 0, 0, 160};
// The leader camera moves to a new leader once it has led this long, s: two
// cars side by side trade the lead tick by tick, and a cut each time would
// shake the picture from one to the other.
constexpr double kLeaderHoldS = 1.0;

}  // namespace

struct CameraFrames::Impl {
    std::shared_ptr<const LevelDef> level;
    CameraFramesOptions options;
    // The split's frame; otherwise the one renderer's own frame is drawn on
    // (no copy a frame).
    std::optional<Canvas> split_frame;
    // One renderer, or the split's four (each a quarter's size).
    std::vector<std::unique_ptr<SceneRenderer>> renderers;
    std::array<RectI, 4> quarters{};
    race::Standings standings;
    std::optional<std::size_t> followed;     // the leader camera's car
    std::size_t challenger = 0;              // leading, not yet followed ...
    std::uint64_t challenger_since = 0;      // ... since this tick

    void followLeader(const World& world) {
        const std::vector<std::size_t>& order = this->order();
        if (order.empty()) return;
        const std::size_t lead = order.front();
        if (!followed || lead == *followed || *followed >= order.size()) {
            followed = lead;
            challenger = lead;
            return;
        }
        if (lead != challenger) {
            challenger = lead;
            challenger_since = world.tick();
        }
        if (static_cast<double>(world.tick() - challenger_since) * world.dt() >= kLeaderHoldS) followed = lead;
    }

    Impl(std::shared_ptr<const LevelDef> lv, CameraFramesOptions o)
        : level(std::move(lv)), options(std::move(o)),
          standings(level, race::StandingsConfig{std::max(0, options.race_laps)},
                    options.racing_line.size() >= 3 ? options.racing_line : std::vector<Vec2>{}) {}

    bool split() const { return options.camera == CameraMode::Split; }

    // The race's standings (traction::race): the order, the laps, the finishes.
    void rank(const World& world) { standings.update(world); }
    const std::vector<std::size_t>& order() const { return standings.order(); }

    // Top right: each car's position, number and laps, in its colour.
    Canvas& frame() { return split_frame ? *split_frame : renderers.front()->frame(); }

    void drawPanel(std::size_t cars) {
        Canvas& frame = this->frame();
        const std::vector<std::size_t>& order = this->order();
        if (!options.race_panel || level->checkpoints.empty() || order.empty()) return;
        const int s = std::max(1, frame.height() / 360);
        const int line = 9 * s, pad = 4 * s;
        std::vector<std::string> rows;
        char buf[64];
        const int of = options.race_laps;
        for (std::size_t k = 0; k < order.size() && k < cars; ++k) {
            const int done = standings.cars()[order[k]].laps;
            if (of > 0 && done >= of) std::snprintf(buf, sizeof buf, "%zu  CAR %zu  FIN", k + 1, order[k] + 1);
            else if (of > 0) std::snprintf(buf, sizeof buf, "%zu  CAR %zu  L%d/%d", k + 1, order[k] + 1, done + 1, of);
            else std::snprintf(buf, sizeof buf, "%zu  CAR %zu  L%d", k + 1, order[k] + 1, done + 1);
            rows.emplace_back(buf);
        }
        int w = 0;
        for (const std::string& r : rows) w = std::max(w, Canvas::textWidth(r, s));
        const int swatch = 6 * s;
        const RectI panel{frame.width() - w - swatch - 4 * pad, pad, w + swatch + 3 * pad,
                          static_cast<int>(rows.size()) * line + 2 * pad - 2 * s};
        // In a split, under the top-right quarter's HUD would hide it: the middle then.
        const RectI at = split() ? RectI{(frame.width() - panel.w) / 2, (frame.height() - panel.h) / 2, panel.w, panel.h}
                                 : panel;
        frame.fillRect(at, kPanel);
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const int y = at.y + pad + static_cast<int>(k) * line;
            frame.fillRect({at.x + pad, y, swatch, 7 * s}, Rgba{carColor(order[k])});
            frame.text(at.x + 2 * pad + swatch, y, rows[k], Rgba{255, 255, 255}, s);
        }
    }
};

CameraFrames::CameraFrames(std::shared_ptr<const LevelDef> level, CameraFramesOptions options) {
    if (!level) throw std::invalid_argument("CameraFrames: no level");
    impl_ = std::make_unique<Impl>(std::move(level), std::move(options));
    Impl& m = *impl_;
    const int w = m.options.width, h = m.options.height;
    SceneOptions so;
    so.follow_view_height_m = m.options.follow_view_height_m;
    if (m.split()) {
        m.split_frame.emplace(w, h);
        // Half the height of world in half the height of frame: the cars at
        // the scale a full frame shows them.
        so.follow_view_height_m = 0.5 * m.options.follow_view_height_m;
        // Quarters of whole pixels; an odd side gives the right or lower ones the extra pixel.
        const int lw = w / 2, th = h / 2;
        m.quarters = {RectI{0, 0, lw, th}, RectI{lw, 0, w - lw, th}, RectI{0, th, lw, h - th},
                      RectI{lw, th, w - lw, h - th}};
        for (const RectI& q : m.quarters) {
            so.width = std::max(1, q.w);
            so.height = std::max(1, q.h);
            m.renderers.push_back(std::make_unique<SceneRenderer>(m.level, so));
        }
    } else {
        m.quarters = {RectI{0, 0, w, h}, RectI{}, RectI{}, RectI{}};
        so.width = w;
        so.height = h;
        if (m.options.camera == CameraMode::Overview) so.racing_line = m.options.racing_line;
        m.renderers.push_back(std::make_unique<SceneRenderer>(m.level, so));
    }
}

CameraFrames::~CameraFrames() = default;

void CameraFrames::addTick(const SceneSnapshot& scene, const World& world) {
    for (auto& r : impl_->renderers) r->addSkidMarks(scene);
    impl_->rank(world);
    impl_->followLeader(world);
}

void CameraFrames::draw(const SceneSnapshot& scene) {
    Impl& m = *impl_;
    const CameraMode cam = m.options.camera;
    if (!m.split()) {
        std::size_t focus = m.options.car;
        CameraMode mode = cam;
        if (cam == CameraMode::Leader) {
            focus = m.followed.value_or(0);
            mode = CameraMode::Follow;
        }
        SceneRenderer& r = *m.renderers.front();
        r.draw(scene, mode, focus);
        m.drawPanel(scene.cars.size());
        return;
    }
    Canvas& frame = *m.split_frame;
    for (std::size_t q = 0; q < 4; ++q) {
        const std::size_t car = m.options.car + q;
        const RectI& at = m.quarters[q];
        if (car >= scene.cars.size()) {
            frame.fillRect(at, Rgba{kEmptyQuarter});
            continue;
        }
        SceneRenderer& r = *m.renderers[q];
        r.draw(scene, CameraMode::Follow, car);
        frame.blit(r.frame(), {0, 0, at.w, at.h}, at);
    }
    // The dividers, 2 px (at least one a side at small sizes).
    const int t = std::max(1, frame.height() / 360);
    frame.fillRect({m.quarters[1].x - t, 0, 2 * t, frame.height()}, kDivider);
    frame.fillRect({0, m.quarters[2].y - t, frame.width(), 2 * t}, kDivider);
    m.drawPanel(scene.cars.size());
}

const Canvas& CameraFrames::frame() const { return impl_->frame(); }
const std::vector<std::size_t>& CameraFrames::order() const { return impl_->order(); }
const race::Standings& CameraFrames::standings() const { return impl_->standings; }
std::size_t CameraFrames::followedLeader() const { return impl_->followed.value_or(0); }
RectI CameraFrames::quarter(int q) const { return impl_->quarters.at(static_cast<std::size_t>(q)); }
const View& CameraFrames::view(int quarter) const {
    const auto& rs = impl_->renderers;
    return rs.at(std::min(static_cast<std::size_t>(std::max(quarter, 0)), rs.size() - 1))->view();
}

}  // namespace traction::render

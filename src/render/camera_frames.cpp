#include "traction/render/camera_frames.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
constexpr Rgb kStrip{16, 16, 20};  // a split's panel strip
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
    race::Standings standings;               // the race's (traction::race), after the last tick
    std::vector<std::size_t> order;          // standings' order, the leader first
    std::vector<int> laps;                   // by car, after the last tick
    std::vector<std::uint64_t> finished_at;  // by car: the tick it did the race's laps (0: not yet)
    std::optional<std::size_t> followed;     // the leader camera's car
    std::size_t challenger = 0;              // leading, not yet followed ...
    std::uint64_t challenger_since = 0;      // ... since this tick
    double dt = 1.0 / 60.0;                  // the World's tick, s
    std::vector<Overlay> overlays;           // the last frame's
    std::vector<std::string> panel_rows, result_rows;
    int strip_h = 0;                         // a split's panel strip at the bottom, px

    void followLeader(const World& world) {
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
    bool panel() const { return options.race_panel && !level->checkpoints.empty(); }
    int scale() const { return std::max(1, options.height / 360); }

    // A row of the panel: position, car (numbered from 1, as the results
    // table and the HUD number them) and lap.
    std::string panelRow(std::size_t position, std::size_t car) const {
        char buf[64];
        const int done = laps[car], of = options.race_laps;
        const std::string name = carName(car);
        if (of > 0 && done >= of) std::snprintf(buf, sizeof buf, "%zu  %s  FIN", position + 1, name.c_str());
        else if (of > 0) std::snprintf(buf, sizeof buf, "%zu  %s  L%d/%d", position + 1, name.c_str(), done + 1, of);
        else std::snprintf(buf, sizeof buf, "%zu  %s  L%d", position + 1, name.c_str(), done + 1);
        return buf;
    }
    // The widest a row gets (two-digit positions and cars, the race's laps):
    // what the panel's strip and column are sized for before the race runs.
    int rowWidth() const {
        const int of = std::max(options.race_laps, 10);
        const std::string widest = "99  CAR 99  L" + std::to_string(of) + "/" + std::to_string(of);
        const int s = scale();
        return Canvas::textWidth(widest, s) + 6 * s + 3 * 4 * s;  // text, swatch, padding
    }

    // The race's standings (traction::race): the order, the laps, the finishes.
    void rank(const World& world) {
        dt = world.dt();
        standings.update(world);
        order = standings.order();
        const std::vector<race::CarStanding>& cars = standings.cars();
        laps.resize(cars.size());
        finished_at.assign(cars.size(), 0);
        for (std::size_t i = 0; i < cars.size(); ++i) {
            laps[i] = cars[i].laps;
            if (cars[i].finished) finished_at[i] = std::max<std::uint64_t>(1, cars[i].finish_tick);
        }
    }

    Canvas& frame() { return split_frame ? *split_frame : renderers.front()->frame(); }

    // Each car's position, number and laps, in its colour: a column at the
    // top right (as many rows as fit, then "+N MORE"), or under a split's
    // quarters a strip of cells, row after row.
    void drawPanel(std::size_t cars) {
        panel_rows.clear();
        if (!panel() || order.empty()) return;
        Canvas& f = frame();
        const int s = scale();
        const int line = 9 * s, pad = 4 * s, swatch = 6 * s;
        for (std::size_t k = 0; k < order.size() && k < cars; ++k) panel_rows.push_back(panelRow(k, order[k]));
        if (split()) {
            const RectI strip{0, f.height() - strip_h, f.width(), strip_h};
            f.fillRect(strip, Rgba{kStrip});
            const int cell = rowWidth();
            const int per_line = std::max(1, (f.width() - pad) / cell);
            for (std::size_t k = 0; k < panel_rows.size(); ++k) {
                const int col = static_cast<int>(k) % per_line, row = static_cast<int>(k) / per_line;
                const int x = pad + col * cell, y = strip.y + pad + row * line;
                if (y + line > f.height()) break;
                f.fillRect({x, y, swatch, 7 * s}, Rgba{carColor(order[k])});
                f.text(x + swatch + pad, y, panel_rows[k], Rgba{255, 255, 255}, s);
            }
            overlays.push_back({Overlay::Kind::Panel, strip});
            return;
        }
        // As many rows as fit the frame's height; the rest counted.
        const int fit = std::max(1, (f.height() - 2 * pad - 2 * pad) / line);
        std::size_t shown = panel_rows.size();
        if (static_cast<int>(shown) > fit) {
            shown = static_cast<std::size_t>(fit - 1);
            panel_rows.resize(shown);
            panel_rows.push_back("+" + std::to_string(order.size() - shown) + " MORE");
        }
        int w = 0;
        for (const std::string& r : panel_rows) w = std::max(w, Canvas::textWidth(r, s));
        const RectI at{f.width() - w - swatch - 4 * pad, pad, w + swatch + 3 * pad,
                       static_cast<int>(panel_rows.size()) * line + 2 * pad - 2 * s};
        f.fillRect(at, kPanel);
        for (std::size_t k = 0; k < panel_rows.size(); ++k) {
            const int y = at.y + pad + static_cast<int>(k) * line;
            if (k < shown) f.fillRect({at.x + pad, y, swatch, 7 * s}, Rgba{carColor(order[k])});
            f.text(at.x + 2 * pad + swatch, y, panel_rows[k], Rgba{255, 255, 255}, s);
        }
        overlays.push_back({Overlay::Kind::Panel, at});
    }

    // The results: each car's place, number, time and gap to the winner
    // (or the laps it did), on a card in the middle of the frame.
    void drawResults() {
        result_rows.clear();
        if (order.empty()) return;
        Canvas& f = frame();
        const int s = scale();
        const int line = 10 * s, pad = 6 * s, swatch = 6 * s;
        const bool finished_any = !finished_at.empty() && finished_at[order.front()] > 0;
        const double winner = finished_any ? static_cast<double>(finished_at[order.front()]) * dt : 0.0;
        for (std::size_t k = 0; k < order.size(); ++k) {
            const std::size_t car = order[k];
            char buf[80];
            const std::string name = carName(car);
            if (!finished_at.empty() && finished_at[car] > 0) {
                const double t = static_cast<double>(finished_at[car]) * dt;
                if (k == 0) std::snprintf(buf, sizeof buf, "%2zu  %-6s  %7.2f S   -", k + 1, name.c_str(), t);
                else std::snprintf(buf, sizeof buf, "%2zu  %-6s  %7.2f S  +%.2f S", k + 1, name.c_str(), t, t - winner);
            } else {
                std::snprintf(buf, sizeof buf, "%2zu  %-6s  %d LAP%s   DNF", k + 1, name.c_str(), laps[car],
                              laps[car] == 1 ? "" : "S");
            }
            result_rows.emplace_back(buf);
        }
        const std::string title = "RESULTS";
        const int big = 2 * s;
        // As many rows as the frame holds.
        const int fit = std::max(1, (f.height() - 4 * pad - Canvas::textHeight(big)) / line - 1);
        if (static_cast<int>(result_rows.size()) > fit) result_rows.resize(static_cast<std::size_t>(fit));
        int w = Canvas::textWidth(title, big);
        for (const std::string& r : result_rows) w = std::max(w, Canvas::textWidth(r, s) + swatch + pad);
        const int h = Canvas::textHeight(big) + pad + static_cast<int>(result_rows.size()) * line;
        // Clear of the HUDs and the panel; else clear of the HUDs, over the
        // panel (the card says what it says, and more); else in the middle.
        std::optional<RectI> place = resultsCardBox(w + 2 * pad, h + 2 * pad, pad, false);
        if (!place) place = resultsCardBox(w + 2 * pad, h + 2 * pad, pad, true);
        const RectI card = place.value_or(
            RectI{(f.width() - w) / 2 - pad, (f.height() - h) / 2 - pad, w + 2 * pad, h + 2 * pad});
        f.fillRect(card, Rgba{0, 0, 0, 225});
        f.text(card.x + pad, card.y + pad, title, Rgba{255, 255, 255}, big);
        for (std::size_t k = 0; k < result_rows.size(); ++k) {
            const int y = card.y + pad + Canvas::textHeight(big) + pad + static_cast<int>(k) * line;
            f.fillRect({card.x + pad, y, swatch, 7 * s}, Rgba{carColor(order[k])});
            f.text(card.x + pad + swatch + pad, y, result_rows[k], Rgba{255, 255, 255}, s);
        }
        // What the card covers is no longer shown: the panel it took the place
        // of, or (no place clear of the HUDs) everything.
        overlays.erase(std::remove_if(overlays.begin(), overlays.end(),
                                      [&](const Overlay& o) {
                                          return o.kind == Overlay::Kind::Panel && boxesMeet(o.box, card);
                                      }),
                       overlays.end());
        if (!place) overlays.clear();
        overlays.push_back({Overlay::Kind::Results, card});
    }

    static bool boxesMeet(const RectI& a, const RectI& b) {
        return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
    }

    // The results card's place, w x h px: the place nearest the middle of the
    // frame that is clear of every HUD and (unless `huds_only`) the panel,
    // `gap` px from them (a split's four HUDs sit across the middle: the card
    // goes under the lower quarters' HUDs); none if there is none.
    std::optional<RectI> resultsCardBox(int w, int h, int gap, bool huds_only) {
        const Canvas& f = frame();
        const int cx = (f.width() - w) / 2, cy = (f.height() - h) / 2;
        std::vector<int> xs{cx}, ys{cy};
        const auto in_the_way = [&](const Overlay& o) { return !huds_only || o.kind == Overlay::Kind::Hud; };
        for (const Overlay& o : overlays) {
            if (!in_the_way(o)) continue;
            xs.push_back(o.box.x + o.box.w + gap);
            xs.push_back(o.box.x - gap - w);
            ys.push_back(o.box.y + o.box.h + gap);
            ys.push_back(o.box.y - gap - h);
        }
        std::optional<RectI> best;
        const auto off = [&](const RectI& c) { return std::abs(c.x - cx) + std::abs(c.y - cy); };
        for (const int x : xs)
            for (const int y : ys) {
                const RectI c{x, y, w, h};
                if (x < 0 || y < 0 || x + w > f.width() || y + h > f.height()) continue;
                if (std::any_of(overlays.begin(), overlays.end(),
                                [&](const Overlay& o) { return in_the_way(o) && boxesMeet(o.box, c); }))
                    continue;
                if (!best || off(c) < off(*best)) best = c;
            }
        return best;
    }
};

CameraFrames::CameraFrames(std::shared_ptr<const LevelDef> level, CameraFramesOptions options) {
    if (!level) throw std::invalid_argument("CameraFrames: no level");
    impl_ = std::make_unique<Impl>(std::move(level), std::move(options));
    Impl& m = *impl_;
    const int w = m.options.width, h = m.options.height;
    SceneOptions so;
    so.follow_view_height_m = m.options.follow_view_height_m;
    so.look = m.options.look;
    if (m.split()) {
        m.split_frame.emplace(w, h);
        // Half the height of world in half the height of frame: the cars at
        // the scale a full frame shows them.
        so.follow_view_height_m = 0.5 * m.options.follow_view_height_m;
        // The panel's strip under the quarters: lines of cells for the race's
        // cars (at most two lines: a race of more shows the first that fit),
        // so no quarter's HUD is under it.
        if (m.panel()) {
            const int s = m.scale(), per_line = std::max(1, (w - 4 * s) / m.rowWidth());
            const int cars = static_cast<int>(m.options.cars > 0 ? m.options.cars : 8);
            const int lines = std::min(2, (cars + per_line - 1) / per_line);
            m.strip_h = std::min(h / 4, lines * 9 * s + 8 * s - 2 * s);
        }
        const int ph = h - m.strip_h;
        // Quarters of whole pixels; an odd side gives the right or lower ones the extra pixel.
        const int lw = w / 2, th = ph / 2;
        m.quarters = {RectI{0, 0, lw, th}, RectI{lw, 0, w - lw, th}, RectI{0, th, lw, ph - th},
                      RectI{lw, th, w - lw, ph - th}};
        for (const RectI& q : m.quarters) {
            so.width = std::max(1, q.w);
            so.height = std::max(1, q.h);
            m.renderers.push_back(std::make_unique<SceneRenderer>(m.level, so));
        }
    } else {
        m.quarters = {RectI{0, 0, w, h}, RectI{}, RectI{}, RectI{}};
        so.width = w;
        so.height = h;
        if (m.options.camera == CameraMode::Overview) {
            so.racing_line = m.options.racing_line;
            // The whole level, beside the panel rather than under it, and
            // no HUD over its corner (the panel says where each car is).
            so.hud = false;
            if (m.panel()) so.overview_area = {0, 0, std::max(1, w - m.rowWidth() - 4 * m.scale()), h};
        }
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
    m.overlays.clear();
    if (!m.split()) {
        std::size_t focus = m.options.car;
        CameraMode mode = cam;
        if (cam == CameraMode::Leader) {
            focus = m.followed.value_or(0);
            mode = CameraMode::Follow;
        }
        SceneRenderer& r = *m.renderers.front();
        r.draw(scene, mode, focus);
        if (const RectI hud = r.hudBox(); hud.w > 0) m.overlays.push_back({Overlay::Kind::Hud, hud});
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
        if (RectI hud = r.hudBox(); hud.w > 0) {
            hud.x += at.x;
            hud.y += at.y;
            m.overlays.push_back({Overlay::Kind::Hud, hud});
        }
    }
    // The dividers, 2 px (at least one a side at small sizes).
    const int t = std::max(1, frame.height() / 360);
    frame.fillRect({m.quarters[1].x - t, 0, 2 * t, frame.height() - m.strip_h}, kDivider);
    frame.fillRect({0, m.quarters[2].y - t, frame.width(), 2 * t}, kDivider);
    m.drawPanel(scene.cars.size());
}

void CameraFrames::drawResults() { impl_->drawResults(); }
const std::vector<CameraFrames::Overlay>& CameraFrames::overlays() const { return impl_->overlays; }
const std::vector<std::string>& CameraFrames::panelRows() const { return impl_->panel_rows; }
const std::vector<std::string>& CameraFrames::resultRows() const { return impl_->result_rows; }

const Canvas& CameraFrames::frame() const { return impl_->frame(); }
const std::vector<std::size_t>& CameraFrames::order() const { return impl_->order; }
const race::Standings& CameraFrames::standings() const { return impl_->standings; }
std::size_t CameraFrames::followedLeader() const { return impl_->followed.value_or(0); }
RectI CameraFrames::quarter(int q) const { return impl_->quarters.at(static_cast<std::size_t>(q)); }
const View& CameraFrames::view(int quarter) const {
    const auto& rs = impl_->renderers;
    return rs.at(std::min(static_cast<std::size_t>(std::max(quarter, 0)), rs.size() - 1))->view();
}

}  // namespace traction::render

#include "traction/render/play_overlay.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// How long a race message stays up, s.
constexpr double kMessageSeconds = 3.0;
constexpr Rgba kPanel{0, 0, 0, 160};
constexpr Rgb kNextCheckpoint{255, 215, 0};
constexpr Rgba kWhite{255, 255, 255};

const char* selectorLabel(Selector s) {
    switch (s) {
        case Selector::Drive: return "D";
        case Selector::Reverse: return "R";
        case Selector::ToDrive: return "R>D BRAKING";
        case Selector::ToReverse: return "D>R BRAKING";
        case Selector::Manual: return "MANUAL";
    }
    return "?";
}

// A filled arrowhead at `tip` pointing along unit `d`, `size` px long.
void arrowHead(Canvas& c, PointF tip, PointF d, float size, Rgba color) {
    const PointF l{-d.y, d.x};
    const PointF pts[3] = {tip, {tip.x - d.x * size + l.x * size * 0.55f, tip.y - d.y * size + l.y * size * 0.55f},
                           {tip.x - d.x * size - l.x * size * 0.55f, tip.y - d.y * size - l.y * size * 0.55f}};
    c.fillConvex(pts, 3, color);
}

}  // namespace

std::string raceClock(double s) {
    if (!(s > 0.0)) return "-";
    char buf[32];
    if (s >= 60.0) std::snprintf(buf, sizeof buf, "%d:%05.2f", static_cast<int>(s / 60.0), std::fmod(s, 60.0));
    else std::snprintf(buf, sizeof buf, "%.2f", s);
    return buf;
}

Rgb medalColor(Medal medal) {
    switch (medal) {
        case Medal::Gold: return {250, 196, 30};
        case Medal::Silver: return {196, 202, 214};
        case Medal::Bronze: return {214, 132, 58};
        case Medal::None: break;
    }
    return {255, 255, 255};
}

std::vector<TargetLine> targetLines(const LevelTargetTimes& t, double best_lap_s) {
    const Medal won = medalFor(t, best_lap_s);
    std::string medal = medalName(won);
    for (char& ch : medal) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return {{"GOLD " + raceClock(t.gold_s), Medal::Gold},
            {"SILVER " + raceClock(t.silver_s), Medal::Silver},
            {"BRONZE " + raceClock(t.bronze_s), Medal::Bronze},
            {won == Medal::None ? std::string("MEDAL -") : "MEDAL " + medal, won}};
}

struct PlayOverlay::Impl {
    std::shared_ptr<const LevelDef> level;
    int width, height, scale;
    RectI mini;                 // on the frame
    Canvas mini_picture;        // the level, drawn once
    View mini_view;             // world to mini_picture
    Impl(std::shared_ptr<const LevelDef> l, int w, int h)
        : level(std::move(l)),
          width(w),
          height(h),
          scale(std::max(1, h / 360)),
          mini{0, 0, std::max(1, w / 6), std::max(1, h / 5)},
          mini_picture(std::max(1, w / 6), std::max(1, h / 5)) {
        mini.x = width - mini.w - 6 * scale;
        mini.y = height - mini.h - 16 * scale;
        mini_view = fitView(levelBounds(*level), RectI{2, 2, mini.w - 4, mini.h - 4});
        LevelArtOptions art;
        art.checkpoints = false;
        drawLevel(mini_picture, *level, mini_view, art);
    }
};

PlayOverlay::PlayOverlay(std::shared_ptr<const LevelDef> level, int width, int height)
    : impl_(std::make_unique<Impl>(std::move(level), width, height)) {}
PlayOverlay::~PlayOverlay() = default;

RectI PlayOverlay::minimapRect() const { return impl_->mini; }

void PlayOverlay::draw(Canvas& c, const PlaySession& session, const View& view, const PlayOverlayOptions& o) {
    Impl& m = *impl_;
    const int s = m.scale;
    const float fs = static_cast<float>(s);
    const World& world = session.world();
    const LevelDef& level = *m.level;
    const std::vector<RaceStanding>& race = session.standings();
    const RaceStanding& me = race.front();
    const VehicleState& car = world.state(me.vehicle);
    const bool racing = !level.checkpoints.empty();

    // The next checkpoint on the track, and an arrow from the car towards it.
    if (racing && !me.finished) {
        const LevelCheckpoint& cp = level.checkpoints[static_cast<std::size_t>(me.next_checkpoint) % level.checkpoints.size()];
        c.line(view.toScreen(cp.a), view.toScreen(cp.b), std::max(3.0f * fs, view.toPixels(0.8)), Rgba{kNextCheckpoint, 150});
        const PointF at = view.toScreen(car.position);
        const PointF to = view.toScreen((cp.a + cp.b) * 0.5);
        const float dx = to.x - at.x, dy = to.y - at.y, len = std::sqrt(dx * dx + dy * dy);
        const float ring = std::max(view.toPixels(4.0), 28.0f * fs);
        if (len > ring * 1.5f) {
            const PointF d{dx / len, dy / len};
            arrowHead(c, {at.x + d.x * (ring + 10.0f * fs), at.y + d.y * (ring + 10.0f * fs)}, d, 9.0f * fs, Rgba{kNextCheckpoint, 230});
        }
    }

    // The race panel, top right.
    char buf[96];
    std::vector<std::string> lines;
    std::vector<Rgb> colors;  // by line; white where not given
    if (racing) {
        std::snprintf(buf, sizeof buf, "POS %d/%zu", me.position, race.size());
        lines.emplace_back(buf);
        const int laps = session.raceLaps();
        if (laps > 0) std::snprintf(buf, sizeof buf, "LAP %d/%d", std::min(me.laps + 1, laps), laps);
        else std::snprintf(buf, sizeof buf, "LAP %d", me.laps + 1);
        lines.emplace_back(me.finished ? "FINISHED" : buf);
        lines.push_back("TIME " + raceClock(me.finished ? me.finish_time_s : me.lap_time_s));
        lines.push_back("LAST " + raceClock(me.last_lap_s));
        lines.push_back("BEST " + raceClock(me.best_lap_s));
        // The level's medals, each in its colour, and the one the best lap beat.
        if (level.target_times) {
            colors.assign(lines.size(), Rgb{255, 255, 255});
            for (const TargetLine& t : targetLines(*level.target_times, me.best_lap_s)) {
                lines.push_back(t.text);
                colors.push_back(medalColor(t.medal));
            }
        }
    }
    lines.push_back(std::string("GEAR ") + selectorLabel(session.selector()));
    int w = 0;
    for (const std::string& l : lines) w = std::max(w, Canvas::textWidth(l, s));
    const int line = 9 * s, pad = 4 * s;
    const RectI panel{m.width - w - 3 * pad, pad, w + 2 * pad, static_cast<int>(lines.size()) * line + 2 * pad - 2 * s};
    c.fillRect(panel, kPanel);
    for (std::size_t i = 0; i < lines.size(); ++i)
        c.text(panel.x + pad, panel.y + pad + static_cast<int>(i) * line, lines[i],
               i == 0 ? Rgba{carColor(0)} : i < colors.size() ? Rgba{colors[i]} : kWhite, s);

    // The minimap, bottom right: the level, the next checkpoint, every car.
    if (o.minimap) {
        c.fillRect({m.mini.x - 2, m.mini.y - 2, m.mini.w + 4, m.mini.h + 4}, Rgba{0, 0, 0, 200});
        c.blit(m.mini_picture, {0, 0, m.mini.w, m.mini.h}, m.mini);
        View mv = m.mini_view;
        mv.top_left = {mv.top_left.x - m.mini.x / mv.pixels_per_metre, mv.top_left.y + m.mini.y / mv.pixels_per_metre};
        if (racing && !me.finished) {
            const LevelCheckpoint& cp = level.checkpoints[static_cast<std::size_t>(me.next_checkpoint) % level.checkpoints.size()];
            c.line(mv.toScreen(cp.a), mv.toScreen(cp.b), 2.0f * fs, kNextCheckpoint);
        }
        for (std::size_t i = race.size(); i-- > 0;) {  // the player on top
            const PointF p = mv.toScreen(world.state(race[i].vehicle).position);
            c.fillCircle(p, (i == 0 ? 3.5f : 2.5f) * fs, Rgba{0, 0, 0});
            c.fillCircle(p, (i == 0 ? 2.5f : 1.8f) * fs, Rgba{carColor(i)});
        }
    }

    // The countdown, large in the middle: 3, 2, 1 (the start follows at 0).
    if (session.countdown() > 0.0) {
        const std::string n = std::to_string(static_cast<int>(std::ceil(session.countdown())));
        const int huge = 8 * s;
        const int tw = Canvas::textWidth(n, huge), th = Canvas::textHeight(huge);
        const int x = (m.width - tw) / 2, y = (m.height - th) / 2 - m.height / 8;
        c.fillRect({x - 3 * pad, y - 3 * pad, tw + 6 * pad, th + 6 * pad}, kPanel);
        c.text(x, y, n, Rgba{kNextCheckpoint}, huge);
    }

    // The latest message, big, in the middle at the top.
    const auto within = static_cast<std::uint64_t>(kMessageSeconds / world.dt());
    if (const RaceMessage* msg = session.message(within)) {
        const int big = 2 * s;
        const int tw = Canvas::textWidth(msg->text, big);
        const int x = (m.width - tw) / 2, y = m.height / 6;
        c.fillRect({x - 3 * pad, y - 2 * pad, tw + 6 * pad, Canvas::textHeight(big) + 4 * pad}, kPanel);
        c.text(x, y, msg->text, kWhite, big);
    }

    // The help line, on a dark band: readable on snow and on asphalt.
    if (!o.help.empty()) {
        // As large as fits the width.
        int hs = s;
        while (hs > 1 && Canvas::textWidth(o.help, hs) + 12 * hs > m.width) --hs;
        const int tw = Canvas::textWidth(o.help, hs);
        c.fillRect({0, m.height - 13 * hs, tw + 12 * hs, 13 * hs}, kPanel);
        c.text(6 * hs, m.height - 10 * hs, o.help, kWhite, hs);
    }
    if (o.fps) {
        std::snprintf(buf, sizeof buf, "%.0f FPS", o.fps_value);
        const int tw = Canvas::textWidth(buf, s);
        c.fillRect({(m.width - tw) / 2 - pad, pad, tw + 2 * pad, line + pad}, kPanel);
        c.text((m.width - tw) / 2, pad + pad / 2, buf, kWhite, s);
    }
}

}  // namespace traction::render

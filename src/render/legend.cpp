#include "legend.hpp"

#include <algorithm>
#include <cmath>

#include "traction/render/palette.hpp"

namespace traction::render {

namespace {
int swatchSize(int s) { return 8 * s; }
int pad(int s) { return 8 * s; }
}  // namespace

int legendWidth(const std::vector<LegendEntry>& entries, int scale) {
    const int s = scale;
    int w = 0;
    for (const LegendEntry& e : entries) {
        switch (e.kind) {
            case LegendEntry::Kind::Title: w = std::max(w, Canvas::textWidth(e.text, s)); break;
            case LegendEntry::Kind::Text:
            case LegendEntry::Kind::Ramp: w = std::max(w, Canvas::textWidth(e.text, s)); break;
            case LegendEntry::Kind::Gap: break;
            default: w = std::max(w, swatchSize(s) + 6 * s + Canvas::textWidth(e.text, s)); break;
        }
    }
    return w + 2 * pad(s);
}

void drawLegend(Canvas& canvas, RectI area, const std::vector<LegendEntry>& entries, int scale, const View* scale_of) {
    const int s = scale, p = pad(s), line = 9 * s, sw = swatchSize(s);
    canvas.fillRect(area, Rgba{28, 28, 32});
    const Rgba ink{235, 235, 235};
    int y = area.y + p;
    const int x = area.x + p;
    // The scale bar's room at the bottom: the entries stop above it.
    const int bottom = area.y + area.h - (scale_of ? 20 * s : 0);
    if (scale_of) {
        // As long as a round length allows in the panel, beside its label ("50 M").
        const int room = area.w - 2 * p - Canvas::textWidth("0000 M", s) - 5 * s;
        drawScaleBar(canvas, *scale_of, x + 3 * s, area.y + area.h - 8 * s, 6 * std::max(room, 6), s);
    }
    for (const LegendEntry& e : entries) {
        if (y > bottom - line) break;  // out of room: the rest is left off
        switch (e.kind) {
            case LegendEntry::Kind::Title:
                canvas.text(x, y, e.text, Rgba{255, 255, 255}, s);
                y += line + 4 * s;
                break;
            case LegendEntry::Kind::Text:
                canvas.text(x, y, e.text, ink, s);
                y += line;
                break;
            case LegendEntry::Kind::Gap: y += line / 2; break;
            case LegendEntry::Kind::Ramp: {
                const int bw = area.w - 2 * p;
                for (int i = 0; i < bw; ++i)
                    canvas.fillRect({x + i, y, 1, sw}, speedColor(static_cast<double>(i) / std::max(bw - 1, 1)));
                y += sw + 2 * s;
                canvas.text(x, y, e.text, ink, s);
                y += line + 2 * s;
                break;
            }
            default: {
                const int cy = y + (Canvas::textHeight(s) - sw) / 2;
                if (e.kind == LegendEntry::Kind::Swatch) {
                    canvas.fillRect({x - 1, cy - 1, sw + 2, sw + 2}, Rgba{90, 90, 90});
                    canvas.fillRect({x, cy, sw, sw}, e.color);
                } else if (e.kind == LegendEntry::Kind::Ring) {
                    const float h = 0.5f * static_cast<float>(sw);
                    canvas.ring({static_cast<float>(x) + h, static_cast<float>(cy) + h}, 0.8f * h,
                                static_cast<float>(s), e.color);
                } else {
                    canvas.fillRect({x, cy + sw / 2 - s, sw, 2 * s + 1}, e.color);
                }
                canvas.text(x + sw + 6 * s, y, e.text, ink, s);
                y += std::max(line, sw + 2 * s);
                break;
            }
        }
    }
}

void drawScaleBar(Canvas& canvas, const View& view, int x, int y, int max_px, int scale) {
    const double metres = max_px / 6.0 / view.pixels_per_metre;
    const double mag = std::pow(10.0, std::floor(std::log10(std::max(metres, 1e-3))));
    const double f = metres / mag;
    const double len = (f < 2.0 ? 1.0 : f < 5.0 ? 2.0 : 5.0) * mag;
    const int px = std::max(1, static_cast<int>(std::lround(len * view.pixels_per_metre)));
    const int s = scale;
    const std::string label = std::to_string(static_cast<long>(std::lround(len))) + " M";
    canvas.fillRect({x - 3 * s, y - 12 * s, px + 6 * s + Canvas::textWidth(label, s) + 6 * s, 17 * s}, Rgba{0, 0, 0, 150});
    canvas.fillRect({x, y, px, 2 * s}, Rgba{255, 255, 255});
    canvas.fillRect({x, y - 4 * s, s, 6 * s}, Rgba{255, 255, 255});
    canvas.fillRect({x + px - s, y - 4 * s, s, 6 * s}, Rgba{255, 255, 255});
    canvas.text(x + px + 5 * s, y - 6 * s, label, Rgba{255, 255, 255}, s);
}

}  // namespace traction::render

#include "plot_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "traction/render/palette.hpp"

namespace traction::render {

namespace {

// Multiples of `step` within [lo, hi] (−0 written as 0).
std::vector<double> ticksWithStep(double lo, double hi, double step) {
    std::vector<double> ticks;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
        ticks.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
    return ticks;
}

}  // namespace

double niceStep(double lo, double hi, int target) {
    const double span = std::max(hi - lo, 1e-9);
    const double raw = span / std::max(target, 1);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return nice * mag;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
    const double step = niceStep(lo, hi, target);
    return ticksWithStep(lo, hi, step);
}

std::string tickLabel(double value, double step) {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 6), value);
    return buf;
}

double PlotFrame::xStep() const { return x_.step > 0.0 ? x_.step : niceStep(x_.lo, x_.hi, x_target_); }
double PlotFrame::yStep() const { return y_.step > 0.0 ? y_.step : niceStep(y_.lo, y_.hi, 5); }
std::vector<double> PlotFrame::xTicks() const { return ticksWithStep(x_.lo, x_.hi, xStep()); }
std::vector<double> PlotFrame::yTicks() const { return ticksWithStep(y_.lo, y_.hi, yStep()); }

PlotFrame::PlotFrame(RectI area, PlotAxis x, PlotAxis y, int scale, std::string title,
                     bool x_numbers, int min_left)
    : area_(area), x_(std::move(x)), y_(std::move(y)), scale_(std::max(scale, 1)),
      title_(std::move(title)), x_numbers_(x_numbers) {
    if (!(x_.hi > x_.lo)) x_.hi = x_.lo + 1.0;
    if (!(y_.hi > y_.lo)) y_.hi = y_.lo + 1.0;
    const int s = scale_, line = 9 * s;
    // Room for the widest tick number at the left, the title and the y label
    // above, the numbers and the x label below.
    int widest = 0;
    for (double v : yTicks()) widest = std::max(widest, Canvas::textWidth(tickLabel(v, yStep()), s));
    const int left = std::max(widest + 8 * s, min_left);
    const int top = (title_.empty() ? 0 : line + 4 * s) + line + 2 * s;
    const int bottom = (x_numbers_ ? line + 3 * s : 2 * s) + (x_.label.empty() ? 0 : line + 2 * s);
    const int right = 10 * s;
    inner_ = {area.x + left, area.y + top, std::max(area.w - left - right, 10), std::max(area.h - top - bottom, 10)};
    // Numbers along x about seven characters apart at least.
    x_target_ = std::clamp(inner_.w / (7 * 6 * s), 2, 8);
}

PointF PlotFrame::toPixel(double x, double y) const {
    const double fx = (x - x_.lo) / (x_.hi - x_.lo), fy = (y - y_.lo) / (y_.hi - y_.lo);
    return {static_cast<float>(inner_.x + fx * inner_.w), static_cast<float>(inner_.y + inner_.h - fy * inner_.h)};
}

void PlotFrame::drawBack(Canvas& canvas) const {
    const int s = scale_, line = 9 * s;
    const Rgba grid{225, 225, 225}, ink{kAxisColor};
    const double xstep = xStep(), ystep = yStep();
    for (double v : xTicks()) {
        const PointF p = toPixel(v, y_.lo);
        canvas.fillRect({static_cast<int>(p.x), inner_.y, 1, inner_.h}, grid);
        if (x_numbers_) {
            const std::string t = tickLabel(v, xstep);
            canvas.text(static_cast<int>(p.x) - Canvas::textWidth(t, s) / 2, inner_.y + inner_.h + 4 * s, t, ink, s);
        }
    }
    for (double v : yTicks()) {
        const PointF p = toPixel(x_.lo, v);
        canvas.fillRect({inner_.x, static_cast<int>(p.y), inner_.w, 1}, grid);
        const std::string t = tickLabel(v, ystep);
        canvas.text(inner_.x - 5 * s - Canvas::textWidth(t, s), static_cast<int>(p.y) - Canvas::textHeight(s) / 2, t, ink, s);
    }
    int y = area_.y + s;
    if (!title_.empty()) {
        canvas.text(area_.x + (area_.w - Canvas::textWidth(title_, s)) / 2, y, title_, ink, s);
        y += line + 4 * s;
    }
    // The y axis's label sits above it (the font does not turn).
    canvas.text(std::max(area_.x + s, inner_.x - 4 * s), y, y_.label, ink, s);
    if (!x_.label.empty())
        canvas.text(inner_.x + (inner_.w - Canvas::textWidth(x_.label, s)) / 2,
                    inner_.y + inner_.h + (x_numbers_ ? line + 5 * s : 3 * s), x_.label, ink, s);
}

void PlotFrame::drawAxes(Canvas& canvas) const {
    const int s = scale_, t = std::max(1, s);  // axis thickness, px
    const Rgba ink{kAxisColor};
    canvas.fillRect({inner_.x - t, inner_.y, t, inner_.h + t}, ink);        // y axis
    canvas.fillRect({inner_.x - t, inner_.y + inner_.h, inner_.w + t, t}, ink);  // x axis
    for (double v : xTicks()) {
        const PointF p = toPixel(v, y_.lo);
        canvas.fillRect({static_cast<int>(p.x), inner_.y + inner_.h, t, 3 * s}, ink);
    }
    for (double v : yTicks()) {
        const PointF p = toPixel(x_.lo, v);
        canvas.fillRect({inner_.x - t - 3 * s, static_cast<int>(p.y), 3 * s, t}, ink);
    }
}

}  // namespace traction::render

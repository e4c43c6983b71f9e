#pragma once
// A plot's frame (private to src/render/): data ranges mapped onto a pixel
// rectangle, with axes, grid, ticks at round numbers, their numbers, axis
// labels and a title. The plots (plots.cpp) draw their data inside it.
#include <string>
#include <vector>

#include "traction/render/canvas.hpp"

namespace traction::render {

struct PlotAxis {
    double lo = 0.0, hi = 1.0;  ///< data range shown
    std::string label;          ///< with its unit, e.g. "SPEED (KM/H)"
    double step = 0.0;          ///< between ticks; 0 picks a round one
};

/// Round tick values (steps of 1, 2 or 5 × 10ⁿ) covering [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target);
/// The step niceTicks uses.
double niceStep(double lo, double hi, int target);
/// A tick's number with as many decimals as the step needs.
std::string tickLabel(double value, double step);

class PlotFrame {
public:
    /// `area` is the whole panel, margins for numbers and labels included.
    /// `min_left`: at least this left margin, px (stacked panels share one, so
    /// their time axes line up).
    PlotFrame(RectI area, PlotAxis x, PlotAxis y, int scale, std::string title = "",
              bool x_numbers = true, int min_left = 0);

    /// The left margin this panel needs for its numbers, px.
    int leftMargin() const { return inner_.x - area_.x; }

    /// The rectangle the data is drawn in.
    RectI inner() const { return inner_; }
    PointF toPixel(double x, double y) const;
    const PlotAxis& x() const { return x_; }
    const PlotAxis& y() const { return y_; }

    /// Grid and labels; call before the data.
    void drawBack(Canvas& canvas) const;
    /// Axis lines and ticks; call after the data, so nothing covers them.
    void drawAxes(Canvas& canvas) const;

private:
    std::vector<double> xTicks() const;
    std::vector<double> yTicks() const;
    double xStep() const;
    double yStep() const;

    RectI area_, inner_;
    PlotAxis x_, y_;
    int scale_;
    std::string title_;
    bool x_numbers_;
    int x_target_ = 8;  // ticks wanted along x, fewer on a narrow plot
};

}  // namespace traction::render

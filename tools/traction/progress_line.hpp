#pragma once
// A progress line for work that takes a while (a video, many replays, the
// validation scenarios): on a terminal, once the work has run 2 s, one line
// on standard error rewritten in place ("\r") at most five times a second,
// "render: 42 %, 12 s left", and cleared when the work ends. Nothing when
// standard error is not a terminal (a log, a pipe, ctest), so output that
// is read by programs stays as it was. TRACTION_PROGRESS=0 turns it off, 1
// on even without a terminal.
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace traction::cli {

class ProgressLine {
public:
    using Clock = std::function<double()>;  ///< seconds, monotonic

    /// `what` starts the line ("render FILE.mp4"). On standard error when
    /// it is a terminal (or TRACTION_PROGRESS says so).
    explicit ProgressLine(std::string what);
    /// For tests: the stream, whether it shows at all, and the clock.
    ProgressLine(std::string what, std::FILE* out, bool enabled, Clock clock);
    /// Clears the line, if one was shown.
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    /// The share done, 0..1: "what: 42 %, 12 s left".
    void fraction(double done);
    /// Free text: "what: 37 rows".
    void text(const std::string& status);
    /// Clears the line now (before the command prints its results).
    void done();

    /// How long work runs before a line shows, s.
    static constexpr double kDelayS = 2.0;
    /// The least time between two updates, s.
    static constexpr double kEveryS = 0.2;

private:
    void show(const std::string& status);
    std::string what_;
    std::FILE* out_;
    bool enabled_;
    Clock clock_;
    double start_ = 0.0, last_ = -1.0;
    std::size_t shown_ = 0;  // characters on the line now
};

}  // namespace traction::cli

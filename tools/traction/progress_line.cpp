#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace traction::cli {

namespace {

bool wanted() {
    if (const char* env = std::getenv("TRACTION_PROGRESS"); env && *env) return env[0] != '0';
    return ::isatty(STDERR_FILENO) == 1;
}

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ProgressLine::ProgressLine(std::string what) : ProgressLine(std::move(what), stderr, wanted(), steadySeconds) {}

ProgressLine::ProgressLine(std::string what, std::FILE* out, bool enabled, Clock clock)
    : what_(std::move(what)), out_(out), enabled_(enabled), clock_(std::move(clock)) {
    if (enabled_) start_ = clock_();
}

ProgressLine::~ProgressLine() { done(); }

void ProgressLine::fraction(double done) {
    if (!enabled_) return;
    done = std::clamp(done, 0.0, 1.0);
    const double elapsed = clock_() - start_;
    char buf[64];
    if (done > 0.01) {
        const double left = elapsed * (1.0 - done) / done;
        std::snprintf(buf, sizeof buf, "%.0f %%, %.0f s left", 100.0 * done, std::ceil(left));
    } else {
        std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * done);
    }
    show(buf);
}

void ProgressLine::text(const std::string& status) {
    if (enabled_) show(status);
}

void ProgressLine::show(const std::string& status) {
    const double now = clock_();
    if (now - start_ < kDelayS || (last_ >= 0.0 && now - last_ < kEveryS)) return;
    last_ = now;
    const std::string line = what_ + ": " + status;
    // Spaces over what the last line had beyond this one.
    std::fprintf(out_, "\r%s%*s", line.c_str(), static_cast<int>(shown_ > line.size() ? shown_ - line.size() : 0), "");
    std::fflush(out_);
    shown_ = line.size();
}

void ProgressLine::done() {
    if (shown_ == 0) return;
    std::fprintf(out_, "\r%*s\r", static_cast<int>(shown_), "");
    std::fflush(out_);
    shown_ = 0;
}

}  // namespace traction::cli

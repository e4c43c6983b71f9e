#include "video_options.hpp"

#include <cstdio>

#include "traction/render/canvas.hpp"
#include "traction/render/video_encoder.hpp"

namespace traction::cli {

bool parseFrameOption(const std::string& a, ArgCursor& arg, render::RenderJobOptions& opt) {
    if (a == "--size") parseSize(a, arg.value(), render::kMaxCanvasSide, opt.width, opt.height);
    // Cars count from 1, as the results table and the HUD number them.
    else if (a == "--car") opt.car = static_cast<std::size_t>(parseInteger(a, arg.value(), 1, 1000000) - 1);
    else if (a == "--view-height") opt.follow_view_height_m = parseNumber(a, arg.value(), 1.0, 100000.0);
    else if (a == "--jobs") opt.jobs = static_cast<unsigned>(parseInteger(a, arg.value(), 1, 64));
    else if (a == "--video") opt.video = arg.value();
    else if (a == "--fps") opt.fps = static_cast<int>(parseInteger(a, arg.value(), 1, render::kMaxVideoFps));
    else if (a == "--quality") opt.video_crf = static_cast<int>(parseInteger(a, arg.value(), 0, 51));
    else if (a == "--preset") {
        opt.video_preset = arg.value();
        if (!render::isVideoPreset(opt.video_preset))
            throw UsageError("--preset must be an x264 preset (ultrafast, superfast, veryfast, faster, fast, "
                             "medium, slow, slower, veryslow), got \"" + opt.video_preset + "\"");
    } else if (a == "--from") {
        opt.video_from_s = parseNumber(a, arg.value(), 0.0, 1e7);
    } else if (a == "--to") {
        opt.video_to_s = parseNumber(a, arg.value(), 0.0, 1e7);
    } else if (a == "--look") {
        const std::string v = arg.value();
        if (!render::parseLook(v, opt.look)) throw UsageError("--look must be flat or game, got \"" + v + "\"");
    } else if (a == "--camera") {
        const std::string v = arg.value();
        if (!render::parseCameraMode(v, opt.camera))
            throw UsageError("--camera must be follow, look-ahead, chase, leader, overview or split, got \"" + v + "\"");
    } else {
        return false;
    }
    return true;
}

void printVideoWritten(const render::RenderJobResult& r, const render::RenderJobOptions& opt, double tick_hz) {
    if (r.video.empty()) return;
    const render::VideoRate rate = render::videoRate(tick_hz, opt.fps);
    std::printf("wrote %s: %llu frames of %dx%d at %g frames/s, %.2f s\n", r.video.c_str(),
                static_cast<unsigned long long>(r.video_frames), opt.width, opt.height,
                static_cast<double>(rate.num) / rate.den, static_cast<double>(r.video_frames) * rate.den / rate.num);
}

}  // namespace traction::cli

// `traction render REPLAY.json|LEVEL.json --out DIR [--size WxH] [--every N]
// [--camera follow|look-ahead|overview] [--car N] [--no-frames] [--plot-size WxH]
// [--view-height M] [--video FILE.mp4 [--fps N] [--quality CRF] [--preset P]]`:
// pictures of a run (frames, the overview, telemetry plots) or of a level
// with its legend, as PNG files, and a run as an H.264 video (SDL2
// offscreen, no display needed). The work is traction::render::renderReplay/renderLevel.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_args.hpp"
#include "progress_line.hpp"
#include "commands.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/render_job.hpp"
#include "traction/replay.hpp"
#include "video_options.hpp"

namespace fs = std::filesystem;

namespace traction::cli {

namespace {

}  // namespace

const char* const kRenderUsage =
    "usage: traction render REPLAY|LEVEL --out DIR [options]\n"
    "       traction render REPLAY --video FILE.mp4 [--out DIR] [options]\n"
    "  (each a file or a bundled name: traction list)\n"
    "  a replay: frame_NNNNNN.png (NNNNNN = tick), overview.png, plot_speed.png,\n"
    "            plot_friction_circle.png, plot_tyre_curve.png, plot_dynamics.png, plot_gg.png;\n"
    "            with --video, the run as an H.264 MP4 video (the frames as drawn, HUD and all)\n"
    "  a level:  level.png (the map with a legend of its surfaces)\n"
    "options:\n"
    "  --size WxH             frames, overview and level picture (default 1280x720; 1..8192 a side)\n"
    "  --every N              a frame every N ticks (default 30)\n"
    "  --camera follow|look-ahead|chase|leader|overview|split  frames and video follow a car\n"
    "                         (look-ahead: more road ahead; chase: turned with the car), the\n"
    "                         race's leader, show the whole level with every car and the\n"
    "                         racing line, or four cars 2x2 (default follow)\n"
    "  --look flat|game       frames and video: flat colours (default), or the game look\n"
    "                         (textured ground, soft shadows, shaded cars, tyre marks that fade)\n"
    "  --car N                the car to follow and plot, numbered from 1 as in the results\n"
    "                         (the split: cars N..N+3; default 1)\n"
    "  --no-frames            only the overview and the plots\n"
    "  --no-pictures          only the frames (and the video): no overview or plots\n"
    "  --plot-size WxH        plots (default 960x600)\n"
    "  --view-height M        follow camera: metres of world top to bottom (default 90)\n"
    "  --png-compression N    frames' PNG deflate level, 0 (stored, fastest) .. 9 (smallest);\n"
    "                         default 1 (fast); pictures and plots use 6\n"
    "  --jobs N               threads encoding frames while the next is drawn (default: one a core)\n"
    "  --video FILE.mp4       write the run as a video (yuv420p H.264 in MP4; --size sides even);\n"
    "                         the old file is kept until the new one is whole\n"
    "  --from S, --to S       the video shows the run from S s to S s (default: all of it);\n"
    "                         a FILE.webp is an animated WebP that loops (a page's <img>)\n"
    "  --fps N                video frames a second, 1..240 (default: the replay's tick rate);\n"
    "                         frames between ticks show the cars' poses interpolated\n"
    "  --quality CRF          video quality, x264's CRF: 0 (lossless) .. 51 (smallest); default 20\n"
    "  --preset P             x264 preset, ultrafast .. veryslow (default veryfast: fast, a little larger)\n";

namespace {

// A name that is no file here: a bundled level's, or else (a bundled
// replay's, or nearer a replay's than a level's, for the error's "did you
// mean") a replay's.
bool namesLevel(const std::string& input) {
    const std::string level = bundledNameFor(input, ""), replay = bundledNameFor(input, "replays");
    if (!isPathReference(input) || !level.empty() || !replay.empty()) {
        const std::vector<std::string> levels = bundledNames(""), replays = bundledNames("replays");
        const std::string name = level.empty() ? replay : level;
        if (std::find(levels.begin(), levels.end(), name) != levels.end()) return true;
        if (std::find(replays.begin(), replays.end(), name) != replays.end()) return false;
        return !nearestName(name, levels).empty() || nearestName(name, replays).empty();
    }
    return true;  // a path that is no file: the level loader says so
}

// Makes the folder and checks a file can be written into it.
bool prepareFolder(const std::string& dir, std::string& error) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
        error = dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : std::string());
        return false;
    }
    const fs::path probe = fs::path(dir) / ".traction_render_probe";
    {
        std::ofstream f(probe, std::ios::binary);
        f << "probe";
        if (!f) {
            error = dir + ": the output folder is not writable";
            return false;
        }
    }
    fs::remove(probe, ec);
    return true;
}

}  // namespace

int renderCommand(const Args& args) {
    std::string input, out;
    render::RenderJobOptions opt;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        auto value = [&] { return arg.value(); };
        if (parseFrameOption(a, arg, opt)) continue;
        if (a == "--out") out = value();
        else if (a == "--plot-size") parseSize(a, value(), render::kMaxCanvasSide, opt.plot_width, opt.plot_height);
        else if (a == "--every") opt.every = static_cast<std::uint64_t>(parseInteger(a, value(), 1, 1000000000));
        else if (a == "--no-frames") opt.frames = false;
        else if (a == "--no-pictures") opt.pictures = false;
        else if (a == "--png-compression") opt.png_compression = static_cast<int>(parseInteger(a, value(), 0, 9));
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (input.empty()) input = a;
        else throw UsageError("render takes one REPLAY.json or LEVEL.json");
    }
    if (input.empty() || (out.empty() && opt.video.empty()))
        throw UsageError("render needs REPLAY.json or LEVEL.json, and --out DIR");

    try {
        // Load first: a bad file is reported before any folder is made. A
        // file is a level or a replay by its format; a name ("city",
        // "city_lap", "city.json") is a bundled level, else a bundled replay.
        const bool is_level = fs::is_regular_file(input) ? fileFormat(input) == "traction-level" : namesLevel(input);
        LevelDef level;
        ReplayDef replay;
        if (is_level) level = loadLevel(input);
        else replay = loadReplay(input);

        if (is_level && !opt.video.empty()) throw UsageError("--video needs a replay: a level alone does not move");
        std::string error;
        if (!out.empty() && !prepareFolder(out, error)) {
            std::fprintf(stderr, "traction render: %s\n", error.c_str());
            return 2;
        }
        ProgressLine progress("render " + (opt.video.empty() ? out : opt.video));
        opt.progress = [&](double done) { progress.fraction(done); };
        const render::RenderJobResult r =
            is_level ? render::renderLevel(level, out, opt) : render::renderReplay(replay, out, opt);
        progress.done();
        if (!r.frames.empty())
            std::printf("%zu frames (every %llu ticks): %s .. %s\n", r.frames.size(),
                        static_cast<unsigned long long>(opt.every), r.frames.front().c_str(),
                        r.frames.back().c_str());
        for (const std::string& p : r.pictures) std::printf("%s\n", p.c_str());
        printVideoWritten(r, opt, replay.tick_hz);
        if (!is_level)
            std::printf("%llu ticks played, state hash %s\n", static_cast<unsigned long long>(r.ticks),
                        hashToHex(r.state_hash).c_str());
    } catch (const LoadError& e) {
        std::fprintf(stderr, "traction render: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traction render: %s\n", e.what());
        return 2;
    }
    return 0;
}

}  // namespace traction::cli

#include "traction/render/render_job.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "traction/render/canvas.hpp"
#include "traction/render/level_picture.hpp"
#include "traction/render/overview.hpp"
#include "traction/render/plots.hpp"
#include "traction/render/run_trace.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/replay_runner.hpp"
#include "traction/world.hpp"

namespace fs = std::filesystem;

namespace traction::render {

namespace {

std::string inDir(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

std::string frameName(std::uint64_t tick) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%06llu.png", static_cast<unsigned long long>(tick));
    return buf;
}

}  // namespace

RenderJobResult renderReplay(const ReplayDef& replay, const std::string& dir, const RenderJobOptions& options) {
    if (options.every < 1) throw std::invalid_argument("a frame every 0 ticks");
    if (replay.cars.empty()) throw std::invalid_argument("the replay has no cars");
    if (options.car >= replay.cars.size())
        throw std::invalid_argument("car " + std::to_string(options.car) + ": the replay has " +
                                    std::to_string(replay.cars.size()) + " cars (0.." +
                                    std::to_string(replay.cars.size() - 1) + ")");
    RenderJobResult result;

    // The run exactly as traction::runReplay plays it.
    ReplayPlayback playback(replay);
    World& world = playback.world();

    SceneOptions so;
    so.width = options.width;
    so.height = options.height;
    so.follow_view_height_m = options.follow_view_height_m;
    // Frames only when asked for: the renderer holds a frame-sized canvas
    // and a cached level raster, released before the overview is drawn.
    auto renderer = options.frames ? std::make_unique<SceneRenderer>(replay.level_def, so) : nullptr;
    RunTrace trace;
    auto frame = [&] {
        // Skid marks need every tick; the snapshot is cheap next to a step.
        if (!renderer) return;
        const SceneSnapshot scene = captureScene(world);
        renderer->addSkidMarks(scene);
        if (scene.tick % options.every != 0) return;
        renderer->draw(scene, options.camera, options.car);
        const std::string path = inDir(dir, frameName(scene.tick));
        renderer->frame().savePng(path);
        result.frames.push_back(path);
    };

    trace.record(world);
    frame();
    while (!playback.done()) {
        playback.step();
        trace.record(world);
        frame();
    }
    renderer.reset();
    result.ticks = replay.ticks;
    result.state_hash = world.stateHash();

    Canvas overview(options.width, options.height);
    drawOverview(overview, *replay.level_def, trace);
    result.pictures.push_back(inDir(dir, "overview.png"));
    overview.savePng(result.pictures.back());

    Canvas plot(options.plot_width, options.plot_height);
    const struct {
        void (*draw)(Canvas&, const RunTrace&, std::size_t);
        const char* name;
    } plots[] = {{plotSpeed, "plot_speed.png"},
                 {plotFrictionCircle, "plot_friction_circle.png"},
                 {plotTyreCurve, "plot_tyre_curve.png"}};
    for (const auto& p : plots) {
        p.draw(plot, trace, options.car);
        result.pictures.push_back(inDir(dir, p.name));
        plot.savePng(result.pictures.back());
    }
    return result;
}

RenderJobResult renderLevel(const LevelDef& level, const std::string& dir, const RenderJobOptions& options) {
    RenderJobResult result;
    Canvas canvas(options.width, options.height);
    drawLevelPicture(canvas, level);
    result.pictures.push_back(inDir(dir, "level.png"));
    canvas.savePng(result.pictures.back());
    return result;
}

}  // namespace traction::render

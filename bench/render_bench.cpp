// Renderer benchmarks (docs/performance.md, "Rendering"): frames drawn per
// second at 1280×720 for each bundled level, follow camera and overview, with
// PNG encoding timed apart; the render job writing PNG files or an H.264
// video (BM_RenderJob, BM_VideoJob); the one-off cost of rasterising a level's cached
// background; and, for comparison, a frame that redraws the whole level
// instead of blitting the cache. One thread: the figures are for one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "traction/autopilot.hpp"
#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/render_job.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/render/triangulate.hpp"
#include "traction/render/view.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;
using namespace traction::render;

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kTicks = 900;  // 15 s of the autopilot's lap: frames to cycle through

struct Drive {
    std::shared_ptr<const LevelDef> level;
    std::vector<SceneSnapshot> scenes;  // one per tick
};

// The autopilot drives the level's line from spawn 0; every tick's scene is kept.
const Drive& drive(const std::string& name) {
    static std::map<std::string, Drive> cache;  // nodes stay put: references last
    if (const auto it = cache.find(name); it != cache.end()) return it->second;
    Drive d;
    d.level = std::make_shared<const LevelDef>(loadLevel(name));
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(d.level);
    const VehicleId id = world.addVehicle(buggy, world.spawnPose(0));
    Autopilot pilot(*d.level, *buggy);
    for (int t = 0; t < kTicks; ++t) {
        world.setInput(id, pilot.drive(world.state(id)));
        world.step();
        d.scenes.push_back(captureScene(world));
    }
    return cache.emplace(name, std::move(d)).first->second;
}

std::unique_ptr<SceneRenderer> renderer(const Drive& d) {
    SceneOptions o;
    o.width = kWidth;
    o.height = kHeight;
    auto r = std::make_unique<SceneRenderer>(d.level, o);
    for (const SceneSnapshot& s : d.scenes) r->addSkidMarks(s);
    return r;
}

// A frame: the cached background's visible part, props, cars, HUD.
void frame(benchmark::State& state, const std::string& level, CameraMode camera) {
    const Drive& d = drive(level);
    auto r = renderer(d);
    r->draw(d.scenes.front(), camera, 0);  // builds the cache, outside the timing
    std::size_t i = 0;
    for (auto _ : state) {
        r->draw(d.scenes[i++ % d.scenes.size()], camera, 0);
        benchmark::DoNotOptimize(r->frame().pixel(0, 0));  // waits for the queued drawing
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The same frame written as a PNG (SDL2_image, libpng's default compression).
void encodePng(benchmark::State& state, const std::string& level, CameraMode camera) {
    const Drive& d = drive(level);
    auto r = renderer(d);
    r->draw(d.scenes[d.scenes.size() / 2], camera, 0);
    const std::string path = (std::filesystem::temp_directory_path() / "traction_render_bench.png").string();
    for (auto _ : state) r->frame().savePng(path);
    std::filesystem::remove(path);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// Building the cached background (the level rasterised once, at the camera's scale).
void rasterise(benchmark::State& state, const std::string& level, CameraMode camera) {
    const Drive& d = drive(level);
    for (auto _ : state) {
        auto r = renderer(d);
        r->draw(d.scenes.front(), camera, 0);
        benchmark::DoNotOptimize(r->frame().pixel(0, 0));
    }
}

// Without the cache: every region, wall and checkpoint drawn for each frame
// (the level alone, no cars: the part the cache saves).
void redrawLevel(benchmark::State& state, const std::string& level, CameraMode camera) {
    const Drive& d = drive(level);
    auto r = renderer(d);
    Canvas canvas(kWidth, kHeight);
    std::size_t i = 0;
    for (auto _ : state) {
        const View view = r->cameraView(d.scenes[i++ % d.scenes.size()], camera, 0);
        drawLevel(canvas, *d.level, view);
        benchmark::DoNotOptimize(canvas.pixel(0, 0));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// `traction render` as a whole: the city lap replay's first 10 s (600
// ticks) played, drawn at 1280×720 and written by renderReplay with options
// `o`; frames written per second of the job (PNG files or video frames).
void renderJob(benchmark::State& state, RenderJobOptions o) {
    ReplayDef replay = loadReplayFile(std::string(TRACTION_SOURCE_LEVELS_DIR) + "/replays/city_lap.json");
    replay.ticks = 600;
    replay.expect.reset();
    const std::string dir = (std::filesystem::temp_directory_path() / "traction_render_bench_job").string();
    std::filesystem::create_directories(dir);
    const bool video = !o.video.empty();
    if (video) o.video = dir + "/" + o.video;
    std::size_t frames = 0, bytes = 0;
    for (auto _ : state) {
        const RenderJobResult r = renderReplay(replay, video ? "" : dir, o);
        frames += video ? r.video_frames : r.frames.size();
        if (video) bytes += std::filesystem::file_size(r.video);
    }
    std::filesystem::remove_all(dir);
    state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
    if (video)  // the clip is 10 s long
        state.counters["kB_per_s_of_video"] =
            static_cast<double>(bytes) / 1000.0 / (10.0 * static_cast<double>(state.iterations()));
}

// A frame every tick as PNG files, `jobs` encoding threads at a deflate level.
void pngJob(benchmark::State& state, unsigned jobs, int compression) {
    RenderJobOptions o;
    o.every = 1;
    o.jobs = jobs;
    o.png_compression = compression;
    renderJob(state, o);
}

// The same 600 ticks as a 60 frames/s H.264 video (no PNG), at an x264 preset.
void videoJob(benchmark::State& state, const std::string& preset, unsigned jobs) {
    RenderJobOptions o;
    o.frames = false;
    o.video = "bench.mp4";
    o.video_preset = preset;
    o.jobs = jobs;
    renderJob(state, o);
}

// One region of n points (a circle 160 px across on a 320×200 canvas, the
// campaign's 99,999-point region at n = 99,999) filled by Canvas::fillPolygon's
// scanline fill; and, up to 25,000 points, by the ear clipping it replaced.
std::vector<PointF> circle(std::int64_t n) {
    std::vector<PointF> pts;
    for (std::int64_t i = 0; i < n; ++i) {
        const double a = 2.0 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(n);
        pts.push_back({static_cast<float>(160 + 80 * std::cos(a)), static_cast<float>(100 + 80 * std::sin(a))});
    }
    return pts;
}

void BM_FillPolygon(benchmark::State& state) {
    const auto pts = circle(state.range(0));
    Canvas canvas(320, 200);
    for (auto _ : state) {
        canvas.fillPolygon(pts, Rgba{200, 100, 50});
        benchmark::DoNotOptimize(canvas.pixel(160, 100));
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_FillPolygon)->RangeMultiplier(4)->Range(1 << 8, 1 << 20)->Arg(99999)->Complexity()->Unit(benchmark::kMillisecond);

void BM_FillPolygonEarClipped(benchmark::State& state) {
    const auto pts = circle(state.range(0));
    std::vector<Vec2> v;
    for (const PointF& p : pts) v.push_back({p.x, p.y});
    Canvas canvas(320, 200);
    for (auto _ : state) {
        std::vector<PointF> tris;
        for (const auto& t : triangulate(v))
            for (std::size_t i : t) tris.push_back(pts[i]);
        canvas.fillTriangles(tris.data(), tris.size(), Rgba{200, 100, 50});
        benchmark::DoNotOptimize(canvas.pixel(160, 100));
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_FillPolygonEarClipped)->RangeMultiplier(4)->Range(1 << 8, 1 << 14)->Arg(25000)->Complexity()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    for (const unsigned jobs : {1u, 2u})
        for (const int compression : {0, 1, 6}) {
            const std::string name = "BM_RenderJob/jobs:" + std::to_string(jobs) + "/png:" + std::to_string(compression);
            benchmark::RegisterBenchmark(name.c_str(), [jobs, compression](benchmark::State& s) { pngJob(s, jobs, compression); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->Iterations(1);
        }
    for (const unsigned jobs : {1u, 2u})
        for (const char* preset : {"ultrafast", "superfast", "veryfast", "faster"}) {
            const std::string name = "BM_VideoJob/jobs:" + std::to_string(jobs) + "/" + preset;
            const std::string p = preset;
            benchmark::RegisterBenchmark(name.c_str(), [p, jobs](benchmark::State& s) { videoJob(s, p, jobs); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->Iterations(1);
        }
    const std::pair<const char*, CameraMode> cameras[] = {{"follow", CameraMode::Follow},
                                                          {"overview", CameraMode::Overview}};
    for (const std::string level : {"city", "offroad", "snow"})
        for (const auto& [cam_name, cam] : cameras) {
            const std::string suffix = "/" + level + "/" + cam_name;
            const CameraMode c = cam;
            benchmark::RegisterBenchmark(("BM_Frame" + suffix).c_str(),
                                         [level, c](benchmark::State& s) { frame(s, level, c); });
            benchmark::RegisterBenchmark(("BM_EncodePng" + suffix).c_str(),
                                         [level, c](benchmark::State& s) { encodePng(s, level, c); });
            benchmark::RegisterBenchmark(("BM_RasteriseBackground" + suffix).c_str(),
                                         [level, c](benchmark::State& s) { rasterise(s, level, c); })
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(("BM_FrameRedrawingLevel" + suffix).c_str(),
                                         [level, c](benchmark::State& s) { redrawLevel(s, level, c); });
        }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

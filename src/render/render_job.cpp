#include "traction/render/render_job.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "png_file.hpp"

#include "traction/render/canvas.hpp"
#include "traction/render/level_picture.hpp"
#include "traction/render/overview.hpp"
#include "traction/render/plots.hpp"
#include "traction/render/run_trace.hpp"
#include "traction/render/camera_frames.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/render/video_encoder.hpp"
#include "traction/racing_line.hpp"
#include "traction/replay_runner.hpp"
#include "traction/speed_plan.hpp"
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

// Hands frames to worker threads while the next one is drawn (encoding, not
// drawing, is what a frame costs): PNG files on as many threads as asked,
// each frame on its own; a video on one thread, so frames reach the encoder
// in order (x264 has threads of its own). At most two frames a thread wait,
// so memory stays bounded; the first error is thrown by write() or finish().
class FrameWriter {
public:
    struct Job {
        std::string path;  // a PNG's; "" for a video's frame
        int width = 0, height = 0;
        std::vector<std::uint8_t> pixels;  // Canvas::copyPixels
    };
    using Encode = std::function<void(const Job&)>;

    /// `in_order`: one worker whatever `threads` says, taking frames as given.
    FrameWriter(unsigned threads, Encode encode, bool in_order = false) : encode_(std::move(encode)) {
        if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
        threads = in_order ? 1u : std::min(threads, 16u);
        capacity_ = 2 * threads;
        if (threads > 1 || in_order)
            for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
    }
    ~FrameWriter() {
        try {
            finish();
        } catch (...) {  // finish() was not called: the error is lost with the job
        }
    }

    void write(const std::string& path, const Canvas& frame) {
        Job job{path, frame.width(), frame.height(), {}};
        if (workers_.empty()) {  // one thread: here, now
            frame.copyPixels(job.pixels);
            encode_(job);
            return;
        }
        std::unique_lock<std::mutex> lock(mutex_);
        room_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
        if (error_) std::rethrow_exception(error_);
        // A buffer an encoded frame gave back: no new 3.7 MB to allocate and clear.
        if (!spare_.empty()) {
            job.pixels = std::move(spare_.back());
            spare_.pop_back();
        }
        lock.unlock();
        frame.copyPixels(job.pixels);
        lock.lock();
        queue_.push_back(std::move(job));
        ready_.notify_one();
    }

    void finish() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            closing_ = true;
        }
        ready_.notify_all();
        for (std::thread& t : workers_) t.join();
        workers_.clear();
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    }

private:
    void work() {
        for (;;) {
            Job job;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                ready_.wait(lock, [&] { return !queue_.empty() || closing_; });
                if (queue_.empty() || error_) return;  // after an error the rest is not wanted
                job = std::move(queue_.front());
                queue_.pop_front();
            }
            room_.notify_one();
            try {
                encode_(job);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!error_) error_ = std::current_exception();
                room_.notify_all();
            }
            std::lock_guard<std::mutex> lock(mutex_);
            spare_.push_back(std::move(job.pixels));
        }
    }

    Encode encode_;
    std::size_t capacity_ = 2;
    std::vector<std::thread> workers_;
    std::deque<Job> queue_;
    std::vector<std::vector<std::uint8_t>> spare_;
    std::mutex mutex_;
    std::condition_variable ready_, room_;
    bool closing_ = false;
    std::exception_ptr error_;
};

FrameWriter::Encode pngEncoder(int compression) {
    if (compression < 0 || compression > 9)
        throw std::invalid_argument("PNG compression must be 0..9, got " + std::to_string(compression));
    return [compression](const FrameWriter::Job& j) {
        writePngFile(j.path, j.width, j.height, j.pixels.data(), static_cast<std::size_t>(j.width) * 4, compression,
                     canvasPngLayout());
    };
}

}  // namespace

namespace {

std::vector<Vec2> racingLineFor(const ReplayDef& replay, const RenderJobOptions& options) {
    if (!options.racing_line.empty()) return options.racing_line;
    if (replay.level_def->checkpoints.size() < 2 || !replay.cars.front().def) return {};
    try {
        return computeCourse(*replay.level_def, *replay.cars.front().def)->line.points;
    } catch (const RacingLineError&) {
        return {};  // a level without a line: the overview without one
    }
}

// A race's laps as its replay's expect block gives them: the most any car is
// to complete (traction race writes each car's laps; the winner's are the
// race's). 0 when the replay says nothing of laps.
int expectedLaps(const ReplayDef& replay) {
    int laps = 0;
    if (replay.expect)
        for (const ReplayCarExpect& c : replay.expect->cars) laps = std::max(laps, c.laps.value_or(0));
    return laps;
}

}  // namespace

VideoRate videoRate(double tick_hz, int fps) {
    if (fps > 0) return {fps, 1};
    // The tick rate itself when it is a whole number a player can show.
    const double whole = std::round(tick_hz);
    if (std::abs(tick_hz - whole) < 1e-9 && whole >= 1.0 && whole <= kMaxVideoFps) return {static_cast<int>(whole), 1};
    return {60, 1};
}

std::uint64_t videoFrameCount(std::uint64_t ticks, double tick_hz, VideoRate rate) {
    // Frames at k / fps for every k with k / fps ≤ ticks / tick_hz (k = 0 is
    // the start, as tick 0 is); the slack absorbs rounding of the division.
    const double last = static_cast<double>(ticks) / tick_hz * rate.num / rate.den;
    return static_cast<std::uint64_t>(std::floor(last + 1e-9)) + 1;
}

RenderJobResult renderReplay(const ReplayDef& replay, const std::string& dir, const RenderJobOptions& options) {
    if (options.every < 1) throw std::invalid_argument("a frame every 0 ticks");
    if (replay.cars.empty()) throw std::invalid_argument("the replay has no cars");
    if (options.car >= replay.cars.size())
        throw std::invalid_argument("car " + std::to_string(options.car + 1) + ": the replay has " +
                                    std::to_string(replay.cars.size()) + " cars (1.." +
                                    std::to_string(replay.cars.size()) + ")");
    if (dir.empty() && options.video.empty()) throw std::invalid_argument("neither a folder nor a video to write");
    RenderJobResult result;
    const bool pngs = options.frames && !dir.empty();

    // The video's encoder first: a file that cannot be written is found
    // before the replay is played.
    const VideoRate rate = videoRate(replay.tick_hz, options.fps);
    std::unique_ptr<VideoEncoder> video;
    std::uint64_t video_frames = 0;
    if (!options.video.empty()) {
        VideoOptions vo;
        vo.width = options.width;
        vo.height = options.height;
        vo.fps_num = rate.num;
        vo.fps_den = rate.den;
        vo.crf = options.video_crf;
        vo.preset = options.video_preset;
        vo.threads = options.jobs;
        if (options.video_from_s < 0.0 || (options.video_to_s >= 0.0 && options.video_to_s <= options.video_from_s))
            throw std::invalid_argument("the video's part of the run: from " + std::to_string(options.video_from_s) +
                                        " s to " + std::to_string(options.video_to_s) + " s");
        video = std::make_unique<VideoEncoder>(options.video, vo);
        video_frames = videoFrameCount(replay.ticks, replay.tick_hz, rate);
    }
    // The clip asked for: frames first_video_frame .. video_frames - 1 of the run's.
    std::uint64_t first_video_frame = 0;
    bool clip_to_end = true;
    if (video) {
        const double fps = static_cast<double>(rate.num) / rate.den;
        first_video_frame = std::min(video_frames, static_cast<std::uint64_t>(std::ceil(options.video_from_s * fps - 1e-9)));
        if (options.video_to_s >= 0.0) {
            const auto last = static_cast<std::uint64_t>(std::floor(options.video_to_s * fps + 1e-9)) + 1;
            clip_to_end = last >= video_frames;
            video_frames = std::min(video_frames, last);
        }
    }

    // The run exactly as traction::runReplay plays it.
    ReplayPlayback playback(replay);
    World& world = playback.world();

    // The overview camera shows the racing line the AI drivers race on
    // (the race's own when given, else the course of car 0's vehicle).
    CameraFramesOptions co;
    co.width = options.width;
    co.height = options.height;
    co.camera = options.camera;
    co.car = options.car;
    co.follow_view_height_m = options.follow_view_height_m;
    co.look = options.look;
    co.race_laps = options.race_laps > 0 ? options.race_laps : expectedLaps(replay);
    co.cars = replay.cars.size();
    if (options.camera == CameraMode::Overview) co.racing_line = racingLineFor(replay, options);
    // Frames only when asked for: the renderer holds a frame-sized canvas
    // and a cached level raster, released before the overview is drawn.
    auto renderer = pngs || video ? std::make_unique<CameraFrames>(replay.level_def, co) : nullptr;
    // No PNG frames (a video alone): no threads waiting for them.
    FrameWriter writer(pngs ? options.jobs : 1, pngEncoder(options.png_compression));
    std::optional<FrameWriter> video_writer;
    if (video)
        video_writer.emplace(
            1, [&](const FrameWriter::Job& j) { video->addFrame(j.pixels.data(), static_cast<std::size_t>(j.width) * 4); },
            true);
    RunTrace trace;
    SceneSnapshot previous;
    std::uint64_t next_video_frame = first_video_frame;
    auto frame = [&] {
        // Skid marks and standings need every tick; the snapshot is cheap next to a step.
        if (!renderer) return;
        SceneSnapshot scene = captureScene(world);
        renderer->addTick(scene, world);
        if (pngs && scene.tick % options.every == 0) {
            renderer->draw(scene);
            const std::string path = inDir(dir, frameName(scene.tick));
            writer.write(path, renderer->frame());
            result.frames.push_back(path);
        }
        // Video frames due by this tick, each drawn where the cars were at its
        // time: between the last tick and this one, interpolated (a frame
        // rate that is not the tick rate samples the motion, not the ticks).
        const double n = static_cast<double>(scene.tick);
        while (video && next_video_frame < video_frames) {
            const double at = static_cast<double>(next_video_frame) * replay.tick_hz * rate.den / rate.num;  // ticks
            if (at > n + 1e-9) break;
            const bool on_tick = at >= n - 1e-9 || scene.tick == 0;
            renderer->draw(on_tick ? scene : interpolateScene(previous, scene, at - (n - 1.0)));
            video_writer->write("", renderer->frame());
            ++next_video_frame;
        }
        previous = std::move(scene);
    };

    trace.record(world);
    frame();
    const double total_ticks = static_cast<double>(std::max<std::uint64_t>(replay.ticks, 1));
    while (!playback.done()) {
        playback.step();
        trace.record(world);
        frame();
        if (options.progress && world.tick() % 30 == 0) options.progress(static_cast<double>(world.tick()) / total_ticks);
    }
    // A race ends on its results, held a while (the last frame with the card over it).
    if (video && clip_to_end && co.race_laps > 0 && !replay.level_def->checkpoints.empty() &&
        options.results_seconds > 0.0) {
        renderer->draw(previous);
        renderer->drawResults();
        const auto held = static_cast<std::uint64_t>(std::lround(options.results_seconds * rate.num / rate.den));
        for (std::uint64_t k = 0; k < held; ++k) video_writer->write("", renderer->frame());
        next_video_frame += held;
    }
    if (options.progress) options.progress(1.0);
    if (video) {
        video_writer->finish();
        video->finish();  // renamed over the target only now
        result.video = options.video;
        result.video_frames = video->frames();
    }
    writer.finish();  // every frame on disk, or the first error thrown
    renderer.reset();
    result.ticks = replay.ticks;
    result.state_hash = world.stateHash();
    if (dir.empty() || !options.pictures) return result;  // a video or frames alone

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
                 {plotTyreCurve, "plot_tyre_curve.png"},
                 {plotDynamics, "plot_dynamics.png"},
                 {plotGG, "plot_gg.png"}};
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

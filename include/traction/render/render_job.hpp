#pragma once
// `traction render` as library calls: a replay played and drawn into a
// folder (frames, the overview, the plots), or a level drawn alone.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "traction/level.hpp"
#include "traction/render/view.hpp"
#include "traction/vec2.hpp"
#include "traction/replay.hpp"

namespace traction::render {

struct RenderJobOptions {
    int width = 1280, height = 720;       ///< frames, overview and level picture, px
    int plot_width = 960, plot_height = 600;  ///< plots, px
    std::uint64_t every = 30;             ///< a frame every this many ticks (≥ 1)
    /// Frames' and video's camera (camera_frames.hpp: follow, look-ahead,
    /// chase, leader, overview with the racing line, a 2×2 split).
    CameraMode camera = CameraMode::Follow;
    /// Frames' and video's look (view.hpp): Flat, or Game (textured ground,
    /// shadows, shaded cars, fading marks). Pictures and plots are flat.
    Look look = Look::Flat;
    std::size_t car = 0;                  ///< followed, and plotted (the split's first)
    /// The overview camera's racing line (m); empty: the course of car 0's
    /// vehicle on the level (computeCourse), when the level gives one.
    std::vector<Vec2> racing_line;
    /// The race's laps, for the positions panel (CameraFramesOptions::race_laps);
    /// 0: the most laps the replay's expect block gives a car (a race's
    /// replay: its winner's), or none.
    int race_laps = 0;
    bool frames = true;                   ///< false: only the overview and plots
    bool pictures = true;                 ///< false: no overview or plots (frames, video only)
    double follow_view_height_m = 90.0;   ///< follow camera, m
    /// Frames' PNG deflate level: 0 stores (largest, fastest), 1 fast (the
    /// default: frames are many), 9 smallest. Pictures and plots use 6.
    int png_compression = 1;
    /// Threads that encode frames while the next is drawn; 0: one per core.
    /// A video is fed from one of them, and its encoder (x264) runs this many.
    unsigned jobs = 0;

    /// A video to write (H.264 in MP4, video_encoder.hpp), "" for none: the
    /// frames drawn as the PNG frames are (camera, HUD), at `fps`.
    std::string video;
    /// Video frames a second, 1..kMaxVideoFps; 0: the replay's tick rate
    /// (when it is a whole number up to kMaxVideoFps, else 60). Frames
    /// between ticks show the cars' poses interpolated.
    int fps = 0;
    int video_crf = 20;                    ///< VideoOptions::crf, 0..51
    std::string video_preset = "veryfast";  ///< VideoOptions::preset
    /// The part of the run the video shows, s of the run: its frames from
    /// `video_from_s` to `video_to_s` (< 0: to the end). A clip (the README's
    /// hero) rather than the whole race; the results card only at the end.
    double video_from_s = 0.0, video_to_s = -1.0;
    /// A race's video (race_laps, or an expect block with laps, and a level
    /// with checkpoints) ends on its results card (CameraFrames::drawResults)
    /// held this long, s; 0: none.
    double results_seconds = 4.0;
    /// Called with the share of the work done, 0..1, as frames are drawn (a
    /// progress line); null: none.
    std::function<void(double)> progress;
};

/// The highest video frame rate asked for, frames a second.
constexpr int kMaxVideoFps = 240;

/// A video's frame rate, num / den frames a second.
struct VideoRate {
    int num = 60, den = 1;
};
/// The rate renderReplay uses for a replay at `tick_hz` and a chosen `fps` (0: none chosen).
VideoRate videoRate(double tick_hz, int fps);
/// How many frames a video of `ticks` ticks at `tick_hz` has at `rate`:
/// one at 0 s, then one each period while the time stays within the replay.
std::uint64_t videoFrameCount(std::uint64_t ticks, double tick_hz, VideoRate rate);

struct RenderJobResult {
    std::vector<std::string> frames;  ///< paths written, in tick order
    std::vector<std::string> pictures;  ///< overview, plots or level.png
    std::string video;                ///< the video written ("" for none)
    std::uint64_t video_frames = 0;   ///< its frames
    std::uint64_t ticks = 0;          ///< ticks played
    std::uint64_t state_hash = 0;     ///< World::stateHash() at the end
};

/// Plays the replay (as traction::runReplay does) and writes into `dir`
/// (which must exist): frame_NNNNNN.png for every `every`-th tick (the number
/// is the tick; tick 0 is the start), overview.png, plot_speed.png,
/// plot_friction_circle.png and plot_tyre_curve.png; and the video
/// `options.video` when one is asked for (`dir` may then be "": the video
/// alone). Throws std::invalid_argument for bad options (a car that is not in
/// the replay, odd video sides) and std::runtime_error when a file cannot be
/// written (a video then leaves the old file as it was).
RenderJobResult renderReplay(const ReplayDef& replay, const std::string& dir,
                             const RenderJobOptions& options = {});

/// Writes `dir`/level.png: the level with its legend (level_picture.hpp).
RenderJobResult renderLevel(const LevelDef& level, const std::string& dir,
                            const RenderJobOptions& options = {});

}  // namespace traction::render

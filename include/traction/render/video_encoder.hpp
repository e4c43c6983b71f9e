#pragma once
// A video file from frames: H.264 (libx264 through libavcodec) in an MP4
// container (libavformat) with its index first (faststart: a page streams
// it), the canvas's pixels converted to yuv420p (libswscale) so every player
// opens it. No FFmpeg type shows here: frames come in as Canvas::copyPixels
// lays them out, and FFmpeg is called from the video plugin
// libtraction_video.so, which the first VideoEncoder opens (dlopen): a
// program maps FFmpeg's libraries only when it writes a video. The plugin is
// looked for in $TRACTION_VIDEO_PLUGIN (a file), then by the dynamic
// linker (the program's RUNPATH, LD_LIBRARY_PATH), then in
// <exe>/../lib/traction/ and the installed lib/traction/.
//
// The file is written through traction::AtomicFile: to a temporary beside
// the target, renamed over it only when the last frame and the container's
// index are on disk. Until finish() succeeds the old file (if any) stays as
// it was, and a failed or abandoned video never shows under the final name.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace traction::render {

/// x264's speed presets, fastest first ("ultrafast" .. "veryslow").
bool isVideoPreset(const std::string& name);

struct VideoOptions {
    int width = 1280, height = 720;  ///< px; both even (yuv420p halves the colour planes)
    /// Frames a second: fps_num / fps_den (e.g. 60/1, or 30000/1001).
    int fps_num = 60, fps_den = 1;
    /// x264's constant rate factor: 0 (lossless) .. 51 (smallest); 23 is
    /// x264's own default, about where artefacts start to show in motion.
    int crf = 20;
    /// x264 preset: how hard it works for each bit (isVideoPreset). The
    /// default trades a little size for speed: 1280×720 at well over 100
    /// frames a second on two cores (docs/performance.md, "Video").
    std::string preset = "veryfast";
    /// Encoder threads; 0: x264 chooses (one a core and then some).
    unsigned threads = 0;
};

/// Whether the video plugin can be opened (it is, once, by this call or
/// the first VideoEncoder); false with `why_not` saying where it was looked for.
bool videoPluginAvailable(std::string* why_not = nullptr);

class VideoEncoder {
public:
    /// Opens the encoder and the temporary file beside `path`. Throws
    /// std::invalid_argument for bad options (odd sides, a preset that is
    /// none, fps ≤ 0) and std::runtime_error naming `path` when the file
    /// cannot be created, the plugin not found or the encoder not opened.
    VideoEncoder(const std::string& path, const VideoOptions& options);
    /// Without a successful finish(): the temporary removed, the old file kept.
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// Encodes the next frame: width × height pixels of 4 bytes (XRGB8888 in
    /// the CPU's byte order, Canvas::copyPixels), rows `stride` bytes apart.
    /// Frame k is shown at k / fps seconds. Throws std::runtime_error naming
    /// the file when encoding or writing fails (a full disk).
    void addFrame(const std::uint8_t* pixels, std::size_t stride);
    /// Flushes the encoder, writes the MP4 index and renames the file over
    /// the target. Throws std::runtime_error naming the file (the old one kept).
    void finish();

    std::uint64_t frames() const;  ///< frames added so far
    const std::string& path() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::render

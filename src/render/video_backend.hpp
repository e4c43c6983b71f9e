#pragma once
// What the render library and its video plugin share: the plugin
// (libtraction_video.so, video_ffmpeg.cpp) holds every call into FFmpeg, so
// that a process maps FFmpeg's libraries (libavcodec's codec tree alone is
// over 150 shared libraries) only when it writes a video. VideoEncoder
// (video_encoder.cpp) opens the plugin with dlopen on its first video and
// hands it the frames; nothing else in the process links FFmpeg.
//
// Both sides are built by this project with the same compiler and C++
// library, so the boundary is C++: one C function to find, the rest a
// virtual interface whose errors are std::runtime_error. kVideoBackendAbi
// changes whenever this header does, and a plugin of another version is
// refused by name rather than called.
#include <cstddef>
#include <cstdint>
#include <string>

#include "traction/render/video_encoder.hpp"

namespace traction::render {

/// The version of this interface; the plugin's traction_video_backend_abi() returns it.
constexpr int kVideoBackendAbi = 1;

/// The encoder's settings, checked by VideoEncoder before the plugin sees
/// them, and where to write.
struct VideoBackendOptions {
    VideoOptions video;
    /// The file written (the atomic writer's temporary), and the name
    /// errors use (the target the user asked for).
    std::string write_path, display_path;
};

/// An open H.264-in-MP4 stream. Each call throws std::runtime_error
/// naming display_path when FFmpeg fails.
class VideoBackend {
public:
    virtual ~VideoBackend() = default;
    /// Frame k (k = frames so far) at k / fps: XRGB8888, rows `stride` bytes apart.
    virtual void addFrame(const std::uint8_t* pixels, std::size_t stride) = 0;
    /// Flushes the encoder and writes the index (first in the file: faststart)
    /// and closes write_path; the caller renames it over the target.
    virtual void finish() = 0;
};

}  // namespace traction::render

extern "C" {
/// The plugin's entry points, looked up by these names with dlsym.
using TractionVideoAbiFn = int (*)();
/// Opens a backend, or throws std::runtime_error (never returns null).
using TractionVideoOpenFn = traction::render::VideoBackend* (*)(const traction::render::VideoBackendOptions&);
}

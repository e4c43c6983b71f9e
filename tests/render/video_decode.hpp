#pragma once
// Reading a video back for the tests (libavformat and libavcodec, as any
// player would): its stream's description and every frame as RGB pixels.
#include <cstdint>
#include <string>
#include <vector>

#include "traction/render/image.hpp"

namespace traction::render::test {

struct DecodedVideo {
    std::string container;      ///< libavformat's name for it ("mov,mp4,m4a,3gp,3g2,mj2")
    std::string codec;          ///< "h264"
    std::string pixel_format;   ///< "yuv420p"
    int width = 0, height = 0;  ///< px
    double fps = 0.0;           ///< the stream's average frame rate
    double duration_s = 0.0;    ///< the stream's duration
    std::int64_t stream_frames = 0;  ///< the frame count the container states
    std::vector<Image> frames;  ///< decoded, converted to RGB (BT.601, as the encoder wrote)
};

/// Decodes `path`; throws std::runtime_error when it cannot.
DecodedVideo decodeVideo(const std::string& path);

/// Peak signal-to-noise ratio of b against a over R, G and B, dB (infinite
/// for equal pictures). Sizes must match.
double psnr(const Image& a, const Image& b);

}  // namespace traction::render::test

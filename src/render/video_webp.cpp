// The video plugin's animated WebP (libwebp's WebPAnimEncoder, libwebpmux):
// a looping clip a page shows in an <img>, as the README's hero is. Chosen
// by the file's name (".webp", video_ffmpeg.cpp's entry point).
#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "video_backend.hpp"

namespace traction::render {

namespace {

class WebpVideo final : public VideoBackend {
public:
    explicit WebpVideo(const VideoBackendOptions& b) : options_(b) {
        const VideoOptions& o = b.video;
        WebPAnimEncoderOptions anim;
        if (!WebPAnimEncoderOptionsInit(&anim)) fail("this libwebp does not match its headers");
        anim.anim_params.loop_count = 0;  // for ever
        anim.allow_mixed = 0;
        encoder_ = WebPAnimEncoderNew(o.width, o.height, &anim);
        if (!encoder_) fail("cannot start the WebP encoder");
        if (!WebPConfigInit(&config_)) fail("this libwebp does not match its headers");
        // x264's CRF as a WebP quality: 20 (the default) is 72, 0 lossless.
        if (o.crf == 0) {
            config_.lossless = 1;
            config_.quality = 70;
        } else {
            config_.quality = static_cast<float>(std::max(5, 100 - static_cast<int>(1.4 * o.crf)));
        }
        config_.method = o.preset == "ultrafast" || o.preset == "superfast" ? 1 : o.preset == "veryfast" ? 3 : 4;
        config_.thread_level = o.threads != 1 ? 1 : 0;
        if (!WebPValidateConfig(&config_)) fail("bad WebP settings");
        if (!WebPPictureInit(&picture_)) fail("this libwebp does not match its headers");
        picture_.use_argb = 1;
        picture_.width = o.width;
        picture_.height = o.height;
        if (!WebPPictureAlloc(&picture_)) fail("out of memory");
    }

    ~WebpVideo() override {
        WebPPictureFree(&picture_);
        if (encoder_) WebPAnimEncoderDelete(encoder_);
    }

    void addFrame(const std::uint8_t* pixels, std::size_t stride) override {
        // XRGB8888 in a little-endian CPU's order is B, G, R, X in memory.
        if (!WebPPictureImportBGRX(&picture_, pixels, static_cast<int>(stride))) fail("cannot take a frame");
        if (!WebPAnimEncoderAdd(encoder_, &picture_, timestamp(frames_), &config_)) fail("the WebP encoder failed");
        ++frames_;
    }

    void finish() override {
        if (!WebPAnimEncoderAdd(encoder_, nullptr, timestamp(frames_), nullptr)) fail("the WebP encoder failed");
        WebPData data;
        WebPDataInit(&data);
        if (!WebPAnimEncoderAssemble(encoder_, &data)) fail("cannot assemble the animation");
        std::FILE* f = std::fopen(options_.write_path.c_str(), "wb");
        const bool ok = f && std::fwrite(data.bytes, 1, data.size, f) == data.size;
        const bool closed = f && std::fclose(f) == 0;
        WebPDataClear(&data);
        if (!ok || !closed) fail("writing failed");
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(options_.display_path + ": cannot write the video: " + what +
                                 " (the old file is unchanged)");
    }

    // Frame k's time, ms: k / fps.
    int timestamp(std::uint64_t k) const {
        const VideoOptions& o = options_.video;
        return static_cast<int>(k * 1000u * static_cast<std::uint64_t>(o.fps_den) / static_cast<std::uint64_t>(o.fps_num));
    }

    VideoBackendOptions options_;
    WebPAnimEncoder* encoder_ = nullptr;
    WebPConfig config_{};
    WebPPicture picture_{};
    std::uint64_t frames_ = 0;
};

}  // namespace

VideoBackend* openWebpVideo(const VideoBackendOptions& options) { return new WebpVideo(options); }

}  // namespace traction::render

// The video plugin (libtraction_video.so): H.264 in MP4 through Debian's
// FFmpeg libraries (libavcodec's libx264, libavformat's MP4 muxer,
// libswscale's colour conversion). Opened by VideoEncoder with dlopen when
// a video is written (video_backend.hpp says why); the only code of the
// project that links FFmpeg.
#include <memory>
#include <stdexcept>

#include "video_backend.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace traction::render {

namespace {

std::string avError(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

class FfmpegVideo final : public VideoBackend {
public:
    explicit FfmpegVideo(const VideoBackendOptions& b) : options_(b) {
        const VideoOptions& o = b.video;
        // x264 reports its statistics at the info level, on stderr: a tool's
        // output is its own. Left alone when the program chose a level itself.
        if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
        // libx264 by name: Debian's libavcodec also has other H.264 encoders
        // (VAAPI, V4L2) that need hardware and take other options.
        const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
        if (!h264) fail("this libavcodec has no libx264 encoder", 0);
        // The container named, not guessed: the temporary's name has no ".mp4".
        int rc = avformat_alloc_output_context2(&format_, nullptr, "mp4", b.write_path.c_str());
        if (rc < 0 || !format_) fail("no MP4 muxer", rc);

        codec_ = avcodec_alloc_context3(h264);
        stream_ = avformat_new_stream(format_, nullptr);
        frame_ = av_frame_alloc();
        packet_ = av_packet_alloc();
        if (!codec_ || !stream_ || !frame_ || !packet_) fail("out of memory", AVERROR(ENOMEM));
        codec_->width = o.width;
        codec_->height = o.height;
        codec_->pix_fmt = AV_PIX_FMT_YUV420P;
        codec_->time_base = AVRational{o.fps_den, o.fps_num};  // a tick of pts is one frame
        codec_->framerate = AVRational{o.fps_num, o.fps_den};
        codec_->thread_count = static_cast<int>(o.threads);
        // What the conversion below produces, said in the stream so players
        // convert back the same way: BT.601 matrix, limited ("TV") range.
        codec_->colorspace = AVCOL_SPC_SMPTE170M;
        codec_->color_range = AVCOL_RANGE_MPEG;
        codec_->color_primaries = AVCOL_PRI_BT709;
        codec_->color_trc = AVCOL_TRC_IEC61966_2_1;  // sRGB, as the canvas is
        if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        AVDictionary* opts = nullptr;
        av_dict_set(&opts, "preset", o.preset.c_str(), 0);
        av_dict_set_int(&opts, "crf", o.crf, 0);
        rc = avcodec_open2(codec_, h264, &opts);
        av_dict_free(&opts);
        if (rc < 0) fail("cannot open the H.264 encoder", rc);
        rc = avcodec_parameters_from_context(stream_->codecpar, codec_);
        if (rc < 0) fail("cannot set up the stream", rc);
        stream_->time_base = codec_->time_base;
        stream_->avg_frame_rate = codec_->framerate;

        frame_->format = codec_->pix_fmt;
        frame_->width = o.width;
        frame_->height = o.height;
        rc = av_frame_get_buffer(frame_, 0);
        if (rc < 0) fail("out of memory", rc);
        // The canvas's XRGB8888 in the CPU's byte order is FFmpeg's 0RGB32.
        sws_ = sws_getContext(o.width, o.height, AV_PIX_FMT_0RGB32, o.width, o.height, AV_PIX_FMT_YUV420P,
                              SWS_BILINEAR, nullptr, nullptr, nullptr);
        if (!sws_) fail("no colour conversion to yuv420p", 0);
        const int* coefficients = sws_getCoefficients(SWS_CS_ITU601);
        sws_setColorspaceDetails(sws_, coefficients, 1, coefficients, 0, 0, 1 << 16, 1 << 16);

        rc = avio_open(&format_->pb, b.write_path.c_str(), AVIO_FLAG_WRITE);
        if (rc < 0) fail("cannot open the file", rc);
        // faststart: the index (moov) goes before the frames (mdat), moved
        // there when the trailer is written, so a page or a player streams
        // the file from its start instead of reading its end first.
        AVDictionary* muxer_opts = nullptr;
        av_dict_set(&muxer_opts, "movflags", "+faststart", 0);
        rc = avformat_write_header(format_, &muxer_opts);
        av_dict_free(&muxer_opts);
        if (rc < 0) fail("cannot write the MP4 header", rc);
    }

    ~FfmpegVideo() override {
        sws_freeContext(sws_);
        av_packet_free(&packet_);
        av_frame_free(&frame_);
        avcodec_free_context(&codec_);
        if (format_) {
            if (format_->pb) avio_closep(&format_->pb);
            avformat_free_context(format_);
        }
    }

    void addFrame(const std::uint8_t* pixels, std::size_t stride) override {
        // The encoder may still hold the last frame's planes (lookahead): a copy then.
        int rc = av_frame_make_writable(frame_);
        if (rc < 0) fail("out of memory", rc);
        const std::uint8_t* const src[1] = {pixels};
        const int src_stride[1] = {static_cast<int>(stride)};
        sws_scale(sws_, src, src_stride, 0, options_.video.height, frame_->data, frame_->linesize);
        frame_->pts = static_cast<std::int64_t>(frames_);
        encode(frame_);
        ++frames_;
    }

    void finish() override {
        encode(nullptr);  // the frames x264 still holds
        int rc = av_write_trailer(format_);  // the MP4 index (moov), moved to the front
        if (rc < 0) fail("cannot write the MP4 index", rc);
        // A full disk may show only when the last buffer is flushed.
        const int io_error = format_->pb->error;
        rc = avio_closep(&format_->pb);
        if (io_error < 0) fail("writing failed", io_error);
        if (rc < 0) fail("closing the file failed", rc);
    }

private:
    [[noreturn]] void fail(const std::string& what, int code) const {
        throw std::runtime_error(options_.display_path + ": cannot write the video: " + what +
                                 (code < 0 ? ": " + avError(code) : std::string()) + " (the old file is unchanged)");
    }

    // Hands the encoder `f` (null: the end) and writes every packet it gives back.
    void encode(const AVFrame* f) {
        int rc = avcodec_send_frame(codec_, f);
        if (rc < 0) fail("the H.264 encoder refused a frame", rc);
        for (;;) {
            rc = avcodec_receive_packet(codec_, packet_);
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
            if (rc < 0) fail("the H.264 encoder failed", rc);
            // Each frame lasts one frame period (the last one too: the file's
            // duration is frames / fps, not a period short).
            if (packet_->duration == 0) packet_->duration = 1;
            av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
            packet_->stream_index = stream_->index;
            rc = av_interleaved_write_frame(format_, packet_);  // takes the packet's data
            if (rc < 0) fail("writing failed", rc);
        }
    }

    VideoBackendOptions options_;
    AVFormatContext* format_ = nullptr;
    AVCodecContext* codec_ = nullptr;
    AVStream* stream_ = nullptr;
    AVFrame* frame_ = nullptr;
    AVPacket* packet_ = nullptr;
    SwsContext* sws_ = nullptr;
    std::uint64_t frames_ = 0;
};

}  // namespace

VideoBackend* openWebpVideo(const VideoBackendOptions& options);  // video_webp.cpp

}  // namespace traction::render

extern "C" {

__attribute__((visibility("default"))) int traction_video_backend_abi() { return traction::render::kVideoBackendAbi; }

__attribute__((visibility("default"))) traction::render::VideoBackend* traction_video_backend_open(
    const traction::render::VideoBackendOptions& options) {
    // By the name: an animated WebP for ".webp", else H.264 in MP4.
    const std::string& p = options.display_path;
    if (p.size() > 5 && p.compare(p.size() - 5, 5, ".webp") == 0) return traction::render::openWebpVideo(options);
    return new traction::render::FfmpegVideo(options);
}

}

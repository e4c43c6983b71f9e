// H.264 in MP4 through Debian's FFmpeg libraries (libavcodec's libx264,
// libavformat's MP4 muxer, libswscale's colour conversion), written through
// the project's atomic writer.
#include "traction/render/video_encoder.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "traction/atomic_file.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace traction::render {

namespace {

constexpr std::array<const char*, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                  "medium",    "slow",      "slower",   "veryslow", "placebo"};

std::string avError(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

}  // namespace

bool isVideoPreset(const std::string& name) {
    return std::find(kPresets.begin(), kPresets.end(), name) != kPresets.end();
}

struct VideoEncoder::Impl {
    std::string path;
    VideoOptions options;
    AtomicFile file;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    std::uint64_t frames = 0;
    bool finished = false;

    ~Impl() {
        sws_freeContext(sws);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb) avio_closep(&format->pb);
            avformat_free_context(format);
        }
        // `file` goes after: not committed, it removes the temporary.
    }

    [[noreturn]] void fail(const std::string& what, int code) const {
        throw std::runtime_error(path + ": cannot write the video: " + what +
                                 (code < 0 ? ": " + avError(code) : std::string()) + " (the old file is unchanged)");
    }

    // Hands the encoder `f` (null: the end) and writes every packet it gives back.
    void encode(const AVFrame* f) {
        int rc = avcodec_send_frame(codec, f);
        if (rc < 0) fail("the H.264 encoder refused a frame", rc);
        for (;;) {
            rc = avcodec_receive_packet(codec, packet);
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
            if (rc < 0) fail("the H.264 encoder failed", rc);
            // Each frame lasts one frame period (the last one too: the file's
            // duration is frames / fps, not a period short).
            if (packet->duration == 0) packet->duration = 1;
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            rc = av_interleaved_write_frame(format, packet);  // takes the packet's data
            if (rc < 0) fail("writing failed", rc);
        }
    }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoOptions& o) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.path = path;
    m.options = o;
    if (o.width < 2 || o.height < 2 || o.width % 2 != 0 || o.height % 2 != 0)
        throw std::invalid_argument(path + ": a video's sides must be even and at least 2 px, got " +
                                    std::to_string(o.width) + "x" + std::to_string(o.height));
    if (o.fps_num <= 0 || o.fps_den <= 0)
        throw std::invalid_argument(path + ": frames a second must be above 0");
    if (o.crf < 0 || o.crf > 51)
        throw std::invalid_argument(path + ": the quality (CRF) must be 0..51, got " + std::to_string(o.crf));
    if (!isVideoPreset(o.preset))
        throw std::invalid_argument(path + ": \"" + o.preset +
                                    "\" is not an x264 preset (ultrafast, superfast, veryfast, faster, fast, "
                                    "medium, slow, slower, veryslow, placebo)");

    // x264 reports its statistics at the info level, on stderr: a tool's
    // output is its own. Left alone when the program chose a level itself.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    // libx264 by name: Debian's libavcodec also has other H.264 encoders
    // (VAAPI, V4L2) that need hardware and take other options.
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (!h264) m.fail("this libavcodec has no libx264 encoder", 0);

    std::string error;
    // No fsync: a video is made again at will, and the rename still keeps a
    // part from ever showing under the final name (AtomicFile::open).
    if (!m.file.open(path, error, false)) throw std::runtime_error(error);
    // The container named, not guessed: the temporary's name has no ".mp4".
    int rc = avformat_alloc_output_context2(&m.format, nullptr, "mp4", m.file.writePath().c_str());
    if (rc < 0 || !m.format) m.fail("no MP4 muxer", rc);

    m.codec = avcodec_alloc_context3(h264);
    m.stream = avformat_new_stream(m.format, nullptr);
    m.frame = av_frame_alloc();
    m.packet = av_packet_alloc();
    if (!m.codec || !m.stream || !m.frame || !m.packet) m.fail("out of memory", AVERROR(ENOMEM));
    m.codec->width = o.width;
    m.codec->height = o.height;
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->time_base = AVRational{o.fps_den, o.fps_num};  // a tick of pts is one frame
    m.codec->framerate = AVRational{o.fps_num, o.fps_den};
    m.codec->thread_count = static_cast<int>(o.threads);
    // What the conversion below produces, said in the stream so players
    // convert back the same way: BT.601 matrix, limited ("TV") range.
    m.codec->colorspace = AVCOL_SPC_SMPTE170M;
    m.codec->color_range = AVCOL_RANGE_MPEG;
    m.codec->color_primaries = AVCOL_PRI_BT709;
    m.codec->color_trc = AVCOL_TRC_IEC61966_2_1;  // sRGB, as the canvas is
    if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "preset", o.preset.c_str(), 0);
    av_dict_set_int(&opts, "crf", o.crf, 0);
    rc = avcodec_open2(m.codec, h264, &opts);
    av_dict_free(&opts);
    if (rc < 0) m.fail("cannot open the H.264 encoder", rc);
    rc = avcodec_parameters_from_context(m.stream->codecpar, m.codec);
    if (rc < 0) m.fail("cannot set up the stream", rc);
    m.stream->time_base = m.codec->time_base;
    m.stream->avg_frame_rate = m.codec->framerate;

    m.frame->format = m.codec->pix_fmt;
    m.frame->width = o.width;
    m.frame->height = o.height;
    rc = av_frame_get_buffer(m.frame, 0);
    if (rc < 0) m.fail("out of memory", rc);
    // The canvas's XRGB8888 in the CPU's byte order is FFmpeg's 0RGB32.
    m.sws = sws_getContext(o.width, o.height, AV_PIX_FMT_0RGB32, o.width, o.height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!m.sws) m.fail("no colour conversion to yuv420p", 0);
    const int* coefficients = sws_getCoefficients(SWS_CS_ITU601);
    sws_setColorspaceDetails(m.sws, coefficients, 1, coefficients, 0, 0, 1 << 16, 1 << 16);

    rc = avio_open(&m.format->pb, m.file.writePath().c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) m.fail("cannot open the file", rc);
    rc = avformat_write_header(m.format, nullptr);
    if (rc < 0) m.fail("cannot write the MP4 header", rc);
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::addFrame(const std::uint8_t* pixels, std::size_t stride) {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error(m.path + ": a frame after finish()");
    // The encoder may still hold the last frame's planes (lookahead): a copy then.
    int rc = av_frame_make_writable(m.frame);
    if (rc < 0) m.fail("out of memory", rc);
    const std::uint8_t* const src[1] = {pixels};
    const int src_stride[1] = {static_cast<int>(stride)};
    sws_scale(m.sws, src, src_stride, 0, m.options.height, m.frame->data, m.frame->linesize);
    m.frame->pts = static_cast<std::int64_t>(m.frames);
    m.encode(m.frame);
    ++m.frames;
}

void VideoEncoder::finish() {
    Impl& m = *impl_;
    if (m.finished) return;
    m.encode(nullptr);  // the frames x264 still holds
    int rc = av_write_trailer(m.format);  // the MP4 index (moov)
    if (rc < 0) m.fail("cannot write the MP4 index", rc);
    // A full disk may show only when the last buffer is flushed.
    const int io_error = m.format->pb->error;
    rc = avio_closep(&m.format->pb);
    if (io_error < 0) m.fail("writing failed", io_error);
    if (rc < 0) m.fail("closing the file failed", rc);
    std::string error;
    if (!m.file.commit(error)) throw std::runtime_error(error);
    m.finished = true;
}

std::uint64_t VideoEncoder::frames() const { return impl_->frames; }
const std::string& VideoEncoder::path() const { return impl_->path; }

}  // namespace traction::render

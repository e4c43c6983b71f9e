#include "video_decode.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace traction::render::test {

namespace {

void check(int rc, const std::string& what) {
    if (rc >= 0) return;
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(rc, buf, sizeof buf);
    throw std::runtime_error(what + ": " + buf);
}

Image toRgb(const AVFrame* f) {
    Image img;
    img.width = f->width;
    img.height = f->height;
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(f->width) * f->height * 3);
    SwsContext* sws = sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width, f->height,
                                     AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!sws) throw std::runtime_error("no conversion to RGB");
    const int* c = sws_getCoefficients(SWS_CS_ITU601);
    sws_setColorspaceDetails(sws, c, 0, c, 1, 0, 1 << 16, 1 << 16);  // limited range in, full out
    std::uint8_t* dst[1] = {rgb.data()};
    const int dst_stride[1] = {f->width * 3};
    sws_scale(sws, f->data, f->linesize, 0, f->height, dst, dst_stride);
    sws_freeContext(sws);
    img.pixels.resize(static_cast<std::size_t>(f->width) * f->height);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = Rgb{rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
    return img;
}

}  // namespace

DecodedVideo decodeVideo(const std::string& path) {
    DecodedVideo v;
    AVFormatContext* fmt = nullptr;
    check(avformat_open_input(&fmt, path.c_str(), nullptr, nullptr), path);
    std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> fmt_guard(fmt, [](AVFormatContext* p) {
        avformat_close_input(&p);
    });
    check(avformat_find_stream_info(fmt, nullptr), path);
    const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    check(index, path + ": no video stream");
    const AVStream* st = fmt->streams[index];
    v.container = fmt->iformat->name;
    v.codec = avcodec_get_name(st->codecpar->codec_id);
    v.pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
    v.width = st->codecpar->width;
    v.height = st->codecpar->height;
    v.fps = av_q2d(st->avg_frame_rate);
    v.duration_s = static_cast<double>(st->duration) * av_q2d(st->time_base);
    v.stream_frames = st->nb_frames;

    const AVCodec* decoder = avcodec_find_decoder(st->codecpar->codec_id);
    if (!decoder) throw std::runtime_error(path + ": no decoder");
    AVCodecContext* ctx = avcodec_alloc_context3(decoder);
    std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> ctx_guard(ctx, [](AVCodecContext* p) {
        avcodec_free_context(&p);
    });
    check(avcodec_parameters_to_context(ctx, st->codecpar), path);
    check(avcodec_open2(ctx, decoder, nullptr), path);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&] {
        while (avcodec_receive_frame(ctx, frame) == 0) {
            v.frames.push_back(toRgb(frame));
            av_frame_unref(frame);
        }
    };
    while (av_read_frame(fmt, pkt) >= 0) {
        if (pkt->stream_index == index) check(avcodec_send_packet(ctx, pkt), path);
        av_packet_unref(pkt);
        drain();
    }
    avcodec_send_packet(ctx, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&pkt);
    return v;
}

double psnr(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr: sizes differ");
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const int d[3] = {a.pixels[i].r - b.pixels[i].r, a.pixels[i].g - b.pixels[i].g, a.pixels[i].b - b.pixels[i].b};
        sum += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    }
    const double mse = sum / (3.0 * static_cast<double>(a.pixels.size()));
    if (mse == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace traction::render::test

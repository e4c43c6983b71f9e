#include "png_file.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "traction/atomic_file.hpp"

namespace traction::render {

namespace {

// The atomic writer's "PATH: cannot write: …" as a PNG's.
std::runtime_error pngError(const std::string& path, const std::string& error) {
    const std::string head = path + ": cannot write: ";
    return std::runtime_error(path + ": cannot write PNG: " +
                              (error.compare(0, head.size(), head) == 0 ? error.substr(head.size()) : error));
}

// libpng reports errors by longjmp: the part that can fail keeps no C++
// objects with destructors between the setjmp and libpng's calls.
struct Writer {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[256] = "";
};

void onError(png_structp png, png_const_charp msg) {
    auto* w = static_cast<Writer*>(png_get_error_ptr(png));
    std::snprintf(w->message, sizeof w->message, "%s", msg);
    std::longjmp(png_jmpbuf(png), 1);
}

void onWarning(png_structp, png_const_charp) {}

// 0 on success, else the failure is in w.message.
int encode(Writer& w, int width, int height, const std::uint8_t* rgb, std::size_t stride, int compression,
           PngPixels layout) {
    w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, onError, onWarning);
    if (!w.png) {
        std::snprintf(w.message, sizeof w.message, "out of memory");
        return 1;
    }
    w.info = png_create_info_struct(w.png);
    if (!w.info) {
        std::snprintf(w.message, sizeof w.message, "out of memory");
        return 1;
    }
    if (setjmp(png_jmpbuf(w.png))) return 1;
    png_init_io(w.png, w.file);
    png_set_compression_level(w.png, compression);
    // At the fastest levels, no row filters: they cost more time than the
    // size they save on flat-coloured pictures.
    png_set_filter(w.png, PNG_FILTER_TYPE_BASE, compression <= kPngFastest ? PNG_FILTER_NONE : PNG_ALL_FILTERS);
    png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(w.png, w.info);
    if (layout == PngPixels::Bgrx) {
        // libpng drops the fourth byte and puts blue and red back in place.
        png_set_bgr(w.png);
        png_set_filler(w.png, 0, PNG_FILLER_AFTER);
    }
    for (int y = 0; y < height; ++y)
        png_write_row(w.png, rgb + static_cast<std::size_t>(y) * stride);
    png_write_end(w.png, nullptr);
    return 0;
}

}  // namespace

void writePngFile(const std::string& path, int width, int height, const std::uint8_t* rgb, std::size_t stride,
                  int compression, PngPixels layout) {
    if (compression < 0 || compression > 9)
        throw std::invalid_argument("PNG compression must be 0..9, got " + std::to_string(compression));
    if (width <= 0 || height <= 0) throw std::runtime_error(path + ": cannot write PNG: the image has no pixels");
    // Through the atomic writer (issue 24): a picture is whole or the old
    // one is kept, never a truncated file under the final name. Not flushed
    // to disk first: a picture is made again at will, and a render writes
    // thousands (the fsync took 2.5 ms each, tripling a render's time).
    AtomicFile out;
    std::string error;
    if (!out.open(path, error, false)) throw pngError(path, error);
    Writer w;
    w.file = std::fopen(out.writePath().c_str(), "wb");
    if (!w.file) throw std::runtime_error(path + ": cannot write PNG: " + std::strerror(errno));
    const int failed = encode(w, width, height, rgb, stride, compression, layout);
    png_destroy_write_struct(w.png ? &w.png : nullptr, w.info ? &w.info : nullptr);
    const bool closed = std::fclose(w.file) == 0;
    const std::string why = failed ? w.message : closed ? "" : std::strerror(errno);
    if (!out.commit(error, !failed && closed, why)) throw pngError(path, error);
}

}  // namespace traction::render

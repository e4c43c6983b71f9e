// H.264 in MP4: the options checked and the file written through the
// project's atomic writer here; the encoding itself in the video plugin
// (libtraction_video.so, video_ffmpeg.cpp), opened with dlopen on the first
// video a process writes, so that no other process maps FFmpeg
// (video_backend.hpp; docs/performance.md, "Start-up").
#include "traction/render/video_encoder.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "traction/atomic_file.hpp"
#include "video_backend.hpp"

namespace traction::render {

namespace {

constexpr std::array<const char*, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                  "medium",    "slow",      "slower",   "veryslow", "placebo"};

constexpr const char* kPluginName = "libtraction_video.so";

struct Plugin {
    TractionVideoOpenFn open = nullptr;
    std::string error;  // why there is none: every place looked in
};

// Opens `file` (a path, or a bare name for the dynamic linker's own search)
// and checks its entry points; "" on success, else why not.
std::string tryPlugin(const std::string& file, Plugin& plugin) {
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        return why ? why : file + ": cannot open";
    }
    const auto abi = reinterpret_cast<TractionVideoAbiFn>(dlsym(handle, "traction_video_backend_abi"));
    const auto open = reinterpret_cast<TractionVideoOpenFn>(dlsym(handle, "traction_video_backend_open"));
    if (!abi || !open) {
        dlclose(handle);
        return file + ": not traction's video plugin (no traction_video_backend_open)";
    }
    if (abi() != kVideoBackendAbi) {
        const int theirs = abi();
        dlclose(handle);
        return file + ": a video plugin of interface " + std::to_string(theirs) + ", this library needs " +
               std::to_string(kVideoBackendAbi) + " (from another build of traction)";
    }
    plugin.open = open;  // kept open for the process's life: FFmpeg's own state lives in it
    return "";
}

// Where the plugin is looked for, first match wins:
//   1. $TRACTION_VIDEO_PLUGIN, when set (a file: that one only);
//   2. the bare name, through the dynamic linker: the program's RUNPATH
//      (the build tree's targets and the installed tool carry the plugin's
//      folder) and LD_LIBRARY_PATH;
//   3. <exe>/../LIBDIR/traction/, beside a program installed with it;
//   4. the folder it is installed to by this build's prefix.
const Plugin& videoPlugin() {
    static Plugin plugin;
    static std::once_flag once;
    std::call_once(once, [] {
        if (const char* env = std::getenv("TRACTION_VIDEO_PLUGIN"); env && *env) {
            const std::string why = tryPlugin(env, plugin);
            if (!why.empty()) plugin.error = "the video plugin TRACTION_VIDEO_PLUGIN names cannot be used: " + why;
            return;
        }
        std::vector<std::string> places = {kPluginName};
        std::error_code ec;
        const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
        if (!ec)
            places.push_back((exe.parent_path().parent_path() / TRACTION_VIDEO_PLUGIN_RELDIR / kPluginName).string());
        places.push_back(std::string(TRACTION_VIDEO_PLUGIN_INSTALLED_DIR) + "/" + kPluginName);
        std::string tried;
        for (const std::string& p : places) {
            const std::string why = tryPlugin(p, plugin);
            if (why.empty()) return;
            tried += (tried.empty() ? "" : "; ") + why;
        }
        plugin.error = "the video plugin " + std::string(kPluginName) + " was not found (" + tried +
                       "; set TRACTION_VIDEO_PLUGIN to its path)";
    });
    return plugin;
}

}  // namespace

bool isVideoPreset(const std::string& name) {
    return std::find(kPresets.begin(), kPresets.end(), name) != kPresets.end();
}

bool videoPluginAvailable(std::string* why_not) {
    const Plugin& p = videoPlugin();
    if (!p.open && why_not) *why_not = p.error;
    return p.open != nullptr;
}

struct VideoEncoder::Impl {
    std::string path;
    VideoOptions options;
    AtomicFile file;
    // Before `file`: closed (its stream freed) before an abandoned temporary is removed.
    std::unique_ptr<VideoBackend> backend;
    std::uint64_t frames = 0;
    bool finished = false;

    ~Impl() { backend.reset(); }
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
    const Plugin& plugin = videoPlugin();
    if (!plugin.open) throw std::runtime_error(path + ": cannot write the video: " + plugin.error);

    std::string error;
    // No fsync: a video is made again at will, and the rename still keeps a
    // part from ever showing under the final name (AtomicFile::open).
    if (!m.file.open(path, error, false)) throw std::runtime_error(error);
    m.backend.reset(plugin.open(VideoBackendOptions{o, m.file.writePath(), path}));
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::addFrame(const std::uint8_t* pixels, std::size_t stride) {
    Impl& m = *impl_;
    if (m.finished) throw std::logic_error(m.path + ": a frame after finish()");
    m.backend->addFrame(pixels, stride);
    ++m.frames;
}

void VideoEncoder::finish() {
    Impl& m = *impl_;
    if (m.finished) return;
    m.backend->finish();
    std::string error;
    if (!m.file.commit(error)) throw std::runtime_error(error);
    m.finished = true;
}

std::uint64_t VideoEncoder::frames() const { return impl_->frames; }
const std::string& VideoEncoder::path() const { return impl_->path; }

}  // namespace traction::render

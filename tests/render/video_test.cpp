// Video out (traction/render/video_encoder.hpp, renderReplay's video): what
// is written decodes through libavformat to the frames, duration and size
// asked for; a frame matches the renderer's PNG of the same tick; frames
// between ticks are interpolated; a failed write keeps the old file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render_test_util.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/palette.hpp"
#include "traction/render/render_job.hpp"
#include "traction/render/camera_frames.hpp"
#include "traction/render/video_encoder.hpp"
#include "traction/replay_runner.hpp"
#include "video_decode.hpp"

namespace fs = std::filesystem;

namespace traction::render {
namespace {

// The ice-brake replay's first `ticks` ticks (2 s at 60 Hz by default): a short clip.
ReplayDef shortRun(std::uint64_t ticks = 120) {
    ReplayDef r = test::iceBrake();
    r.ticks = ticks;
    r.expect.reset();
    return r;
}

std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// A video of width × height into dir/run.mp4, the rest as renderReplay's defaults.
RenderJobOptions clip(const std::string& dir, int width, int height) {
    RenderJobOptions o;
    o.width = width;
    o.height = height;
    o.video = dir + "/run.mp4";
    return o;
}

std::size_t entries(const std::string& dir) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(Video, DecodesToTheFramesDurationAndSizeAskedFor) {
    const std::string dir = test::scratchDir("video_decodes");
    const RenderJobOptions o = clip(dir, 160, 90);
    const ReplayDef run = shortRun();
    const RenderJobResult r = renderReplay(run, "", o);
    EXPECT_EQ(r.video, o.video);
    EXPECT_EQ(r.video_frames, 121u) << "a frame a tick at the tick rate, tick 0 too";
    EXPECT_TRUE(r.frames.empty()) << "no PNG without a folder";
    EXPECT_EQ(entries(dir), 1u) << "the video alone, no temporary left";

    const test::DecodedVideo v = test::decodeVideo(o.video);
    EXPECT_NE(v.container.find("mp4"), std::string::npos) << v.container;
    EXPECT_EQ(v.codec, "h264");
    EXPECT_EQ(v.pixel_format, "yuv420p");
    EXPECT_EQ(v.width, 160);
    EXPECT_EQ(v.height, 90);
    EXPECT_DOUBLE_EQ(v.fps, 60.0);
    EXPECT_EQ(v.stream_frames, 121);
    EXPECT_EQ(v.frames.size(), 121u);
    EXPECT_NEAR(v.duration_s, 121.0 / 60.0, 1e-6);
}

TEST(Video, AChosenFrameRateSamplesTheRun) {
    const std::string dir = test::scratchDir("video_fps");
    RenderJobOptions o = clip(dir, 96, 64);
    o.fps = 25;
    const RenderJobResult r = renderReplay(shortRun(), "", o);
    // 2 s at 25 frames/s: frames at 0, 0.04, .., 2.00 s.
    EXPECT_EQ(r.video_frames, 51u);
    EXPECT_EQ(videoFrameCount(120, 60.0, VideoRate{25, 1}), 51u);
    const test::DecodedVideo v = test::decodeVideo(o.video);
    EXPECT_EQ(v.frames.size(), 51u);
    EXPECT_DOUBLE_EQ(v.fps, 25.0);
    EXPECT_NEAR(v.duration_s, 51.0 / 25.0, 1e-6);
}

TEST(Video, AFrameMatchesTheRenderersPngOfTheSameTick) {
    // At the default 1280×720 and quality: the HUD's small coloured text
    // loses most to yuv420p's halved colour planes, which a smaller frame
    // packs tighter (320×180 gives ≈ 32 dB even lossless).
    const std::string dir = test::scratchDir("video_psnr");
    RenderJobOptions o = clip(dir, 1280, 720);
    o.every = 30;
    const RenderJobResult r = renderReplay(shortRun(60), dir, o);
    ASSERT_EQ(r.frames.size(), 3u);  // ticks 0, 30, 60
    const test::DecodedVideo v = test::decodeVideo(o.video);
    ASSERT_EQ(v.frames.size(), 61u);
    for (const std::uint64_t tick : {0u, 30u}) {
        SCOPED_TRACE(tick);
        const Image png = loadPng(r.frames[tick / 30]);
        const double db = test::psnr(png, v.frames[tick]);
        EXPECT_GT(db, 35.0);
        // And not merely any frame of the run: its neighbours a second off match worse.
        EXPECT_GT(db, test::psnr(png, v.frames[tick + 30]) + 3.0);
    }
}

TEST(Video, FramesBetweenTicksShowTheCarsInterpolated) {
    // 60 Hz ticks at 120 frames/s: frame 2n − 1 is halfway between ticks
    // n − 1 and n. It matches the renderer's drawing of the scene
    // interpolated there better than the drawing of either tick (a dropped
    // or a repeated tick would match one of those).
    const std::string dir = test::scratchDir("video_interpolated");
    RenderJobOptions o = clip(dir, 320, 180);
    o.fps = 120;
    o.follow_view_height_m = 20.0;  // close: the ground moves some pixels a tick
    const ReplayDef run = shortRun(60);
    const RenderJobResult r = renderReplay(run, "", o);
    ASSERT_EQ(r.video_frames, 121u);
    const test::DecodedVideo v = test::decodeVideo(o.video);
    ASSERT_EQ(v.frames.size(), 121u);

    ReplayPlayback playback(run);
    CameraFramesOptions co;
    co.width = o.width;
    co.height = o.height;
    co.follow_view_height_m = o.follow_view_height_m;
    CameraFrames reference(run.level_def, co);
    SceneSnapshot previous = captureScene(playback.world());
    reference.addTick(previous, playback.world());
    auto drawn = [&](const SceneSnapshot& s) {
        reference.draw(s);
        return reference.frame().image();
    };
    int checked = 0;
    for (std::uint64_t n = 1; n <= 60; ++n) {
        playback.step();
        const SceneSnapshot now = captureScene(playback.world());
        reference.addTick(now, playback.world());
        if (n >= 40 && n % 10 == 0) {  // by then the car is quick: ≈ 0.25 m a tick
            SCOPED_TRACE(n);
            ASSERT_LT(test::psnr(drawn(previous), drawn(now)), 35.0) << "the ticks look alike: the test shows nothing";
            const Image& halfway = v.frames[2 * n - 1];
            const double between = test::psnr(drawn(interpolateScene(previous, now, 0.5)), halfway);
            EXPECT_GT(between, test::psnr(drawn(previous), halfway) + 1.0);
            EXPECT_GT(between, test::psnr(drawn(now), halfway) + 1.0);
            ++checked;
        }
        previous = now;
    }
    EXPECT_EQ(checked, 3);
}

// The file's top-level boxes (ISO BMFF: a 32-bit big-endian size, then a
// four-letter type), in order.
std::vector<std::string> topLevelBoxes(const std::string& path) {
    const std::string data = slurp(path);
    std::vector<std::string> boxes;
    std::size_t at = 0;
    while (at + 8 <= data.size()) {
        std::uint64_t size = 0;
        for (int i = 0; i < 4; ++i) size = size << 8 | static_cast<unsigned char>(data[at + static_cast<std::size_t>(i)]);
        boxes.push_back(data.substr(at + 4, 4));
        if (size == 1 && at + 16 <= data.size()) {  // a 64-bit size follows the type
            size = 0;
            for (int i = 8; i < 16; ++i) size = size << 8 | static_cast<unsigned char>(data[at + static_cast<std::size_t>(i)]);
        }
        if (size < 8) break;
        at += size;
    }
    return boxes;
}

TEST(Video, TheIndexComesFirstSoAPageCanStreamIt) {
    // faststart: moov (the index) before mdat (the frames); a page's <video>
    // then plays from the first bytes instead of fetching the file's end.
    const std::string dir = test::scratchDir("video_faststart");
    const RenderJobOptions o = clip(dir, 96, 64);
    renderReplay(shortRun(30), "", o);
    const std::vector<std::string> boxes = topLevelBoxes(o.video);
    const auto moov = std::find(boxes.begin(), boxes.end(), "moov"), mdat = std::find(boxes.begin(), boxes.end(), "mdat");
    ASSERT_NE(moov, boxes.end()) << ::testing::PrintToString(boxes);
    ASSERT_NE(mdat, boxes.end()) << ::testing::PrintToString(boxes);
    EXPECT_EQ(boxes.front(), "ftyp");
    EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin()) << ::testing::PrintToString(boxes);
}

// Whether a shared object whose path ends in `name` is mapped into this process.
bool mapped(const std::string& name) {
    std::ifstream maps("/proc/self/maps");
    for (std::string line; std::getline(maps, line);)
        if (line.size() >= name.size() && line.compare(line.size() - name.size(), name.size(), name) == 0) return true;
    return false;
}

TEST(Video, ThePluginIsLoadedOnlyWhenAVideoIsWritten) {
    // Each test is a process of its own under ctest: nothing has written a video yet.
    if (mapped("/libtraction_video.so")) GTEST_SKIP() << "another test in this process wrote a video first";
    const std::string dir = test::scratchDir("video_plugin_lazily");
    RenderJobOptions o = clip(dir, 96, 64);
    o.video.clear();
    renderReplay(shortRun(30), dir, o);  // frames, overview and plots: no video
    EXPECT_FALSE(mapped("/libtraction_video.so")) << "pictures alone load the video plugin";
    o.video = dir + "/run.mp4";
    renderReplay(shortRun(30), "", o);
    EXPECT_TRUE(mapped("/libtraction_video.so"));
    EXPECT_TRUE(videoPluginAvailable());
}

TEST(Video, AClipOfTheRunAsALoopingWebp) {
    // --from 0.5 --to 1.5 at 10 frames/s: frames at 0.5, 0.6, .., 1.5 s of
    // the run, 11 of them, as an animated WebP (RIFF, WEBP, an ANIM chunk,
    // an ANMF chunk a frame) that loops for ever.
    const std::string dir = test::scratchDir("video_webp");
    RenderJobOptions o = clip(dir, 96, 64);
    o.video = dir + "/clip.webp";
    o.fps = 10;
    o.video_from_s = 0.5;
    o.video_to_s = 1.5;
    const RenderJobResult r = renderReplay(shortRun(), "", o);
    EXPECT_EQ(r.video_frames, 11u);
    const std::string data = slurp(o.video);
    ASSERT_GT(data.size(), 40u);
    EXPECT_EQ(data.substr(0, 4), "RIFF");
    EXPECT_EQ(data.substr(8, 4), "WEBP");
    const std::size_t anim = data.find("ANIM");
    ASSERT_NE(anim, std::string::npos);
    EXPECT_EQ(static_cast<unsigned char>(data[anim + 12]) | static_cast<unsigned char>(data[anim + 13]) << 8, 0)
        << "loop count 0: for ever";
    std::size_t frames = 0;
    for (std::size_t at = data.find("ANMF"); at != std::string::npos; at = data.find("ANMF", at + 4)) ++frames;
    EXPECT_EQ(frames, 11u);
    // A clip of the same run as MP4 decodes to the same count.
    o.video = dir + "/clip.mp4";
    renderReplay(shortRun(), "", o);
    EXPECT_EQ(test::decodeVideo(o.video).frames.size(), 11u);
}

TEST(Video, BadOptionsAreRefusedBeforeAnythingIsWritten) {
    const std::string dir = test::scratchDir("video_bad");
    VideoOptions o;
    o.width = 161;
    o.height = 90;
    EXPECT_THROW(VideoEncoder(dir + "/odd.mp4", o), std::invalid_argument);
    o.width = 160;
    o.preset = "warp";
    EXPECT_THROW(VideoEncoder(dir + "/preset.mp4", o), std::invalid_argument);
    o.preset = "ultrafast";
    o.crf = 52;
    EXPECT_THROW(VideoEncoder(dir + "/crf.mp4", o), std::invalid_argument);
    EXPECT_EQ(entries(dir), 0u);
    // A folder below a regular file cannot be made, not even by root.
    std::ofstream(dir + "/file") << "x";
    o.crf = 20;
    try {
        VideoEncoder(dir + "/file/run.mp4", o);
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(dir + "/file/run.mp4: cannot write"), std::string::npos) << e.what();
    }
}

TEST(Video, AnAbandonedVideoKeepsTheOldFile) {
    const std::string dir = test::scratchDir("video_abandoned");
    const std::string path = dir + "/run.mp4";
    std::ofstream(path) << "the old video, whole";
    {
        VideoOptions o;
        o.width = 64;
        o.height = 32;
        VideoEncoder enc(path, o);
        Canvas c(64, 32, Rgb{200, 30, 30});
        std::vector<std::uint8_t> px;
        c.copyPixels(px);
        for (int i = 0; i < 30; ++i) enc.addFrame(px.data(), 64 * 4);
        EXPECT_TRUE(slurp(path) == "the old video, whole") << "nothing under the final name before finish()";
    }  // no finish(): an error elsewhere, say
    EXPECT_TRUE(slurp(path) == "the old video, whole");
    EXPECT_EQ(entries(dir), 1u) << "the temporary was removed";
}

TEST(Video, AFullDiskKeepsTheOldFileAndSaysSo) {
    // A full disk, injected: a child process whose file-size limit is 8 KB
    // (write then fails with EFBIG, as with ENOSPC) renders over a video.
    const std::string dir = test::scratchDir("video_full");
    const std::string path = dir + "/run.mp4";
    std::ofstream(path) << "the old video, whole";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{8 * 1024, 8 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        RenderJobOptions o = clip(dir, 320, 180);
        o.video_crf = 0;  // lossless: large, past the limit within the clip
        try {
            renderReplay(shortRun(), "", o);
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            const bool named = what.find(path + ": cannot write the video") == 0 &&
                               what.find("(the old file is unchanged)") != std::string::npos;
            std::_Exit(named ? 0 : 2);
        }
        std::_Exit(1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error; 2: an error that does not name the file";
    EXPECT_TRUE(slurp(path) == "the old video, whole");  // not printed: it might be a video
    EXPECT_EQ(entries(dir), 1u) << "the temporary was removed";
}

}  // namespace
}  // namespace traction::render

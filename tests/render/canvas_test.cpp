// The canvas: shapes fill with exactly their colour, text stays in the box
// it measures, blits copy and scale, PNG files read back pixel for pixel.
#include <gtest/gtest.h>

#include "render_test_util.hpp"
#include "traction/render/canvas.hpp"

namespace traction::render {
namespace {

const Rgb kBack{10, 20, 30};
const Rgb kInk{200, 100, 50};

TEST(Canvas, RejectsSizesOutsideOneTo8192) {
    EXPECT_THROW(Canvas(0, 10), std::invalid_argument);
    EXPECT_THROW(Canvas(10, 0), std::invalid_argument);
    EXPECT_THROW(Canvas(kMaxCanvasSide + 1, 10), std::invalid_argument);
    EXPECT_THROW(Canvas(10, 100000), std::invalid_argument);
    EXPECT_NO_THROW(Canvas(1, 1));
}

TEST(Canvas, StartsInItsBackgroundColour) {
    const Canvas c(7, 5, kBack);
    const Image img = c.image();
    ASSERT_EQ(img.width, 7);
    ASSERT_EQ(img.height, 5);
    for (const Rgb& p : img.pixels) EXPECT_EQ(p, kBack);
}

TEST(Canvas, OpaqueShapesFillWithExactlyTheirColour) {
    Canvas c(100, 100, kBack);
    c.fillRect({10, 10, 20, 10}, kInk);
    EXPECT_EQ(c.pixel(10, 10), kInk);
    EXPECT_EQ(c.pixel(29, 19), kInk);
    EXPECT_EQ(c.pixel(30, 19), kBack);
    EXPECT_EQ(c.pixel(29, 20), kBack);

    c.fillCircle({70, 30}, 10, Rgb{0, 255, 0});
    EXPECT_EQ(c.pixel(70, 30), (Rgb{0, 255, 0}));
    EXPECT_EQ(c.pixel(77, 30), (Rgb{0, 255, 0}));
    EXPECT_EQ(c.pixel(70, 42), kBack);

    c.line({10, 60}, {90, 60}, 4, Rgb{0, 0, 255});
    EXPECT_EQ(c.pixel(50, 60), (Rgb{0, 0, 255}));
    EXPECT_EQ(c.pixel(50, 65), kBack);
}

TEST(Canvas, ShapesCoverThePixelsWhoseCentresAreInside) {
    // A square from 10.9 to 12.6 holds the centres 11.5 and 12.5 only. SDL's
    // software renderer truncates vertices to whole pixels, which would give
    // 10..12 (pixels 10 and 11): every shape half a pixel up and left.
    Canvas c(20, 20, kBack);
    const PointF sq[4] = {{10.9f, 10.9f}, {12.6f, 10.9f}, {12.6f, 12.6f}, {10.9f, 12.6f}};
    c.fillConvex(sq, 4, kInk);
    for (int y = 9; y <= 13; ++y)
        for (int x = 9; x <= 13; ++x) {
            const bool inside = x >= 11 && x <= 12 && y >= 11 && y <= 12;
            EXPECT_EQ(c.pixel(x, y), inside ? kInk : kBack) << x << "," << y;
        }
}

TEST(Canvas, ConcavePolygonLeavesItsNotchEmpty) {
    // A U: two arms joined at the bottom (y down on the canvas).
    Canvas c(60, 60, kBack);
    c.fillPolygon({{10, 10}, {20, 10}, {20, 40}, {40, 40}, {40, 10}, {50, 10}, {50, 50}, {10, 50}}, kInk);
    EXPECT_EQ(c.pixel(15, 20), kInk);  // left arm
    EXPECT_EQ(c.pixel(45, 20), kInk);  // right arm
    EXPECT_EQ(c.pixel(30, 45), kInk);  // bottom
    EXPECT_EQ(c.pixel(30, 20), kBack);  // the notch
    EXPECT_EQ(c.pixel(5, 5), kBack);
}

TEST(Canvas, TranslucentColoursBlendOver) {
    Canvas c(10, 10, Rgb{0, 0, 0});
    c.fillRect({0, 0, 10, 10}, Rgba{200, 200, 200, 128});
    const Rgb p = c.pixel(5, 5);
    EXPECT_NEAR(p.r, 100, 2);
    EXPECT_NEAR(p.g, 100, 2);
}

TEST(Canvas, TextStaysInsideTheBoxItMeasures) {
    // Whatever the glyphs look like: something is drawn, and only inside
    // textWidth × textHeight from the pen position.
    const std::string s = "SPEED 123 KM/H";
    const int scale = 2, x0 = 5, y0 = 7;
    const int w = Canvas::textWidth(s, scale), h = Canvas::textHeight(scale);
    Canvas c(w + 20, h + 20, kBack);
    c.text(x0, y0, s, kInk, scale);
    const Image img = c.image();
    int lit = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (img.at(x, y) == kInk) {
                ++lit;
                EXPECT_GE(x, x0);
                EXPECT_LT(x, x0 + w);
                EXPECT_GE(y, y0);
                EXPECT_LT(y, y0 + h);
            }
    EXPECT_GT(lit, 50);
    EXPECT_EQ(Canvas::textWidth("ab", 1), Canvas::textWidth("AB", 1));
    EXPECT_GT(Canvas::textWidth("WIDE TEXT", 1), Canvas::textWidth("TEXT", 1));
}

TEST(Canvas, BlitCopiesAndScales) {
    Canvas src(4, 4, kBack);
    src.fillRect({0, 0, 2, 2}, kInk);
    Canvas dst(20, 20, Rgb{0, 0, 0});
    dst.blit(src, {0, 0, 4, 4}, {10, 10, 4, 4});
    EXPECT_EQ(dst.pixel(10, 10), kInk);
    EXPECT_EQ(dst.pixel(12, 12), kBack);
    EXPECT_EQ(dst.pixel(9, 9), (Rgb{0, 0, 0}));
    dst.blit(src, {0, 0, 4, 4}, {0, 0, 8, 8});  // twice the size
    EXPECT_EQ(dst.pixel(3, 3), kInk);
    EXPECT_EQ(dst.pixel(5, 5), kBack);
}

TEST(Canvas, PngFilesReadBackPixelForPixel) {
    Canvas c(33, 17, kBack);
    c.fillCircle({16, 8}, 6, kInk);
    c.text(1, 1, "OK", Rgb{255, 255, 255});
    const std::string path = test::scratchDir("png") + "/c.png";
    c.savePng(path);
    const Image back = loadPng(path);
    const Image want = c.image();
    ASSERT_EQ(back.width, want.width);
    ASSERT_EQ(back.height, want.height);
    EXPECT_TRUE(back.pixels == want.pixels);

    savePng(want, path);
    EXPECT_TRUE(loadPng(path).pixels == want.pixels);
}

TEST(Canvas, SavingWhereNoFileCanBeMadeThrows) {
    const Canvas c(4, 4);
    EXPECT_THROW(c.savePng(test::dataPath("ice_pad.json") + "/x.png"), std::runtime_error);
    EXPECT_THROW(loadPng("/nonexistent/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace traction::render

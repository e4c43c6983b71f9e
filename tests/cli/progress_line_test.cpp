// The progress line (tools/traction/progress_line.*): nothing for the first
// 2 s, then one line rewritten in place at most five times a second, cleared
// at the end; nothing at all when it is not to show (not a terminal).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "progress_line.hpp"

namespace traction::cli {
namespace {

struct Captured {
    std::FILE* file = std::tmpfile();
    ~Captured() { std::fclose(file); }
    std::string text() const {
        std::fflush(file);
        std::rewind(file);
        std::string s;
        for (int c; (c = std::fgetc(file)) != EOF;) s += static_cast<char>(c);
        return s;
    }
};

TEST(ProgressLine, ShowsAfterTwoSecondsRewritesInPlaceAndClears) {
    Captured out;
    double now = 100.0;
    {
        ProgressLine p("render x.mp4", out.file, true, [&] { return now; });
        now = 101.9;
        p.fraction(0.2);
        EXPECT_EQ(out.text(), "") << "quiet for the first 2 s";
        now = 102.5;
        p.fraction(0.5);
        EXPECT_EQ(out.text(), "\rrender x.mp4: 50 %, 3 s left");
        now = 102.6;
        p.fraction(0.55);
        EXPECT_EQ(out.text(), "\rrender x.mp4: 50 %, 3 s left") << "at most five updates a second";
        now = 103.0;
        p.text("7 rows");
        EXPECT_EQ(out.text(), "\rrender x.mp4: 50 %, 3 s left\rrender x.mp4: 7 rows        ")
            << "the shorter line blanks the longer one's rest";
    }
    const std::string all = out.text();
    EXPECT_EQ(all.substr(all.size() - 22), "\r" + std::string(20, ' ') + "\r") << "cleared when done";
}

TEST(ProgressLine, SaysNothingWhenNotToShow) {
    Captured out;
    double now = 0.0;
    ProgressLine p("run", out.file, false, [&] { return now; });
    now = 10.0;
    p.fraction(0.5);
    p.text("1 of 2 replays");
    p.done();
    EXPECT_EQ(out.text(), "");
}

}  // namespace
}  // namespace traction::cli

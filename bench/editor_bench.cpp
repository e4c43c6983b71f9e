// The level editor's frame on a large level: 2,000 regions (polygons, rects
// and circles painted as tiles of a 1 km × 0.6 km map, with walls, spawns and
// checkpoints), 1280×720, SDL's software renderer, headless. One iteration is
// one frame with the event that causes it, through the editor's real event
// path (a script command):
//   Idle        — nothing changes: the cached level is copied, panels drawn;
//   Pan         — a middle-button drag moves the view by 7 px;
//   DragCorner  — a polygon's corner follows the mouse (an edit every frame:
//                 the level re-checked, the changed part of the picture redrawn);
//   FirstFrame  — a zoom step, which redraws the whole level picture;
//   PanWithLap  — Pan with an F6 lap drawn over the level (a 2.3 km circuit
//                 made with the track tool across the tiles).
// Goal (issue 9): panning and dragging a corner within 16 ms a frame; issue
// 23: still so with the lap overlay on.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <sstream>

#include "traction/editor/editor.hpp"
#include "traction/editor/level_edits.hpp"
#include "traction/physics/constants.hpp"

using namespace traction;
using namespace traction::editor;

namespace {

// 50 × 40 tiles of 20 m × 15 m, each a region of its own shape and surface.
LevelDef bigLevel() {
    LevelDef level;
    level.name = "2000 regions";
    level.surfaces = builtinSurfaces();
    std::mt19937 rng(2000);
    std::uniform_int_distribution<int> surface(0, static_cast<int>(level.surfaces.size()) - 1);
    for (int row = 0; row < 40; ++row)
        for (int col = 0; col < 50; ++col) {
            const Vec2 c{10.0 + 20.0 * col, 7.5 + 15.0 * row};
            LevelRegion r;
            r.surface = surface(rng);
            switch ((row + col) % 3) {
                case 0: {
                    r.shape.kind = ShapeKind::Polygon;
                    const int n = 5 + (col % 4);
                    for (int k = 0; k < n; ++k) {
                        const double a = 2.0 * physics::kPi * k / n;
                        const double rad = (k % 2 ? 6.0 : 9.0);
                        r.shape.points.push_back(c + Vec2{std::cos(a) * rad, std::sin(a) * rad * 0.75});
                    }
                    break;
                }
                case 1:
                    r.shape.kind = ShapeKind::Rect;
                    r.shape.center = c;
                    r.shape.size = {18.0, 12.0};
                    r.shape.angle_deg = 5.0 * (col % 5);
                    break;
                default:
                    r.shape.kind = ShapeKind::Circle;
                    r.shape.center = c;
                    r.shape.radius = 7.0;
                    break;
            }
            level.regions.push_back(r);
        }
    level.walls.push_back({{{-5, -5}, {1005, -5}, {1005, 605}, {-5, 605}}, true});
    level.spawns.push_back({{20, 7.5}, 0.0});
    level.spawns.push_back({{20, 22.5}, 0.0});
    for (int k = 1; k < 10; ++k) level.checkpoints.push_back({{100.0 * k, -5.0}, {100.0 * k, 30.0}});
    return level;
}

struct Fixture {
    Editor ed;
    explicit Fixture() : ed(EditorDocument(bigLevel(), "", "big.json"), options()) {
        std::string error;
        if (!ed.start(error)) throw std::runtime_error(error);
    }
    static EditorOptions options() {
        EditorOptions o;
        o.headless = true;
        return o;
    }
    void run(const std::string& script) {
        std::string error;
        if (!ed.runScript(script, "bench", error)) throw std::runtime_error(error);
    }
};

// With the middle button held at (500, 300) at 3 px/m: 7 px a frame, back
// and forth, so the view stays over the level.
void panBackAndForth(Fixture& f, benchmark::State& state) {
    int x = 0, step = 7;
    for (auto _ : state) {
        if (std::abs(x + step) > 350) step = -step;
        x += step;
        std::ostringstream s;
        s << "move " << 500 + x / 3.0 << " 300";
        f.run(s.str());
    }
}

void BM_EditorFrameIdle(benchmark::State& state) {
    Fixture f;
    f.run("view 500 300 3");
    for (auto _ : state) f.ed.frame();
}
BENCHMARK(BM_EditorFrameIdle)->Unit(benchmark::kMillisecond);

void BM_EditorFramePan(benchmark::State& state) {
    Fixture f;
    f.run("view 500 300 3\ndown 500 300 middle");
    panBackAndForth(f, state);
}
BENCHMARK(BM_EditorFramePan)->Unit(benchmark::kMillisecond);

void BM_EditorFramePanWithLap(benchmark::State& state) {
    Fixture f;
    f.run("view 500 300 0.7\ntool track\nclick 150 80\nclick 850 80\nclick 920 300\nclick 850 520\nclick 500 450\n"
          "click 150 520\nclick 80 300\nkey Return\nkey F6\nwait");
    const std::string said = f.ed.messages().back();
    if (said.find("1 lap in") == std::string::npos) {
        std::string why = said;
        for (const LoadError& e : f.ed.document().problems()) why += "; " + std::string(e.what());
        state.SkipWithError(why.c_str());
        return;
    }
    f.run("key Escape\nview 500 300 3\ndown 500 300 middle");
    panBackAndForth(f, state);
}
BENCHMARK(BM_EditorFramePanWithLap)->Unit(benchmark::kMillisecond);

void BM_EditorFrameDragCorner(benchmark::State& state) {
    Fixture f;
    // The tile at column 24, row 20 is a polygon ((20 + 24) % 3 == 2? no: pick one that is).
    const Vec2 c{10.0 + 20.0 * 25, 7.5 + 15.0 * 20};  // (25 + 20) % 3 == 0: a polygon
    const Vec2 corner = c + Vec2{9.0, 0.0};
    std::ostringstream setup;
    setup << "view " << c.x << " " << c.y << " 3\ntool select\nclick " << c.x << " " << c.y << "\ndown " << corner.x
          << " " << corner.y;
    f.run(setup.str());
    int k = 0;
    for (auto _ : state) {
        std::ostringstream s;
        s << "move " << corner.x + (k % 10) << " " << corner.y + (k % 7);
        ++k;
        f.run(s.str());
    }
    if (!f.ed.document().inGesture()) state.SkipWithError("the corner was not being dragged");
}
BENCHMARK(BM_EditorFrameDragCorner)->Unit(benchmark::kMillisecond);

void BM_EditorFrameZoom(benchmark::State& state) {
    Fixture f;
    f.run("view 500 300 3\nmove 500 300");
    int k = 0;
    for (auto _ : state) f.run((k++ % 2) ? "wheel 1" : "wheel -1");
}
BENCHMARK(BM_EditorFrameZoom)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

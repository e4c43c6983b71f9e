// Against the installed package's components: draws the bundled city to
// level.png (render) and four frames of it to a video beside it (the
// installed video plugin, found through the RUNPATH the package config
// gives), writes it as a Tiled map (tiled), and with the editor opens it as
// a document and undoes an edit.
#include <cstdio>
#include <traction/level_io.hpp>
#include <traction/render/canvas.hpp>
#include <traction/render/level_picture.hpp>
#include <traction/render/video_encoder.hpp>
#include <string>
#include <vector>
#include <traction/tiled.hpp>
#ifdef WITH_EDITOR
#include <traction/editor/editor_document.hpp>
#endif

int main(int argc, char** argv) {
    const char* out = argc > 1 ? argv[1] : "level.png";
    const traction::LevelDef city = traction::loadLevel("city");
    traction::render::Canvas canvas(320, 200);
    traction::render::drawLevelPicture(canvas, city);
    canvas.savePng(out);
    {
        traction::render::VideoOptions vo;
        vo.width = 320;
        vo.height = 200;
        vo.preset = "ultrafast";
        traction::render::VideoEncoder video(std::string(out) + ".mp4", vo);
        std::vector<std::uint8_t> pixels;
        canvas.copyPixels(pixels);
        for (int i = 0; i < 4; ++i) video.addFrame(pixels.data(), 320 * 4);
        video.finish();
        std::printf("video: %llu frames\n", static_cast<unsigned long long>(video.frames()));
    }
    const std::string map = traction::exportTiledMap(city);
    std::printf("drew %s to %s; Tiled map %zu bytes\n", city.name.c_str(), out, map.size());
#ifdef WITH_EDITOR
    traction::editor::EditorDocument doc = traction::editor::EditorDocument::open("city");
    doc.edit("rename", [](traction::LevelDef& l) { l.name = "Renamed"; });
    doc.undo();
    std::printf("editor: %s, undo left %s\n", doc.level().name.c_str(), doc.canRedo() ? "a redo" : "nothing");
#endif
    return map.empty() ? 1 : 0;
}

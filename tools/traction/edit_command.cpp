// `traction edit LEVEL.json|NAME [options]`, `traction edit --new OUT.json`:
// the level editor (traction/editor/editor.hpp, docs/editor.md). With
// --script it runs headless on SDL's dummy video driver, feeds the script's
// events through the real UI, then saves (--out) and takes a picture
// (--screenshot): how the editor is tested and how its pictures are made.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/editor/editor.hpp"
#include "traction/editor/level_edits.hpp"
#include "traction/render/canvas.hpp"

namespace fs = std::filesystem;

namespace traction::cli {

namespace {

// "400x260": a new level's square in metres, each side 20..5000 m.
Vec2 parseLevelSize(const std::string& flag, const std::string& text) {
    const std::string shape = flag + " " + text + ": expected WIDTHxHEIGHT in metres, e.g. 400x260";
    const std::size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError(shape);
    auto side = [&](const std::string& s, const char* what) {
        char* end = nullptr;
        const double n = std::strtod(s.c_str(), &end);
        if (s.empty() || *end || !std::isfinite(n)) throw UsageError(shape);
        if (n < 20.0 || n > 5000.0)
            throw UsageError(flag + " " + text + ": " + what + " " + s + " m is out of range; each side must be 20..5000 m");
        return n;
    };
    return {side(text.substr(0, x), "width"), side(text.substr(x + 1), "height")};
}

}  // namespace

const char* const kEditUsage =
    "usage: traction edit LEVEL.json|NAME [options]   edit a level (a bundled NAME opens a copy)\n"
    "       traction edit --new OUT.json [options]    start a new level that saves to OUT.json\n"
    "  --script EDITS.txt  run headless (no window): feed the editor the script's events\n"
    "                      (commands in docs/editor.md), then --out and --screenshot\n"
    "  --out OUT.json      after the script, save the level there (atomically)\n"
    "  --screenshot PNG    after the script (or at once, headless), save the editor's picture\n"
    "  --size WxH          window size (default 1280x720)\n"
    "  --level-size WxH    with --new: the walled square's size in metres (default 200x120)\n"
    "  --vehicle NAME      the vehicle for test drives and autopilot laps (default buggy)\n"
    "  --pieces DIR        the folder of saved pieces (default: pieces/ beside the level)\n"
    "  --show              with --script: run it in a visible window\n"
    "keys: V select, P polygon, R rect, C circle, W wall, O obstacle, S spawn, K checkpoint,\n"
    "      L driving line, E scenery, I stamp a saved piece; Ctrl+Z/Ctrl+Shift+Z undo/redo, Ctrl+S save, F fit, G snap,\n"
    "      F5 test drive, F6 AI lap, F7 AI race (docs/editor.md has them all)\n";

namespace {

// A script is a few thousand lines at most; anything past this is not one.
constexpr std::uintmax_t kMaxScriptBytes = 16u << 20;

std::string readScript(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw UsageError("--script " + path + ": not a readable file");
    if (fs::file_size(path, ec) > kMaxScriptBytes)
        throw UsageError("--script " + path + ": larger than 16 MiB; not a script");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw UsageError("--script " + path + ": cannot read");
    return ss.str();
}

}  // namespace

int editCommand(const Args& args) {
    std::string level_arg, new_path, script_path, out, screenshot;
    bool show = false;
    std::optional<Vec2> level_size;
    editor::EditorOptions opt;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--new") new_path = arg.value();
        else if (a == "--script") script_path = arg.value();
        else if (a == "--out") out = arg.value();
        else if (a == "--screenshot") screenshot = arg.value();
        else if (a == "--vehicle") opt.vehicle = arg.value();
        else if (a == "--pieces") opt.pieces_dir = arg.value();
        else if (a == "--show") show = true;
        else if (a == "--size") parseSize(a, arg.value(), render::kMaxCanvasSide, opt.width, opt.height);
        else if (a == "--level-size") level_size = parseLevelSize(a, arg.value());
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("edit takes one LEVEL");
    }
    if (level_arg.empty() == new_path.empty()) throw UsageError("edit needs a LEVEL, or --new OUT.json");
    if (opt.width < 640 || opt.height < 400) throw UsageError("--size: the editor needs at least 640x400");
    if (!out.empty() && script_path.empty()) throw UsageError("--out saves after a --script");
    if (level_size && new_path.empty()) throw UsageError("--level-size sizes a --new level");
    const std::string script = script_path.empty() ? "" : readScript(script_path);
    opt.headless = (!script_path.empty() || !screenshot.empty()) && !show;

    std::unique_ptr<editor::EditorDocument> doc;
    try {
        if (!new_path.empty()) {
            std::error_code ec;
            if (fs::exists(new_path, ec)) {
                std::fprintf(stderr, "traction edit: %s: exists already; open it with traction edit %s\n",
                             new_path.c_str(), new_path.c_str());
                return 2;
            }
            doc = std::make_unique<editor::EditorDocument>(
                editor::newLevel(fs::path(new_path).stem().string(), level_size.value_or(Vec2{200, 120})), new_path,
                new_path);
        } else {
            doc = std::make_unique<editor::EditorDocument>(editor::EditorDocument::open(level_arg));
        }
    } catch (const LoadError& e) {
        std::fprintf(stderr, "traction edit: %s\n", e.what());
        return 2;
    }
    for (const LoadError& p : doc->problems()) std::fprintf(stderr, "traction edit: problem: %s\n", p.what());

    editor::Editor ed(std::move(*doc), opt);
    std::string error;
    if (!ed.start(error)) {
        std::fprintf(stderr, "traction edit: %s\n", error.c_str());
        return 2;
    }
    if (script_path.empty() && !opt.headless) {
        ed.run();
        return 0;
    }
    int rc = 0;
    if (!script.empty() && !ed.runScript(script, script_path, error)) {
        std::fprintf(stderr, "traction edit: %s\n", error.c_str());
        rc = 2;
    }
    ed.frame();
    for (const std::string& m : ed.messages()) std::printf("%s\n", m.c_str());
    if (!screenshot.empty()) {
        try {
            ed.picture().savePng(screenshot);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "traction edit: %s\n", e.what());
            return 2;
        }
    }
    if (rc == 0 && !out.empty()) {
        if (!ed.document().saveAs(out, error)) {
            std::fprintf(stderr, "traction edit: %s\n", error.c_str());
            return 2;
        }
        std::printf("saved %s (%zu problem(s), %zu warning(s))\n", out.c_str(), ed.document().problems().size(),
                    ed.document().warnings().size());
    }
    return rc;
}

}  // namespace traction::cli
